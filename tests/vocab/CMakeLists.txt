furrow_test(furrow_vocab_tests
  SOURCES bow_test.cpp vocabulary_test.cpp training_test.cpp database_test.cpp text_io_test.cpp
          binary_io_test.cpp yaml_io_test.cpp storage_text_test.cpp dbow3_io_test.cpp
          stats_test.cpp
  DEPS furrow_vocab opencv_core ZLIB::ZLIB
  LABEL unit)
target_include_directories(furrow_vocab_tests PRIVATE ${PROJECT_SOURCE_DIR}/vocab/src)
