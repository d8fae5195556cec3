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

# RectifyFromRos (an internal of furrow_apps, so its private header folder is on the path).
furrow_test(furrow_ros_calibration_tests
  SOURCES
    dataset_fixtures.cpp
    ros_calibration_test.cpp
  DEPS furrow_apps opencv_imgcodecs opencv_imgproc opencv_calib3d)
target_include_directories(furrow_ros_calibration_tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/src)

# The pipeline of `furrow run`: unit tests (short simulated logs) and end-to-end accuracy tests
# on the simulated field at half scale (label e2e).
furrow_test(furrow_pipeline_tests
  SOURCES pipeline_test.cpp
  DEPS furrow_pipeline furrow_sim)
target_compile_definitions(furrow_pipeline_tests PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
furrow_test(furrow_pipeline_e2e_tests
  SOURCES pipeline_e2e_test.cpp
  DEPS furrow_pipeline furrow_sim
  LABEL e2e)
target_compile_definitions(furrow_pipeline_e2e_tests PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")

# ROS1 bags (issue 10): small bags written with the rosbag API in the tests. The writer (heavy
# to compile: rosbag's templates) is built once for the three programs that use it.
if(FURROW_HAVE_ROSBAG)
  add_library(furrow_bag_writer STATIC bag_writer.cpp)
  target_link_libraries(furrow_bag_writer PUBLIC furrow_core PRIVATE furrow_rosbag_deps
                                          opencv_imgproc opencv_imgcodecs)
  furrow_target_settings(furrow_bag_writer)
  furrow_test(furrow_bag_tests
    SOURCES bag_test.cpp dataset_fixtures.cpp
    DEPS furrow_apps furrow_bag_writer opencv_imgproc opencv_imgcodecs)
  # The bag of the process tests of `furrow run BAG` (tests/cli/bag_tests.cmake).
  add_executable(furrow_make_test_bag make_test_bag.cpp)
  target_link_libraries(furrow_make_test_bag PRIVATE furrow_sim furrow_bag_writer)
  furrow_target_settings(furrow_make_test_bag)
  furrow_test(furrow_bag_e2e_tests
    SOURCES bag_e2e_test.cpp dataset_fixtures.cpp
    DEPS furrow_pipeline furrow_sim furrow_bag_writer opencv_imgproc opencv_imgcodecs
    LABEL e2e)
  target_compile_definitions(furrow_bag_e2e_tests PRIVATE
    FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
endif()
