furrow_test(furrow_eval_tests
  SOURCES association_test.cpp alignment_test.cpp metrics_test.cpp kitti_drift_test.cpp
          eval_test.cpp kitti00_test.cpp loop_metrics_test.cpp
  DEPS furrow_eval)
