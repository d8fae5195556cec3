# `furrow bag` and `furrow run BAG` as processes, on the real evo example bag (PoseStamped topics)
# and a copy of it cut short like a recording stopped by a power loss.
set(EVO_BAG ${SHARED_DATA}/rosbag/evo_ROS_example.bag)
set(BAG_OUT ${CMAKE_CURRENT_BINARY_DIR}/bag)
if(NOT FURROW_HAVE_ROSBAG)
  furrow_cli_test(bag_unavailable 2 ARGS bag info ${EVO_BAG}
    ERR "without ROS1 bag support.*install librosbag-storage-dev" ERR_LINES 1)
  return()
endif()

furrow_cli_test(bag_info_evo 0 ARGS bag info ${EVO_BAG}
  OUT "version: +2\\.0.*duration: +889\\.019 s.*messages: +26566.*compression: none \\[5 chunks\\].*ORB-SLAM +8362 msgs +11\\.44 Hz : geometry_msgs/PoseStamped.*S-PTAM +5439 msgs.*groundtruth +12765 msgs +14\\.36 Hz"
  REQUIRES ${EVO_BAG})
add_test(NAME cli.bag_trajectory_evo_tum
  COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow> -DBAG=${EVO_BAG} -DTOPIC=groundtruth
          -DOUT=${BAG_OUT}/evo_groundtruth.tum -DEXPECT_POSES=12765
          "-DEXPECT_FIRST=^1502792570\\.283404827 -0\\.00489993978771" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bag_tum.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bag_trajectory_evo_tum PROPERTIES LABELS unit SKIP_REGULAR_EXPRESSION "SKIP: ")
furrow_cli_test(bag_trajectory_missing_topic 2
  ARGS bag trajectory ${EVO_BAG} --topic /odom -o ${BAG_OUT}/missing.tum
  ERR "evo_ROS_example.bag:topic /odom: not in the bag \\(pose topics: ORB-SLAM, S-PTAM, groundtruth\\)"
  ERR_LINES 1 CLEAN ${BAG_OUT}/missing.tum NO_PATH ${BAG_OUT}/missing.tum REQUIRES ${EVO_BAG})
furrow_cli_test(bag_info_missing_file 2 ARGS bag info ${BAG_OUT}/nonexistent.bag
  ERR "nonexistent.bag: no such file" ERR_LINES 1)
furrow_cli_test(bag_info_not_a_bag 2 ARGS bag info ${PROJECT_SOURCE_DIR}/README.md
  ERR "README.md: not a ROS bag" ERR_LINES 1)
furrow_cli_test(run_bag_without_image_topics 2 ARGS run ${EVO_BAG} -o ${BAG_OUT}/run_evo
  ERR "needs --left and --right image topics \\(image topics here: none\\)" ERR_LINES 1
  NO_PATH ${BAG_OUT}/run_evo REQUIRES ${EVO_BAG})
furrow_cli_test(run_topics_on_a_folder 2
  ARGS run ${SHARED_DATA}/stereo/euroc_micro_V101 --left /cam0 -o ${BAG_OUT}/run_folder
  ERR "are for ROS bags" ERR_LINES 1 NO_PATH ${BAG_OUT}/run_folder)

# The evo bag cut to 70 %: its index is gone; the complete chunks before the cut are read.
add_test(NAME cli.bag_make_cut
  COMMAND ${CMAKE_COMMAND} -DSRC=${EVO_BAG} -DDST=${BAG_OUT}/evo_cut.bag -DKEEP=2600000
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_cut_bag.cmake)
set_tests_properties(cli.bag_make_cut PROPERTIES LABELS unit FIXTURES_SETUP bag_cut
                     SKIP_REGULAR_EXPRESSION "SKIP: ")
furrow_cli_test(bag_info_cut 0 ARGS bag info ${BAG_OUT}/evo_cut.bag
  OUT "index missing or damaged.*messages: +18398.*ORB-SLAM +5633 msgs.*groundtruth +12765 msgs"
  ERR "truncated record at byte 2584841.*read 3 complete chunk" ERR_LINES 2
  REQUIRES ${EVO_BAG})
furrow_cli_test(bag_trajectory_cut 0
  ARGS bag trajectory ${BAG_OUT}/evo_cut.bag --topic ORB-SLAM -o ${BAG_OUT}/cut_orb.tum
  OUT "5633 poses of ORB-SLAM" ERR "index is missing or damaged" FILES ${BAG_OUT}/cut_orb.tum
  REQUIRES ${EVO_BAG})
set_tests_properties(cli.bag_info_cut cli.bag_trajectory_cut PROPERTIES FIXTURES_REQUIRED bag_cut)
