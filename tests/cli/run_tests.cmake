# Process tests of `furrow run` and `furrow demo`. Included from tests/cli/CMakeLists.txt
# after loops_tests.cmake, whose fixtures simulate the logs: the tiny one (1 s, label unit) for
# arguments, bad input and targets, the 60 s field (label e2e) for a real run and its report in
# headless Chromium. Two broken copies of the tiny log are made by a fixture of their own.
set(RUN_OUT ${CMAKE_CURRENT_BINARY_DIR}/run_out)
set(RUN_NOIMAGES ${CMAKE_CURRENT_BINARY_DIR}/run_noimages_log)
set(RUN_CORRUPT ${CMAKE_CURRENT_BINARY_DIR}/run_corrupt_log)
set(RUN_BAD ${CMAKE_CURRENT_BINARY_DIR}/run_bad)
set(RUN_FILES trajectory_odometry.txt trajectory_loops.txt keyframes.csv loops.csv graph.g2o
              metrics.json run.yaml report.html)

add_test(NAME cli.run_make_broken_logs
         COMMAND ${CMAKE_COMMAND} -DSRC=${LOOPS_TINY} -DNO_IMAGES=${RUN_NOIMAGES}
                 -DCORRUPT=${RUN_CORRUPT} -DBAD_PREFIX=${RUN_BAD}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_broken_logs.cmake)
set_tests_properties(cli.run_make_broken_logs PROPERTIES LABELS unit FIXTURES_SETUP run_broken
                                                         FIXTURES_REQUIRED loops_tiny)

# A full disk (a 4 KiB file-size limit) while the outputs are written: one line naming the file
# in the output folder (not the staging folder), exit 2, no output folder, no staging folder.
add_test(NAME cli.run_write_error_leaves_nothing
         COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow>
                 "-DARGS=run|${LOOPS_TINY}|-o|${RUN_OUT}/disk_full/out"
                 -DLIMIT=8 "-DERR=disk_full/out/[a-z_.]+: write failed" -DNO_PATH=${RUN_OUT}/disk_full/out
                 -DPARENT=${RUN_OUT}/disk_full -P ${CMAKE_CURRENT_SOURCE_DIR}/check_write_error.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run_write_error_leaves_nothing PROPERTIES LABELS unit
                                                                  FIXTURES_REQUIRED loops_tiny)

# Bad input: one line on stderr, exit 2, and no output folder.
furrow_cli_test(run_missing_log 2 ARGS run /nonexistent/furrow-log -o ${RUN_OUT}/missing_log
  ERR "/nonexistent/furrow-log" ERR_LINES 1 CLEAN ${RUN_OUT}/missing_log
  NO_PATH ${RUN_OUT}/missing_log)
furrow_cli_test(run_no_output 2 ARGS run ${LOOPS_TINY} ERR "output" ERR_LINES 1)
furrow_cli_test(run_missing_vocab 2 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/missing_vocab
  --vocab /nonexistent/voc.fvoc ERR "/nonexistent/voc.fvoc: vocabulary not found" ERR_LINES 1
  CLEAN ${RUN_OUT}/missing_vocab NO_PATH ${RUN_OUT}/missing_vocab)
furrow_cli_test(run_bad_config_key 2 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/bad_key
  --config ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_key.yaml
  ERR "run_bad_key.yaml:key pipeline.loop_chi: unknown key" ERR_LINES 1
  CLEAN ${RUN_OUT}/bad_key NO_PATH ${RUN_OUT}/bad_key)
furrow_cli_test(run_no_images 2 ARGS run ${RUN_NOIMAGES} -o ${RUN_OUT}/no_images
  ERR "run_noimages_log" ERR_LINES 1 CLEAN ${RUN_OUT}/no_images NO_PATH ${RUN_OUT}/no_images)
furrow_cli_test(run_corrupt_strict 2 ARGS run ${RUN_CORRUPT} -o ${RUN_OUT}/strict --strict
  ERR "left/000005.png" ERR_LINES 1 CLEAN ${RUN_OUT}/strict NO_PATH ${RUN_OUT}/strict)
furrow_cli_test(run_bad_align 2 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/bad_align --align rigid
  ERR "--align.*rigid" ERR_LINES 1 CLEAN ${RUN_OUT}/bad_align NO_PATH ${RUN_OUT}/bad_align)
furrow_cli_test(run_bad_max_ate 2 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/bad_max_ate --max-ate -1
  ERR "--max-ate" ERR_LINES 1 CLEAN ${RUN_OUT}/bad_max_ate NO_PATH ${RUN_OUT}/bad_max_ate)
