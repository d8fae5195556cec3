# The furrow executable exercised as a process: exit codes and messages.
set(FURROW_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake)
set(SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)

# furrow_cli_test(NAME CODE ARGS... [OUT regex] [ERR regex] [ERR_LINES n] [REQUIRES path]
#                 [CLEAN path] [NO_PATH path] [FILES a|b|...])
function(furrow_cli_test name code)
  cmake_parse_arguments(ARG "" "OUT;ERR;ERR_LINES;REQUIRES;CLEAN;NO_PATH;FILES" "ARGS" ${ARGN})
  set(defs -DEXPECT_CODE=${code})
  if(DEFINED ARG_CLEAN)
    list(APPEND defs "-DCLEAN_PATH=${ARG_CLEAN}")
  endif()
  if(DEFINED ARG_NO_PATH)
    list(APPEND defs "-DEXPECT_NO_PATH=${ARG_NO_PATH}")
  endif()
  if(DEFINED ARG_FILES)
    list(APPEND defs "-DEXPECT_FILES=${ARG_FILES}")
  endif()
  foreach(key OUT ERR ERR_LINES)
    if(DEFINED ARG_${key})
      list(APPEND defs "-DEXPECT_${key}=${ARG_${key}}")
    endif()
  endforeach()
  if(DEFINED ARG_REQUIRES)
    list(APPEND defs "-DREQUIRE_PATH=${ARG_REQUIRES}")
  endif()
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:furrow>;${ARG_ARGS}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs} -P ${FURROW_CHECK}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS unit SKIP_REGULAR_EXPRESSION "SKIP: ")
endfunction()

furrow_cli_test(help 0 ARGS --help
  OUT "run.*demo.*simulate.*loops.*pgo.*eval.*vocab.*bag.*dataset")
furrow_cli_test(no_args 0 OUT "Subcommands")
furrow_cli_test(version 0 ARGS --version OUT "furrow [0-9]+\\.[0-9]+")
furrow_cli_test(unknown_subcommand 2 ARGS frobnicate ERR_LINES 1)
furrow_cli_test(dataset_missing_folder 2 ARGS dataset info /nonexistent/furrow-log
  ERR "/nonexistent/furrow-log" ERR_LINES 1)
furrow_cli_test(dataset_not_a_dataset 2 ARGS dataset info ${PROJECT_SOURCE_DIR}/config
  ERR "config" ERR_LINES 1)
furrow_cli_test(dataset_euroc 0 ARGS dataset info ${SHARED_DATA}/stereo/euroc_micro_V101
  OUT "euroc.*95 stereo pairs" REQUIRES ${SHARED_DATA}/stereo/euroc_micro_V101)
include(eval_tests.cmake)
include(pgo_tests.cmake)
include(loops_tests.cmake)
include(run_tests.cmake)
include(bag_tests.cmake)
