# Shared test code (tests include it as "support/<file>"): the small ROS1 bags of the bag tests,
# written with the rosbag API. Heavy to compile (rosbag's templates), so built once.
if(FURROW_HAVE_ROSBAG)
  add_library(furrow_bag_writer STATIC bag_writer.cpp)
  target_include_directories(furrow_bag_writer PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(furrow_bag_writer PUBLIC furrow_core PRIVATE furrow_rosbag_deps
                                          opencv_imgproc opencv_imgcodecs)
  furrow_test_settings(furrow_bag_writer)
endif()