furrow_cli_test(run_bad_inject 2 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/bad_inject
  --inject-false-loops 1.5 ERR "--inject-false-loops.*\\[0, 1\\]" ERR_LINES 1
  CLEAN ${RUN_OUT}/bad_inject NO_PATH ${RUN_OUT}/bad_inject)

# Issue 19: degenerate input ends at once with one line and no output folder.
furrow_cli_test(run_implausible_fx 2 ARGS run ${RUN_BAD}_FX -o ${RUN_OUT}/fx
  ERR "run_bad_FX/calib.yaml: focal length fx 1e\\+12 px gives a .* deg field of view" ERR_LINES 1
  CLEAN ${RUN_OUT}/fx NO_PATH ${RUN_OUT}/fx)
furrow_cli_test(run_implausible_baseline 2 ARGS run ${RUN_BAD}_BASE -o ${RUN_OUT}/base
  ERR "calib.yaml: baseline 1e-09 m is implausible" ERR_LINES 1 CLEAN ${RUN_OUT}/base
  NO_PATH ${RUN_OUT}/base)
furrow_cli_test(run_width_mismatch 2 ARGS run ${RUN_BAD}_WIDTH -o ${RUN_OUT}/width
  ERR "left/000000.png: image is [0-9]+x[0-9]+ but the calibration says" ERR_LINES 1
  CLEAN ${RUN_OUT}/width NO_PATH ${RUN_OUT}/width)
furrow_cli_test(run_gt_no_overlap 2 ARGS run ${LOOPS_TINY} --gt ${RUN_BAD}_gt_far.txt
  -o ${RUN_OUT}/gt_far ERR "run_bad_gt_far.txt: ground truth covers none of the 10 frames"
  ERR_LINES 1 CLEAN ${RUN_OUT}/gt_far NO_PATH ${RUN_OUT}/gt_far)
furrow_cli_test(run_config_depth_order 2 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/depth_order
  --config ${CMAKE_CURRENT_SOURCE_DIR}/run_depth_order.yaml
  ERR "min_depth_m: value 60 must be less than frontend.stereo.max_depth_m \\(50\\)" ERR_LINES 1
  CLEAN ${RUN_OUT}/depth_order NO_PATH ${RUN_OUT}/depth_order)
# A truncated PNG: one line of furrow's (libpng printed two of its own before), for
# `dataset info --check` an error, for `furrow run` a gap.
furrow_cli_test(dataset_check_truncated_png 2 ARGS dataset info ${RUN_BAD}_TRUNC --check
  ERR "left/000003.png: truncated PNG: chunk IDAT at byte [0-9]+ needs [0-9]+ bytes" ERR_LINES 1)
furrow_cli_test(run_truncated_png_gap 0 ARGS run ${RUN_BAD}_TRUNC -o ${RUN_OUT}/trunc --no-loops
  ERR "warning: frame 3: .*left/000003.png: truncated PNG.*treated as a gap" ERR_LINES 1
  CLEAN ${RUN_OUT}/trunc)
# An output name taken by a folder: refused before any work, the folder untouched.
add_test(NAME cli.run_make_blocked_output
         COMMAND ${CMAKE_COMMAND} -E make_directory ${RUN_OUT}/blocked/metrics.json)
set_tests_properties(cli.run_make_blocked_output PROPERTIES LABELS unit
                                                            FIXTURES_SETUP run_blocked)
furrow_cli_test(run_output_blocked 2 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/blocked
  ERR "blocked/metrics.json: is in the way of an output: not a regular file" ERR_LINES 1
  NO_PATH ${RUN_OUT}/blocked/trajectory_loops.txt NEEDS run_blocked)
# An earlier run's file that this run does not write (a bag run's ground truth) is removed.
add_test(NAME cli.run_make_stale_output
         COMMAND sh -c "mkdir -p '${RUN_OUT}/stale' && echo stale > '${RUN_OUT}/stale/ground_truth.txt'")
set_tests_properties(cli.run_make_stale_output PROPERTIES LABELS unit FIXTURES_SETUP run_stale)
furrow_cli_test(run_stale_output_removed 0 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/stale --no-loops
  FILES ${RUN_OUT}/stale/trajectory_loops.txt NO_PATH ${RUN_OUT}/stale/ground_truth.txt
  NEEDS run_stale)

