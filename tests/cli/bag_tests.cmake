# `furrow bag` and `furrow run BAG` as processes, on the real evo example bag (PoseStamped topics)
# and a copy of it cut short like a recording stopped by a power loss.
set(EVO_BAG ${SHARED_DATA}/rosbag/evo_ROS_example.bag)
set(BAG_OUT ${CMAKE_CURRENT_BINARY_DIR}/bag)
# Made now: the tests that write into it do not depend on each other's order.
file(MAKE_DIRECTORY ${BAG_OUT})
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

# `furrow run BAG` on the simulated field written as a bag (4 s, by furrow_make_test_bag).
set(SIM_BAG ${BAG_OUT}/sim.bag)
add_executable(furrow_make_test_bag make_test_bag.cpp)
target_link_libraries(furrow_make_test_bag PRIVATE furrow_sim furrow_bag_writer)
furrow_test_settings(furrow_make_test_bag)
add_test(NAME cli.bag_make_sim COMMAND furrow_make_test_bag ${SIM_BAG} 4)
set_tests_properties(cli.bag_make_sim PROPERTIES LABELS unit FIXTURES_SETUP bag_sim)
set(SIM_TOPICS --left /cam0/image_raw --right /cam1/image_raw)
set(run_files "")
foreach(f trajectory_odometry.txt trajectory_loops.txt ground_truth.txt keyframes.csv loops.csv
          graph.g2o metrics.json run.yaml report.html)
  string(APPEND run_files "${BAG_OUT}/run_sim/${f}|")
endforeach()
furrow_cli_test(run_bag_sim 0
  ARGS run ${SIM_BAG} ${SIM_TOPICS} --gt-topic /ground_truth/pose -o ${BAG_OUT}/run_sim
  OUT "run: 40 frames \\(40 tracked.*ATE \\(se3\\): odometry" CLEAN ${BAG_OUT}/run_sim
  FILES "${run_files}")
furrow_cli_test(run_bag_gnss 0
  ARGS run ${SIM_BAG} ${SIM_TOPICS} --gt-topic /gps/fix -o ${BAG_OUT}/run_gnss
  OUT "ATE \\(se3\\): odometry 0\\.0" ERR "NavSatFix: positions only" ERR_LINES 1
  CLEAN ${BAG_OUT}/run_gnss FILES ${BAG_OUT}/run_gnss/ground_truth.txt)
furrow_cli_test(run_bag_gnss_drift 2
  ARGS run ${SIM_BAG} ${SIM_TOPICS} --gt-topic /gps/fix --max-drift-pct 1 -o ${BAG_OUT}/run_drift
  ERR "sim.bag: --max-drift-pct needs ground-truth orientations" ERR_LINES 1
  NO_PATH ${BAG_OUT}/run_drift)
furrow_cli_test(run_bag_missing_topic 2
  ARGS run ${SIM_BAG} --left /cam0/image_raw --right /right/image_raw -o ${BAG_OUT}/run_missing
  ERR "sim.bag:topic /right/image_raw: not in the bag \\(right images; topics of that kind here: /cam0/image_raw, /cam1/image_raw\\)"
  ERR_LINES 1 NO_PATH ${BAG_OUT}/run_missing)
furrow_cli_test(run_bag_gt_twice 2
  ARGS run ${SIM_BAG} ${SIM_TOPICS} --gt-topic /gps/fix --gt ${BAG_OUT}/x.tum -o ${BAG_OUT}/run_twice
  ERR "--gt-topic: give either --gt FILE or --gt-topic TOPIC" ERR_LINES 1
  NO_PATH ${BAG_OUT}/run_twice)
set_tests_properties(cli.run_bag_sim cli.run_bag_gnss cli.run_bag_gnss_drift cli.run_bag_missing_topic
                     cli.run_bag_gt_twice PROPERTIES FIXTURES_REQUIRED bag_sim)
# Whole runs take a minute each under the sanitizers; the bag code they use runs there in
# furrow_bag_tests and the error paths above. Release only.
set_tests_properties(cli.run_bag_sim cli.run_bag_gnss PROPERTIES LABELS e2e)
furrow_cli_test(dataset_info_bag 0
  ARGS dataset info ${SIM_BAG} ${SIM_TOPICS} --gt-topic /gps/fix --check
  OUT "rosbag.*40 stereo pairs.*512x272.*40 poses at frame stamps \\(positions only\\).*all 40 frames load")
set_tests_properties(cli.dataset_info_bag PROPERTIES FIXTURES_REQUIRED bag_sim)
furrow_cli_test(loops_bag 0
  ARGS loops ${SIM_BAG} ${SIM_TOPICS} --gt-topic /ground_truth/pose --json
  OUT "\"frames\": 40")
set_tests_properties(cli.loops_bag PROPERTIES FIXTURES_REQUIRED bag_sim LABELS e2e)
