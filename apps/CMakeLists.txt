# Library: dataset readers, trajectory files (owned by the datasets work).
furrow_library(furrow_apps
  SOURCES
    src/trajectory_io.cpp
    src/svg.cpp
    src/datasets/text.cpp
    src/datasets/common.cpp
    src/datasets/image_dataset.cpp
    src/datasets/rectify.cpp
    src/datasets/ground_truth.cpp
    src/datasets/furrow_log.cpp
    src/datasets/kitti.cpp
    src/datasets/euroc.cpp
    src/datasets/open_dataset.cpp
    src/loop_metrics.cpp
    src/bag/rosbag_common.cpp
  PUBLIC_DEPS furrow_core furrow_config
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs opencv_calib3d)
# ROS1 bags (src/bag/): read with rosbag_storage when cmake/FurrowRosbag.cmake found it; without
# it every bag function says how to enable the feature.
if(FURROW_HAVE_ROSBAG)
  target_sources(furrow_apps PRIVATE src/bag/bag_stream.cpp src/bag/rosbag.cpp
                                     src/bag/bag_dataset.cpp)
  target_link_libraries(furrow_apps PRIVATE furrow_rosbag_deps)
else()
  target_sources(furrow_apps PRIVATE src/bag/rosbag_off.cpp)
endif()

# The pipeline of `furrow run` (frontend -> loop detector -> backend) and its evaluation against
# ground truth: a library of its own, so a robot can link the streaming API without the CLI.
furrow_library(furrow_pipeline
  SOURCES
    src/pipeline/pipeline.cpp
    src/pipeline/run_evaluation.cpp
  PUBLIC_DEPS furrow_apps furrow_frontend furrow_loop furrow_backend furrow_eval furrow_vocab)

# The furrow executable: one file per subcommand in src/commands/.
add_executable(furrow
  src/main.cpp
  src/commands/bag_command.cpp
  src/commands/dataset_command.cpp
  src/commands/eval_command.cpp
  src/commands/simulate_command.cpp
  src/commands/vocab_command.cpp
  src/commands/pgo_command.cpp
  src/commands/loops_command.cpp
  src/commands/run_command.cpp
  src/loops_pipeline.cpp
  src/run_outputs.cpp
  src/run_report_html.cpp
  src/sim_log.cpp
  src/loops_report.cpp
  src/loops_plots.cpp)
target_include_directories(furrow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(furrow PRIVATE furrow_pipeline furrow_apps furrow_eval furrow_vocab furrow_backend furrow_sim
                                     furrow_frontend furrow_loop
                                     CLI11::CLI11 opencv_features2d opencv_imgcodecs)
furrow_target_settings(furrow)
# `furrow loops` finds the shipped vocabulary in the source tree unless --vocab or $FURROW_VOCAB
# names another.
# `furrow demo` caches its simulated field in the build folder unless --cache or $FURROW_CACHE.
target_compile_definitions(furrow PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc"
  FURROW_BUILD_DIR="${PROJECT_BINARY_DIR}")
