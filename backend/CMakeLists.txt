# Pose-graph optimisation on Ceres (SuiteSparse), outlier rejection of loops, g2o read/write.
furrow_library(furrow_backend
  SOURCES src/optimize.cpp src/incremental.cpp src/covariance.cpp src/problem.cpp
          src/residuals.cpp src/graph_index.cpp src/chordal.cpp src/gnc.cpp src/g2o_read.cpp
          src/g2o_write.cpp src/config_fields.cpp
  PUBLIC_DEPS furrow_core
  PRIVATE_DEPS Ceres::ceres)
