# furrow_datasets: stereo logs in (furrow log, KITTI, EuRoC, ROS1 bags), rectified with OpenCV;
# ground truth; trajectory files; a simulated field written as a furrow log.
furrow_library(furrow_datasets
  SOURCES
    src/config_fields.cpp
    src/text.cpp
    src/common.cpp
    src/image_dataset.cpp
    src/rectify.cpp
    src/ground_truth.cpp
    src/furrow_log.cpp
    src/kitti.cpp
    src/kitti_raw.cpp
    src/euroc.cpp
    src/open_dataset.cpp
    src/trajectory_io.cpp
    src/simulated_log.cpp
    src/bag/rosbag_common.cpp
  PUBLIC_DEPS furrow_core furrow_sim
  PRIVATE_DEPS furrow_calibration opencv_imgproc opencv_imgcodecs opencv_calib3d)
# ROS1 bags (src/bag/): read with rosbag_storage when cmake/FurrowRosbag.cmake found it; without
# it every bag function says how to enable the feature.
if(FURROW_HAVE_ROSBAG)
  target_sources(furrow_datasets PRIVATE src/bag/bag_format.cpp src/bag/bag_check.cpp
                                         src/bag/bag_stream.cpp src/bag/bag_messages.cpp
                                         src/bag/rosbag.cpp src/bag/bag_dataset.cpp)
  target_link_libraries(furrow_datasets PRIVATE furrow_rosbag_deps)
else()
  target_sources(furrow_datasets PRIVATE src/bag/rosbag_off.cpp)
endif()
