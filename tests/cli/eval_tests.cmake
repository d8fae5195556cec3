# Process tests of `furrow eval`. Included from tests/cli/CMakeLists.txt, which defines
# furrow_cli_test and SHARED_DATA. Fixtures are the eval_* files beside this one.
set(EVAL_FIXTURES tests/cli)
set(KITTI00 ${SHARED_DATA}/trajectories/kitti00)

furrow_cli_test(eval_kitti00_table 0 ARGS eval ${KITTI00}/KITTI_00_gt.txt
  ${KITTI00}/KITTI_00_ORB.txt
  OUT "alignment se3.*4541 +0/0 +1\\.0000 \\| 1\\.30345 1\\.15700 1\\.06562 [0-9.]+ [0-9.]+ 3\\.58795.* 0\\.6997 +0\\.2533 "
  REQUIRES ${KITTI00})
furrow_cli_test(eval_kitti00_json 0 ARGS eval ${KITTI00}/KITTI_00_gt.txt
  ${KITTI00}/KITTI_00_ORB.txt --json
  OUT "^{.*\"alignment\": \"se3\".*\"matched\": 4541.*\"rmse\": 1\\.3034.*\"kitti\": {.*\"t_err_pct\": 0\\.699.*\"length_m\""
  REQUIRES ${KITTI00})
furrow_cli_test(eval_kitti00_sim3 0 ARGS eval ${KITTI00}/KITTI_00_gt.txt
  ${KITTI00}/KITTI_00_ORB.txt --align sim3 --json OUT "\"alignment\": \"sim3\",.*\"scale\": 1\\.004"
  REQUIRES ${KITTI00})
furrow_cli_test(eval_kitti00_two_estimates 0 ARGS eval ${KITTI00}/KITTI_00_gt.txt
  ${KITTI00}/KITTI_00_ORB.txt ${KITTI00}/KITTI_00_gt.txt --json
  --json-out ${CMAKE_CURRENT_BINARY_DIR}/eval_two.json --plot ${CMAKE_CURRENT_BINARY_DIR}/eval_two.svg
  OUT "^\\[\n  {.*\"rmse\": 1\\.3034.*},\n  {.*\"rmse\": 0[,.].*}\n\\]" REQUIRES ${KITTI00})
furrow_cli_test(eval_tum_by_stamp 0 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
  ${EVAL_FIXTURES}/eval_late.tum --offset -49.99 --align none
  OUT "association by stamp.* 3 +1/0 ")

# --json-out and --plot are both written or neither: an unwritable plot leaves no JSON.
furrow_cli_test(eval_plot_unwritable_leaves_no_json 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
  ${EVAL_FIXTURES}/eval_ref.tum --json-out ${CMAKE_CURRENT_BINARY_DIR}/eval_nojson.json
  --plot /nonexistent-furrow/plot.svg ERR "plot.svg: cannot write" ERR_LINES 1
  CLEAN ${CMAKE_CURRENT_BINARY_DIR}/eval_nojson.json NO_PATH ${CMAKE_CURRENT_BINARY_DIR}/eval_nojson.json)
# A full disk while eval writes its two files: neither is left, nor a temporary.
add_test(NAME cli.eval_write_error_leaves_nothing
         COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow>
                 "-DARGS=eval|${EVAL_FIXTURES}/eval_ref.tum|${EVAL_FIXTURES}/eval_ref.tum|--json-out|${CMAKE_CURRENT_BINARY_DIR}/eval_full/e.json|--plot|${CMAKE_CURRENT_BINARY_DIR}/eval_full/e.svg"
                 -DLIMIT=8 "-DERR=eval_full/e.svg: write failed"
                 -DNO_PATH=${CMAKE_CURRENT_BINARY_DIR}/eval_full/e.json
                 -DPARENT=${CMAKE_CURRENT_BINARY_DIR}/eval_full
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_write_error.cmake
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.eval_write_error_leaves_nothing PROPERTIES LABELS unit)
furrow_cli_test(eval_kitti_lengths_differ 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.kitti
  ${EVAL_FIXTURES}/eval_short.kitti ERR "eval_short.kitti: holds 4 poses.*eval_ref.kitti holds 5"
  ERR_LINES 1)
furrow_cli_test(eval_no_common_stamps 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
  ${EVAL_FIXTURES}/eval_late.tum ERR "eval_late.tum: 0 stamps match" ERR_LINES 1)
furrow_cli_test(eval_single_pose 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.kitti
  ${EVAL_FIXTURES}/eval_single.kitti ERR "eval_single.kitti: holds a single pose" ERR_LINES 1)
furrow_cli_test(eval_nan 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.kitti
  ${EVAL_FIXTURES}/eval_nan.kitti ERR "eval_nan.kitti:line 3: .*nan" ERR_LINES 1)
furrow_cli_test(eval_not_orthonormal 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.kitti
  ${EVAL_FIXTURES}/eval_badrot.kitti ERR "eval_badrot.kitti:line 2: rotation block is not orthonormal"
  ERR_LINES 1)
furrow_cli_test(eval_missing_file 2 ARGS eval /nonexistent/ref.txt ${EVAL_FIXTURES}/eval_ref.tum
  ERR "/nonexistent/ref.txt" ERR_LINES 1)
furrow_cli_test(eval_bad_alignment 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
  ${EVAL_FIXTURES}/eval_ref.tum --align bogus ERR "--align" ERR_LINES 1)

# Absurd values (issue 19): one line with the file and line, exit 2, no NaN/inf figures.
furrow_cli_test(eval_quaternion_not_unit 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
  ${EVAL_FIXTURES}/eval_quat_huge.tum
  ERR "eval_quat_huge.tum:line 2: quaternion norm 1e\\+300 is not 1" ERR_LINES 1)
furrow_cli_test(eval_position_absurd 2 ARGS eval ${EVAL_FIXTURES}/eval_far.tum
  ${EVAL_FIXTURES}/eval_ref.tum ERR "eval_far.tum:line 2: position 1e\\+308 m .*is beyond"
  ERR_LINES 1)
# No pair --rpe-delta apart: the RPE says n/a (table) or count 0 and null (JSON), never 0.
furrow_cli_test(eval_rpe_no_pairs 0 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
  ${EVAL_FIXTURES}/eval_ref.tum --rpe-delta 1e18 OUT "\\|      n/a      n/a \\|" ERR_LINES 0)
furrow_cli_test(eval_rpe_no_pairs_json 0 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
  ${EVAL_FIXTURES}/eval_ref.tum --rpe-delta 1e18 --json
  OUT "\"count\": 0,\n +\"trans_rmse\": null," ERR_LINES 0)
foreach(option max-dt offset rpe-delta)
  furrow_cli_test(eval_${option}_nan 2 ARGS eval ${EVAL_FIXTURES}/eval_ref.tum
    ${EVAL_FIXTURES}/eval_ref.tum --${option} nan ERR "--${option}: must be a finite number"
    ERR_LINES 1)
endforeach()
