# The furrow executable: main and one file per subcommand in src/commands/.
add_executable(furrow
  src/main.cpp
  src/commands/common.cpp
  src/commands/bag_command.cpp
  src/commands/dataset_command.cpp
  src/commands/eval_command.cpp
  src/commands/simulate_command.cpp
  src/commands/vocab_command.cpp
  src/commands/pgo_command.cpp
  src/commands/loops_command.cpp
  src/commands/run_command.cpp)
target_include_directories(furrow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(furrow PRIVATE furrow_config furrow_report furrow_slam furrow_datasets
                                     furrow_eval furrow_vocab furrow_backend furrow_sim
                                     furrow_frontend furrow_loop furrow_calibration
                                     CLI11::CLI11 opencv_features2d opencv_imgcodecs
                                     glog::glog)  # main silences Ceres' log
furrow_target_settings(furrow)
if(FURROW_PCH)  # CLI11 is header-only and the heaviest header of every command
  target_precompile_headers(furrow PRIVATE <CLI/CLI.hpp> <opencv2/core.hpp> <Eigen/Core> <string>
                            <vector> <iostream> <filesystem>)
endif()
# `furrow loops` and `furrow run` find the shipped vocabulary in the source tree unless --vocab
# or $FURROW_VOCAB names another; `furrow demo` caches its simulated field in the build folder
# unless --cache or $FURROW_CACHE.
target_compile_definitions(furrow PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc"
  FURROW_BUILD_DIR="${PROJECT_BINARY_DIR}")