# An unreadable image in the middle: a warning naming it, a gap, the run completes.
furrow_cli_test(run_corrupt_gap 0 ARGS run ${RUN_CORRUPT} -o ${RUN_OUT}/gap --no-loops
  ERR "warning: frame 5: .*left/000005.png.*treated as a gap" CLEAN ${RUN_OUT}/gap
  OUT "10 frames \\([0-9]+ tracked, [0-9]+ lost, 1 unreadable\\)")

# A whole run of the tiny log: every output file, the summary lines.
set(files "")
foreach(f ${RUN_FILES})
  string(APPEND files "${RUN_OUT}/tiny/${f}|")
endforeach()
furrow_cli_test(run_tiny 0 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/tiny CLEAN ${RUN_OUT}/tiny
  FILES "${files}"
  OUT "run: 10 frames .*ATE \\(se3\\): odometry [0-9.]+ m -> with loops [0-9.]+ m.*real-time factor.*metrics: .*metrics.json")

# Targets for users' accuracy tests: missed -> exit 3 with one line; met -> exit 0.
furrow_cli_test(run_max_ate_missed 3 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/max_ate --no-loops
  --max-ate 0.000001 ERR "target missed: ATE [0-9.]+ m > --max-ate 1e-06 m" ERR_LINES 1)
furrow_cli_test(run_max_ate_met 0 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/max_ate_met --no-loops
  --max-ate 1)
furrow_cli_test(run_min_loops_missed 3 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/min_loops
  --min-loops 1 ERR "target missed: 0 loops accepted < --min-loops 1" ERR_LINES 1)
furrow_cli_test(run_drift_uncheckable 3 ARGS run ${LOOPS_TINY} -o ${RUN_OUT}/drift --no-loops
  --max-drift-pct 1 ERR "--max-drift-pct cannot be checked" ERR_LINES 1)
furrow_cli_test(demo_help 0 ARGS demo --help OUT "--cache.*--vocab")

foreach(t run_gt_no_overlap run_config_depth_order run_output_blocked run_stale_output_removed)
  set_property(TEST cli.${t} APPEND PROPERTY FIXTURES_REQUIRED loops_tiny)
endforeach()
foreach(t run_gt_no_overlap run_implausible_fx run_implausible_baseline run_width_mismatch
          dataset_check_truncated_png run_truncated_png_gap)
  set_property(TEST cli.${t} APPEND PROPERTY FIXTURES_REQUIRED "loops_tiny;run_broken")
endforeach()
foreach(t run_no_output run_missing_vocab run_bad_config_key run_bad_align run_bad_max_ate
          run_bad_inject run_tiny run_max_ate_missed run_max_ate_met run_min_loops_missed run_drift_uncheckable)
  set_tests_properties(cli.${t} PROPERTIES FIXTURES_REQUIRED loops_tiny)
endforeach()
foreach(t run_no_images run_corrupt_strict run_corrupt_gap)
  set_tests_properties(cli.${t} PROPERTIES FIXTURES_REQUIRED "loops_tiny;run_broken")
endforeach()

# The 60 s field: loops close, the targets hold, the report loads in a real browser.
furrow_cli_test(run_field 0 ARGS run ${LOOPS_FIELD} -o ${RUN_OUT}/field --min-loops 1
  --max-ate 0.1 --max-drift-pct 1 CLEAN ${RUN_OUT}/field
  OUT "loops: [0-9]+ candidates, [0-9]+ failed the geometric check, [1-9][0-9]* verified: [1-9][0-9]* accepted.*accepted loops: [0-9]+ helpful, [0-9]+ neutral, 0 harmful")
set_tests_properties(cli.run_field PROPERTIES LABELS e2e FIXTURES_REQUIRED loops_field
                                              FIXTURES_SETUP run_field TIMEOUT 600)
furrow_cli_test(run_field_drift_missed 3 ARGS run ${LOOPS_FIELD} -o ${RUN_OUT}/field_drift
  --no-loops --max-drift-pct 0.001
  ERR "target missed: KITTI drift [0-9.]+ % > --max-drift-pct 0.001 %" ERR_LINES 1)
set_tests_properties(cli.run_field_drift_missed PROPERTIES LABELS e2e
                                                           FIXTURES_REQUIRED loops_field)
add_test(NAME cli.run_report_chromium
         COMMAND ${CMAKE_COMMAND} -DREPORT=${RUN_OUT}/field/report.html -DMIN_SVG=4
                 -DPROFILE=${RUN_OUT}/chromium-profile
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report.cmake)
set_tests_properties(cli.run_report_chromium PROPERTIES LABELS e2e FIXTURES_REQUIRED run_field
                                                        SKIP_REGULAR_EXPRESSION "SKIP: ")

