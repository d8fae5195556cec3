# Benchmarks print figures; they are built with the project and run by hand (see README.md).


# furrow_eval_bench: one full evaluation of KITTI 00 (4541 poses) including the KITTI drift.
add_executable(furrow_eval_bench eval_bench.cpp)
target_link_libraries(furrow_eval_bench PRIVATE furrow_eval furrow_datasets)
furrow_target_settings(furrow_eval_bench)

# furrow_backend_bench [pose_graphs_dir] [repeats]: time to optimum and peak memory per shared graph.
add_executable(furrow_backend_bench furrow_backend_bench.cpp)
target_link_libraries(furrow_backend_bench PRIVATE furrow_backend)
furrow_target_settings(furrow_backend_bench)

# furrow_vocab_bench: vocabulary load (text, binary), transform and query times.
add_executable(furrow_vocab_bench vocab_bench.cpp)
target_link_libraries(furrow_vocab_bench PRIVATE furrow_vocab)
furrow_target_settings(furrow_vocab_bench)

# furrow_odometry_run LOG OUT.txt: frontend odometry over a log, TUM trajectory, stage timing.
add_executable(furrow_odometry_run odometry_run.cpp)
target_link_libraries(furrow_odometry_run PRIVATE furrow_frontend furrow_datasets furrow_eval furrow_sim
                                          opencv_imgproc)
furrow_target_settings(furrow_odometry_run)

# furrow_frontend_bench [LEFT RIGHT] [--reps N]: ORB extraction, stereo matching and cv::ORB
# timing per stage at 1024x544, 2000 features.
add_executable(furrow_frontend_bench frontend_bench.cpp)
target_link_libraries(furrow_frontend_bench PRIVATE furrow_frontend opencv_features2d
                                                    opencv_imgcodecs opencv_imgproc)
furrow_target_settings(furrow_frontend_bench)

# furrow_sim_bench: stereo pairs/s of the simulator at scale 0.5 and 1, one and two threads.
add_executable(furrow_sim_bench sim_bench.cpp)
target_link_libraries(furrow_sim_bench PRIVATE furrow_sim)
furrow_target_settings(furrow_sim_bench)

# furrow_loop_bench [--vocab FILE] [--duration-s S] [--max-size N]: loop detector timing per
# keyframe, one core: retrieval at database sizes up to 5000, the geometric check.
add_executable(furrow_loop_bench furrow_loop_bench.cpp)
target_link_libraries(furrow_loop_bench PRIVATE furrow_loop furrow_sim)
target_compile_definitions(furrow_loop_bench PRIVATE FURROW_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
furrow_target_settings(furrow_loop_bench)

# furrow_bag_bench [--frames N] [--width W] [--height H] [--compression lz4|bz2|none] [--dir DIR]:
# writes a ROS1 bag of stereo pairs, then times ReadBagInfo, OpenDataset and Frame(i) with the
# peak resident memory of each step (streaming: the peak does not grow with the bag).
if(FURROW_HAVE_ROSBAG)
  add_executable(furrow_bag_bench furrow_bag_bench.cpp)
  target_link_libraries(furrow_bag_bench PRIVATE furrow_datasets furrow_rosbag_deps opencv_core)
  furrow_target_settings(furrow_bag_bench)
endif()

# furrow_loop_decision_bench [--loops N] [--alias-every K]: time to decide on a new verified loop
# (consistency with every earlier one, kept set, drift evidence) at N loops, one core.
add_executable(furrow_loop_decision_bench loop_decision_bench.cpp)
target_link_libraries(furrow_loop_decision_bench PRIVATE furrow_slam)
furrow_target_settings(furrow_loop_decision_bench)

# furrow_calibration_bench [--seed N] [--scale S] [--duration-s T] [--residual DY,ROLL_DEG]: the
# pipeline with loops on one field rendered ideal, realistic and miscalibrated (corrected and
# not): odometry drift, ATE, loops accepted, the rectification residual estimated.
add_executable(furrow_calibration_bench calibration_bench.cpp)
target_link_libraries(furrow_calibration_bench PRIVATE furrow_slam furrow_sim furrow_eval furrow_vocab)
target_compile_definitions(furrow_calibration_bench PRIVATE FURROW_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
furrow_target_settings(furrow_calibration_bench)
