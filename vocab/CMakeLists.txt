# furrow_vocab: bag of binary words (vocabulary, training, database, files).
furrow_library(furrow_vocab
  SOURCES
    src/descriptor.cpp
    src/bow.cpp
    src/tree_check.cpp
    src/vocabulary.cpp
    src/kmeans.cpp
    src/training.cpp
    src/database.cpp
    src/checksum.cpp
    src/binary_io.cpp
    src/text_io.cpp
    src/storage_text.cpp
    src/yaml_io.cpp
    src/dbow3_io.cpp
    src/io.cpp
    src/large_vector.cpp
    src/stats.cpp
  PUBLIC_DEPS furrow_core
  PRIVATE_DEPS opencv_core Threads::Threads ZLIB::ZLIB)
