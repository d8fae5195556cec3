# furrow_report: what the commands write, as strings (the caller writes them atomically): the
# outputs of `furrow run` (metrics.json, CSVs, the final graph, run.yaml, report.html) and of
# `furrow loops`, and the SVG plots of both and of `furrow eval`.
furrow_library(furrow_report
  SOURCES src/svg.cpp src/run_report.cpp src/run_report_html.cpp src/loops_report.cpp
          src/loops_plots.cpp
  PUBLIC_DEPS furrow_core furrow_slam furrow_eval)