# Real images: the EuRoC micro sequence (95 frames, the vehicle almost still), its cam0 ground
# truth; the run completes with every frame tracked.
set(EUROC ${SHARED_DATA}/stereo/euroc_micro_V101)
furrow_cli_test(run_euroc_real 0 ARGS run ${EUROC} -o ${RUN_OUT}/euroc
  --gt ${EUROC}/V101_leftcam_groundtruth.txt --gt-frame cam0 CLEAN ${RUN_OUT}/euroc
  OUT "run: 95 frames \\(95 tracked, 0 lost, 0 unreadable\\).*ATE \\(se3\\): odometry 0\\.00[0-9]+ m"
  REQUIRES ${EUROC})
set_tests_properties(cli.run_euroc_real PROPERTIES LABELS e2e)  # minutes under ASan (Debug)

# furrow demo on a tiny field (its own cache folder): the table, then the cache is used.
set(DEMO_CACHE ${CMAKE_CURRENT_BINARY_DIR}/demo_cache)
furrow_cli_test(demo_tiny 0 ARGS demo -o ${RUN_OUT}/demo --cache ${DEMO_CACHE} --scale 0.25
  --duration-s 2 CLEAN ${DEMO_CACHE}
  OUT "simulated 20 stereo pairs.*distance travelled .*ATE without loops .*ATE with loops .*report .*report.html")
furrow_cli_test(demo_tiny_cached 0 ARGS demo -o ${RUN_OUT}/demo2 --cache ${DEMO_CACHE} --scale 0.25
  --duration-s 2 OUT "from the cache")
set_tests_properties(cli.demo_tiny PROPERTIES FIXTURES_SETUP demo_cache)
set_tests_properties(cli.demo_tiny_cached PROPERTIES FIXTURES_REQUIRED demo_cache)

# KITTI input (the tiny log laid out as a KITTI sequence): KITTI trajectories as well, one pose
# for every frame (lost frames hold the last pose) so that line numbers stay frame indices.
set(RUN_KITTI ${CMAKE_CURRENT_BINARY_DIR}/run_kitti_seq)
add_test(NAME cli.run_make_kitti_log
         COMMAND ${CMAKE_COMMAND} -DSRC=${LOOPS_TINY} -DDST=${RUN_KITTI}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_kitti_log.cmake)
set_tests_properties(cli.run_make_kitti_log PROPERTIES LABELS unit FIXTURES_SETUP run_kitti
                                                       FIXTURES_REQUIRED loops_tiny)
furrow_cli_test(run_kitti 0 ARGS run ${RUN_KITTI} -o ${RUN_OUT}/kitti --gt ${RUN_KITTI}/poses.tum
  CLEAN ${RUN_OUT}/kitti OUT "run: 10 frames .*ATE \\(se3\\)"
  FILES "${RUN_OUT}/kitti/trajectory_loops.kitti|${RUN_OUT}/kitti/trajectory_odometry.kitti")
set_tests_properties(cli.run_kitti PROPERTIES FIXTURES_REQUIRED "loops_tiny;run_kitti"
                                              FIXTURES_SETUP run_kitti_out)
furrow_cli_test(run_kitti_every_frame 0 ARGS eval ${RUN_OUT}/kitti/trajectory_odometry.kitti
  ${RUN_OUT}/kitti/trajectory_loops.kitti --json OUT "\"matched\": 10,")
set_tests_properties(cli.run_kitti_every_frame PROPERTIES FIXTURES_REQUIRED run_kitti_out)

# metrics.json is valid JSON with every key it documents (the tiny run and the field run).
add_test(NAME cli.run_tiny_metrics
         COMMAND ${CMAKE_COMMAND} -DMETRICS=${RUN_OUT}/tiny/metrics.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_metrics.cmake)
set_tests_properties(cli.run_tiny_metrics PROPERTIES LABELS unit FIXTURES_REQUIRED run_tiny_out)
set_tests_properties(cli.run_tiny PROPERTIES FIXTURES_SETUP run_tiny_out)
add_test(NAME cli.run_field_metrics
         COMMAND ${CMAKE_COMMAND} -DMETRICS=${RUN_OUT}/field/metrics.json -DMIN_LEDGER=1
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_metrics.cmake)
set_tests_properties(cli.run_field_metrics PROPERTIES LABELS e2e FIXTURES_REQUIRED run_field)
