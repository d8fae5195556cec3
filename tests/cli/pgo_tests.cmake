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

# Bad input (issue 19): one line naming the file, the line and the problem, exit 2, nothing
# written; Ceres never prints.
set(PGO_OUT ${CMAKE_CURRENT_BINARY_DIR}/pgo_bad_out.g2o)
furrow_cli_test(pgo_empty 2 ARGS pgo tests/cli/pgo_empty.g2o -o ${PGO_OUT}
  ERR "pgo_empty.g2o: no vertices" ERR_LINES 1 CLEAN ${PGO_OUT} NO_PATH ${PGO_OUT})
furrow_cli_test(pgo_quaternion_not_unit 2 ARGS pgo tests/cli/pgo_bad_values.g2o -o ${PGO_OUT}
  ERR "pgo_bad_values.g2o:line 2: quaternion norm 1e\\+300 is not 1" ERR_LINES 1
  CLEAN ${PGO_OUT} NO_PATH ${PGO_OUT})
furrow_cli_test(pgo_huge_information 2 ARGS pgo tests/cli/pgo_huge_information.g2o -o ${PGO_OUT}
  ERR "pgo_huge_information.g2o:line 3: information entry 1e\\+300 is beyond 1e\\+12" ERR_LINES 1
  CLEAN ${PGO_OUT} NO_PATH ${PGO_OUT})
furrow_cli_test(pgo_huge_translation 2 ARGS pgo tests/cli/pgo_huge_translation.g2o -o ${PGO_OUT}
  ERR "pgo_huge_translation.g2o:line 5: translation of 2e\\+200 m is beyond" ERR_LINES 1
  CLEAN ${PGO_OUT} NO_PATH ${PGO_OUT})
furrow_cli_test(pgo_id_out_of_range 2 ARGS pgo tests/cli/pgo_big_id.g2o -o ${PGO_OUT}
  ERR "pgo_big_id.g2o:line 2: vertex id 3000000000 is out of range" ERR_LINES 1
  CLEAN ${PGO_OUT} NO_PATH ${PGO_OUT})
furrow_cli_test(pgo_binary_garbage 2 ARGS pgo tests/cli/pgo_garbage.g2o -o ${PGO_OUT}
  ERR "pgo_garbage.g2o:line 1: unsupported record '\\\\x1b.31m\\\\xff\\\\xfeAAAAA+\\.\\.\\.'"
  ERR_LINES 1 CLEAN ${PGO_OUT} NO_PATH ${PGO_OUT})
foreach(option robust-scale loop-chi2)
  furrow_cli_test(pgo_${option}_nan 2 ARGS pgo tests/cli/pgo_ok.g2o -o ${PGO_OUT} --${option} nan
    ERR "--${option}: must be a finite number" ERR_LINES 1 CLEAN ${PGO_OUT} NO_PATH ${PGO_OUT})
endforeach()
furrow_cli_test(pgo_threads_absurd 2 ARGS pgo tests/cli/pgo_ok.g2o -o ${PGO_OUT} --threads 100000
  ERR "--threads: must be in \\[1, 256\\]" ERR_LINES 1)
furrow_cli_test(pgo_ok 0 ARGS pgo tests/cli/pgo_ok.g2o -o ${CMAKE_CURRENT_BINARY_DIR}/pgo_ok_out.g2o
  OUT "3 vertices, 3 edges" ERR_LINES 0 FILES ${CMAKE_CURRENT_BINARY_DIR}/pgo_ok_out.g2o)
# A write error (a file-size limit, as a full disk) leaves neither the output nor a temporary.
if(EXISTS ${POSE_GRAPHS}/tinyGrid3D.g2o)
  set(limited ${CMAKE_CURRENT_BINARY_DIR}/pgo_limited)
  add_test(NAME cli.pgo_write_error_leaves_nothing
           COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow>
                   "-DARGS=pgo|${POSE_GRAPHS}/tinyGrid3D.g2o|-o|${limited}/out.g2o" -DLIMIT=1
                   "-DERR=out\\.g2o: write failed" -DNO_PATH=${limited}/out.g2o -DPARENT=${limited}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_write_error.cmake)
  set_tests_properties(cli.pgo_write_error_leaves_nothing PROPERTIES LABELS unit)
endif()
