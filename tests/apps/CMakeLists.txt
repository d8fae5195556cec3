furrow_test(furrow_apps_tests
  SOURCES
    dataset_fixtures.cpp
    trajectory_io_test.cpp
    furrow_log_test.cpp
    kitti_test.cpp
    euroc_test.cpp
    euroc_real_test.cpp
    loop_metrics_test.cpp
  DEPS furrow_apps opencv_imgcodecs opencv_features2d)
