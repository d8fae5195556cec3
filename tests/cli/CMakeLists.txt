# Every process test of the furrow executable (exit codes, messages, files written), one file per
# subcommand; furrow_cli_test comes from tests/support/cli_test.cmake.
include(${PROJECT_SOURCE_DIR}/tests/support/cli_test.cmake)
set(SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)

furrow_cli_test(help 0 ARGS --help
  OUT "run.*demo.*simulate.*loops.*pgo.*eval.*vocab.*bag.*dataset")
furrow_cli_test(no_args 0 OUT "Subcommands")
furrow_cli_test(version 0 ARGS --version OUT "furrow [0-9]+\\.[0-9]+")
furrow_cli_test(unknown_subcommand 2 ARGS frobnicate ERR_LINES 1)
furrow_cli_test(dataset_missing_folder 2 ARGS dataset info /nonexistent/furrow-log
  ERR "/nonexistent/furrow-log" ERR_LINES 1)
furrow_cli_test(dataset_not_a_dataset 2 ARGS dataset info ${PROJECT_SOURCE_DIR}/config
  ERR "config" ERR_LINES 1)
furrow_cli_test(dataset_euroc 0 ARGS dataset info ${SHARED_DATA}/stereo/euroc_micro_V101
  OUT "euroc.*95 stereo pairs" REQUIRES ${SHARED_DATA}/stereo/euroc_micro_V101)
include(simulate_tests.cmake)
include(vocab_tests.cmake)
include(eval_tests.cmake)
include(pgo_tests.cmake)
include(loops_tests.cmake)
include(run_tests.cmake)
include(bag_tests.cmake)
include(bag_damage_tests.cmake)
