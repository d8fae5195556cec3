# The pipeline of `furrow run`: unit tests (short simulated logs) and end-to-end accuracy tests
# on the simulated field at half scale (label e2e).
furrow_test(furrow_slam_tests
  SOURCES pipeline_test.cpp loop_consistency_test.cpp
  DEPS furrow_slam furrow_sim)
target_compile_definitions(furrow_slam_tests PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
furrow_test(furrow_slam_e2e_tests
  SOURCES pipeline_e2e_test.cpp
  DEPS furrow_slam furrow_sim furrow_eval
  LABEL e2e)
target_compile_definitions(furrow_slam_e2e_tests PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
# Loop acceptance on the issue-17 log: drifted odometry (a degraded right image), with and
# without injected aliased loops; renders on one thread.
furrow_test(furrow_slam_loops_e2e_tests
  SOURCES loop_acceptance_e2e_test.cpp
  DEPS furrow_slam furrow_sim furrow_eval opencv_imgproc
  LABEL e2e PROCESSORS 1)
target_compile_definitions(furrow_slam_loops_e2e_tests PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
# The loop's geometric check on real pairs of ../shared/data (KITTI raw, EuRoC) against their
# ground truth; skipped without it.
furrow_test(furrow_slam_real_pairs_e2e_tests
  SOURCES loop_real_pairs_e2e_test.cpp
  DEPS furrow_slam furrow_datasets furrow_eval
  LABEL e2e)
