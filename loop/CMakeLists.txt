# furrow_loop: the stereo loop detector. Retrieval stages on the vocab database, the
# 4-way stereo geometric check with RANSAC PnP; the frontend's feature types and refinement.
furrow_library(furrow_loop
  SOURCES
    src/config_fields.cpp
    src/detector.cpp
    src/matching.cpp
    src/names.cpp
    src/ransac_pnp.cpp
    src/retrieval.cpp
    src/verify.cpp
  PUBLIC_DEPS furrow_core furrow_vocab furrow_frontend opencv_core
  PRIVATE_DEPS opencv_calib3d)
