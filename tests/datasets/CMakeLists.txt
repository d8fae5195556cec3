furrow_test(furrow_datasets_tests
  SOURCES
    dataset_fixtures.cpp
    trajectory_io_test.cpp
    furrow_log_test.cpp
    kitti_test.cpp
    kitti_raw_test.cpp
    euroc_test.cpp
    euroc_real_test.cpp
  DEPS furrow_datasets furrow_calibration opencv_imgcodecs opencv_features2d)

# RectifyFromRos (an internal of furrow_datasets, so its private header folder is on the path).
furrow_test(furrow_ros_calibration_tests
  SOURCES
    dataset_fixtures.cpp
    ros_calibration_test.cpp
  DEPS furrow_datasets furrow_calibration opencv_imgcodecs opencv_imgproc opencv_calib3d)
target_include_directories(furrow_ros_calibration_tests PRIVATE ${PROJECT_SOURCE_DIR}/datasets/src)

# ROS1 bags: small bags written with the rosbag API in the tests (tests/support).
if(FURROW_HAVE_ROSBAG)
  furrow_test(furrow_bag_tests
    SOURCES bag_test.cpp bag_check_test.cpp bag_mutation_test.cpp dataset_fixtures.cpp
    DEPS furrow_datasets furrow_calibration furrow_bag_writer furrow_rosbag_deps opencv_imgproc
         opencv_imgcodecs)
  # bag_check_test.cpp decodes messages with bag/bag_stream.hpp, internal to furrow_datasets.
  target_include_directories(furrow_bag_tests PRIVATE ${PROJECT_SOURCE_DIR}/datasets/src)
  # The mutation test on the evo example bag with hundreds of mutants (the unit build has 16).
  furrow_test(furrow_bag_mutation_tests
    SOURCES bag_mutation_test.cpp dataset_fixtures.cpp
    DEPS furrow_datasets furrow_calibration opencv_imgcodecs
    LABEL e2e)
  target_compile_definitions(furrow_bag_mutation_tests PRIVATE FURROW_BAG_MUTANTS=400
                             FURROW_BAG_MUTATION_SUITE=BagMutationMany)
  # The simulated field as a bag and as a furrow log through the whole pipeline: the same result.
  furrow_test(furrow_bag_e2e_tests
    SOURCES bag_e2e_test.cpp dataset_fixtures.cpp
    DEPS furrow_slam furrow_datasets furrow_calibration furrow_sim furrow_bag_writer
         opencv_imgproc opencv_imgcodecs
    LABEL e2e)
  target_compile_definitions(furrow_bag_e2e_tests PRIVATE
    FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
endif()
