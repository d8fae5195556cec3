# Unit tests of the loop detector: each stage on hand-made inputs, the geometric check on
# synthetic stereo points with a known relative pose (fast; also run under the sanitizers).
furrow_test(furrow_loop_tests
  SOURCES retrieval_test.cpp matching_test.cpp geometry_test.cpp detector_test.cpp
  DEPS furrow_loop
  LABEL unit)

# The simulator's field at scale 0.5 in the three modes (renders ~keyframes only; tens of seconds).
furrow_test(furrow_loop_e2e_tests
  SOURCES detector_e2e_test.cpp
  DEPS furrow_loop furrow_sim
  LABEL e2e)
