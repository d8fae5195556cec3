furrow_library(furrow_frontend
  SOURCES
    src/config_fields.cpp
    src/keyframe.cpp
    src/odometry.cpp
    src/orb_describe.cpp
    src/orb_detect.cpp
    src/orb_extractor.cpp
    src/orb_pattern.cpp
    src/orb_pyramid.cpp
    src/orb_quadtree.cpp
    src/pnp.cpp
    src/rectification.cpp
    src/refine.cpp
    src/stereo_candidates.cpp
    src/stereo_matcher.cpp
    src/stereo_refine.cpp
    src/tracking.cpp
    src/tracking_align.cpp
    src/tracking_frame.cpp
    src/tracking_measure.cpp
  PUBLIC_DEPS furrow_core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_features2d opencv_calib3d Ceres::ceres)
