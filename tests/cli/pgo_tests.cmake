# Process tests of `furrow pgo`. Included from tests/cli/CMakeLists.txt, which defines
# furrow_cli_test and SHARED_DATA. Fixtures are the pgo_* files beside this one.
set(POSE_GRAPHS ${SHARED_DATA}/pose_graphs)

furrow_cli_test(pgo_m3500_json 0 ARGS pgo ${POSE_GRAPHS}/m3500_old.g2o
  -o ${CMAKE_CURRENT_BINARY_DIR}/m3500_out.g2o --json
  OUT "^{.*\"vertices\": 3500, \"edges\": 5598, .*\"final_cost\": 73\\.03[0-9]*, .*\"termination\": \"converged\".*\"repaired_information\": 0, .*\"rejected_loops\": \\[\\]"
  REQUIRES ${POSE_GRAPHS}/m3500_old.g2o)
furrow_cli_test(pgo_parking_text 0 ARGS pgo ${POSE_GRAPHS}/parking-garage.g2o
  -o ${CMAKE_CURRENT_BINARY_DIR}/parking_out.g2o
  OUT "1661 vertices, 6275 edges.*final 0\\.63419.*information repaired: 3"
  REQUIRES ${POSE_GRAPHS}/parking-garage.g2o)
furrow_cli_test(pgo_missing_file 2 ARGS pgo /nonexistent/graph.g2o -o ${CMAKE_CURRENT_BINARY_DIR}/x.g2o
  ERR "/nonexistent/graph.g2o: cannot open" ERR_LINES 1)
furrow_cli_test(pgo_short_edge 2 ARGS pgo tests/cli/pgo_short_edge.g2o
  -o ${CMAKE_CURRENT_BINARY_DIR}/x.g2o ERR "pgo_short_edge.g2o:line 3: too few values" ERR_LINES 1)
furrow_cli_test(pgo_missing_vertex 2 ARGS pgo tests/cli/pgo_missing_vertex.g2o
  -o ${CMAKE_CURRENT_BINARY_DIR}/x.g2o ERR "pgo_missing_vertex.g2o:line 3: .*vertex 2" ERR_LINES 1)
furrow_cli_test(pgo_bad_robust 2 ARGS pgo tests/cli/pgo_short_edge.g2o -o x.g2o --robust maybe
  ERR "robust" ERR_LINES 1)
