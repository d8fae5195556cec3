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
  PUBLIC_DEPS furrow_core furrow_config
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs opencv_calib3d)

# The furrow executable: one file per subcommand in src/commands/.
add_executable(furrow
  src/main.cpp
  src/commands/pending_command.cpp
  src/commands/dataset_command.cpp
  src/commands/eval_command.cpp
  src/commands/simulate_command.cpp
  src/commands/vocab_command.cpp
  src/commands/pgo_command.cpp
  src/commands/loops_command.cpp
  src/loops_pipeline.cpp
  src/loops_report.cpp
  src/loops_plots.cpp)
target_include_directories(furrow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(furrow PRIVATE furrow_apps furrow_eval furrow_vocab furrow_backend furrow_sim
                                     furrow_frontend furrow_loop
                                     CLI11::CLI11 opencv_features2d opencv_imgcodecs)
furrow_target_settings(furrow)
# `furrow loops` finds the shipped vocabulary in the source tree unless --vocab or $FURROW_VOCAB
# names another.
target_compile_definitions(furrow PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
