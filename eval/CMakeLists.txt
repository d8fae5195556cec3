# furrow_eval: trajectory evaluation. Association, alignment, ATE, RPE, KITTI drift and
# their JSON form; no file reading and no OpenCV (ARCHITECTURE.md).
furrow_library(furrow_eval
  SOURCES
    src/alignment.cpp
    src/association.cpp
    src/eval.cpp
    src/json.cpp
    src/kitti_drift.cpp
    src/loop_metrics.cpp
    src/metrics.cpp
  PUBLIC_DEPS furrow_core)
