furrow_test(furrow_sim_tests
  SOURCES simulator_test.cpp revisits_test.cpp
  DEPS furrow_sim opencv_features2d opencv_imgproc)

# Geometry and realism render dozens of full-size frames (minutes under the sanitizers): e2e.
furrow_test(furrow_sim_e2e_tests
  SOURCES geometry_test.cpp realism_test.cpp
  DEPS furrow_sim opencv_features2d opencv_imgproc
  LABEL e2e)

# `furrow simulate` as a process: bad arguments exit 2 with one line; a small run writes a
# complete furrow log.
if(NOT TARGET furrow)
  return()
endif()
set(SIM_CHECK_EXIT ${PROJECT_SOURCE_DIR}/tests/cli/check_exit.cmake)
function(furrow_sim_cli_test name code)
  cmake_parse_arguments(ARG "" "ERR" "ARGS" ${ARGN})
  string(REPLACE ";" "|" cmd "$<TARGET_FILE:furrow>;${ARG_ARGS}")
  add_test(NAME sim.cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" -DEXPECT_CODE=${code} "-DEXPECT_ERR=${ARG_ERR}"
                   -DEXPECT_ERR_LINES=1 -P ${SIM_CHECK_EXIT}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
set(SIM_OUT ${CMAKE_CURRENT_BINARY_DIR}/simulate_out)
furrow_sim_cli_test(negative_scale 2 ARGS simulate -o ${SIM_OUT}_neg --scale -1 ERR "--scale")
furrow_sim_cli_test(unknown_scenario 2 ARGS simulate -o ${SIM_OUT}_bad --scenario vineyard
                    ERR "vineyard")
furrow_sim_cli_test(unwritable_folder 2 ARGS simulate -o /proc/furrow-sim --duration-s 0.1
                    --scale 0.25 ERR "cannot create")
add_test(NAME sim.cli.writes_a_furrow_log
         COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow> -DOUT=${SIM_OUT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_simulate.cmake)
