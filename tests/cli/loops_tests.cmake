# Process tests of `furrow loops`. Included from tests/cli/CMakeLists.txt, which defines
# furrow_cli_test. Two simulated logs are made by CTest fixtures: a tiny one (1 s, scale 0.25,
# fast, label unit) for the argument checks, and 60 s of the field at scale 0.5 (its north
# headland is driven again from ~45 s; label e2e, ~40 s to render) for the detections.
set(LOOPS_TINY ${CMAKE_CURRENT_BINARY_DIR}/loops_tiny_log)
set(LOOPS_FIELD ${CMAKE_CURRENT_BINARY_DIR}/loops_field60_log)
set(LOOPS_OUT ${CMAKE_CURRENT_BINARY_DIR}/loops_field60_out)

add_test(NAME cli.loops_make_tiny_log
         COMMAND $<TARGET_FILE:furrow> simulate -o ${LOOPS_TINY} --scale 0.25 --duration-s 1 --force)
set_tests_properties(cli.loops_make_tiny_log PROPERTIES LABELS unit FIXTURES_SETUP loops_tiny)
add_test(NAME cli.loops_make_field_log
         COMMAND $<TARGET_FILE:furrow> simulate -o ${LOOPS_FIELD} --scale 0.5 --duration-s 60
                 --force)
# furrow simulate renders on every hardware thread (2 on CI): PROCESSORS 2.
set_tests_properties(cli.loops_make_field_log PROPERTIES LABELS e2e FIXTURES_SETUP loops_field
                                                         TIMEOUT 300 PROCESSORS 2)

# Bad input: one line on stderr, exit 2.
furrow_cli_test(loops_missing_log 2 ARGS loops /nonexistent/furrow-log
  ERR "/nonexistent/furrow-log" ERR_LINES 1)
furrow_cli_test(loops_no_log 2 ARGS loops ERR "LOG" ERR_LINES 1)
furrow_cli_test(loops_missing_vocab 2 ARGS loops ${LOOPS_TINY} --vocab /nonexistent/voc.fvoc
  ERR "/nonexistent/voc.fvoc: vocabulary not found" ERR_LINES 1)
furrow_cli_test(loops_bad_mode 2 ARGS loops ${LOOPS_TINY} --mode stereo
  ERR "--mode.*stereo" ERR_LINES 1)
furrow_cli_test(loops_bad_radius 2 ARGS loops ${LOOPS_TINY} --gt-radius -1
  ERR "--gt-radius" ERR_LINES 1)
furrow_cli_test(loops_verify_out_of_range 2 ARGS loops verify ${LOOPS_TINY} --query 0
  --match 10 ERR "--match: frame 10 is out of range: the log has 10 frames" ERR_LINES 1)
furrow_cli_test(loops_verify_same_frame 2 ARGS loops verify ${LOOPS_TINY} --query 4 --match 4
  ERR "--match: is the query frame \\(4\\): a loop needs two different frames" ERR_LINES 1)
furrow_cli_test(loops_verify_missing_log 2 ARGS loops verify /nonexistent/furrow-log --query 0
  --match 1 ERR "/nonexistent/furrow-log" ERR_LINES 1)
furrow_cli_test(loops_env_vocab_missing 2 RAW
  ARGS ${CMAKE_COMMAND} -E env FURROW_VOCAB=/nonexistent/env.fvoc $<TARGET_FILE:furrow> loops
       ${LOOPS_TINY}
  ERR "/nonexistent/env.fvoc: vocabulary not found ..FURROW_VOCAB" ERR_LINES 1)

# A tiny log runs end to end (no revisit: no detection) and one pair is explained.
furrow_cli_test(loops_tiny_json 0 ARGS loops ${LOOPS_TINY} --json
  OUT "^{.*\"keyframes\": [1-9][0-9]*, \"detections\": 0, .*\"status_counts\": {\"LOOP_DETECTED\": 0, \"CLOSE_MATCHES_ONLY\": [1-9].*\"timing_ms\": {\"bow\": {\"count\"")
furrow_cli_test(loops_verify_json 0 ARGS loops verify ${LOOPS_TINY} --query 9 --match 0 --json
  OUT "^{\"query\": 9, \"match\": 0, \"status\": \"[A-Z_]+\", .*\"matches_left\": [0-9]+, .*\"inliers\": -?[0-9]+.*\"gt_distance_m\": [0-9.]+")
furrow_cli_test(loops_verify_text 0 ARGS loops verify ${LOOPS_TINY} --query 1 --match 0
  OUT "ratio matches left [0-9]+, right .*status [A-Z_]+.*ground truth: cameras [0-9.]+ m apart")
foreach(t loops_missing_vocab loops_bad_mode loops_bad_radius loops_verify_out_of_range
          loops_verify_same_frame
          loops_env_vocab_missing loops_tiny_json loops_verify_json loops_verify_text)
  set_tests_properties(cli.${t} PROPERTIES FIXTURES_REQUIRED loops_tiny)
endforeach()

# The field's first headland revisit: at least one correct loop and no wrong one, keyframes from
# the ground truth (the paper's protocol) and from the frontend; outputs written.
furrow_cli_test(loops_field_gt_keyframes 0 ARGS loops ${LOOPS_FIELD} --keyframes-from-gt --json
  -o ${LOOPS_OUT}
  OUT "\"correct\": [1-9][0-9]*, \"wrong\": 0, \"precision\": 1, ")
furrow_cli_test(loops_field_frontend 0 ARGS loops ${LOOPS_FIELD} --json
  OUT "\"correct\": [1-9][0-9]*, \"wrong\": 0, \"precision\": 1, ")
# A pair of the revisit (frame 473 drives over frame 74, 10 cm apart): the pose within 2 cm.
furrow_cli_test(loops_field_verify 0 ARGS loops verify ${LOOPS_FIELD} --query 473 --match 74
  --json OUT "\"status\": \"LOOP_DETECTED\", .*\"T_m_q\": {\"t\": \\[.*\"translation_error_m\": 0\\.0(0|1)[0-9]*, ")
add_test(NAME cli.loops_field_outputs
         COMMAND ${CMAKE_COMMAND} -E cat ${LOOPS_OUT}/loops.csv ${LOOPS_OUT}/loops_map.svg
                 ${LOOPS_OUT}/loops_errors.svg ${LOOPS_OUT}/loops.json)
set_tests_properties(cli.loops_field_outputs PROPERTIES
  PASS_REGULAR_EXPRESSION "^query_id,query_frame,.*,LOOP_DETECTED,.*</svg>.*</svg>.*\"precision\": 1"
  DEPENDS cli.loops_field_gt_keyframes)
foreach(t loops_field_gt_keyframes loops_field_frontend loops_field_verify loops_field_outputs)
  set_tests_properties(cli.${t} PROPERTIES LABELS e2e FIXTURES_REQUIRED loops_field)
endforeach()
