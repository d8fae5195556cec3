# What the commands write (furrow_report): the outputs of `furrow run` on a short simulated run,
# of `furrow loops` on a hand-made run, and the SVG writer. One process: the RunReport tests share
# the two pipeline runs of run_fixture.hpp (rendered once, not once per test).
furrow_test(furrow_report_tests
  SOURCES run_report_test.cpp run_report_page_test.cpp loops_report_test.cpp svg_test.cpp
  DEPS furrow_report furrow_slam furrow_sim ONE_PROCESS)
target_compile_definitions(furrow_report_tests PRIVATE
  FURROW_DEFAULT_VOCAB="${PROJECT_SOURCE_DIR}/vocab/furrow_default.fvoc")
