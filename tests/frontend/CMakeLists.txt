furrow_test(furrow_frontend_tests
  SOURCES
    keyframe_test.cpp
    odometry_align_test.cpp
    odometry_test.cpp
    orb_extractor_test.cpp
    orb_opencv_test.cpp
    pnp_test.cpp
    rectification_test.cpp
    refine_test.cpp
    stereo_matcher_test.cpp
    stereo_real_test.cpp
  DEPS furrow_frontend opencv_imgcodecs opencv_imgproc opencv_features2d LABEL unit)

# Monte-Carlo NEES of the pose refinement (3000 refinements; minutes under the sanitizers).
furrow_test(furrow_frontend_nees_tests
  SOURCES refine_nees_test.cpp
  DEPS furrow_frontend LABEL e2e)

# Simulator and real-data runs of the whole odometry (minutes): label e2e.
furrow_test(furrow_frontend_e2e_tests
  SOURCES odometry_e2e_test.cpp
  DEPS furrow_frontend furrow_datasets furrow_sim furrow_eval LABEL e2e)
