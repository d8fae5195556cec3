# `furrow simulate` as a process: bad arguments exit 2 with one line; a small run writes a
# complete furrow log (check_simulate.cmake).
set(SIM_OUT ${CMAKE_CURRENT_BINARY_DIR}/simulate_out)
furrow_cli_test(simulate_negative_scale 2 ARGS simulate -o ${SIM_OUT}_neg --scale -1
  ERR "--scale" ERR_LINES 1)
furrow_cli_test(simulate_unknown_scenario 2 ARGS simulate -o ${SIM_OUT}_bad --scenario vineyard
  ERR "vineyard" ERR_LINES 1)
furrow_cli_test(simulate_unwritable_folder 2 ARGS simulate -o /proc/furrow-sim --duration-s 0.2
  --scale 0.25 ERR "cannot create" ERR_LINES 1)
furrow_cli_test(simulate_too_short 2 ARGS simulate -o ${SIM_OUT}_short --duration-s 1e-9
  ERR "--duration-s: must give at least 2 frames \\(0.2 s at 10 Hz\\)" ERR_LINES 1
  NO_PATH ${SIM_OUT}_short)
add_test(NAME cli.simulate_writes_a_furrow_log
         COMMAND ${CMAKE_COMMAND} -DFURROW=$<TARGET_FILE:furrow> -DOUT=${SIM_OUT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_simulate.cmake)
set_tests_properties(cli.simulate_writes_a_furrow_log PROPERTIES LABELS unit)
# The camera model: --camera names a preset, --sensor KEY=VALUE overrides one of its keys.
furrow_cli_test(simulate_unknown_camera 2 ARGS simulate -o ${SIM_OUT}_cam --camera fisheye
  ERR "fisheye" ERR_LINES 1)
furrow_cli_test(simulate_unknown_sensor_key 2 ARGS simulate -o ${SIM_OUT}_key --sensor gamma=2
  ERR "unknown key 'gamma'" ERR_LINES 1)
furrow_cli_test(simulate_sensor_out_of_range 2 ARGS simulate -o ${SIM_OUT}_range
  --sensor vignetting=2 ERR "--sensor vignetting: must be in" ERR_LINES 1)
furrow_cli_test(simulate_sensor_not_a_number 2 ARGS simulate -o ${SIM_OUT}_nan
  --sensor exposure_ms=fast ERR "--sensor exposure_ms: 'fast' is not a number" ERR_LINES 1)
furrow_cli_test(simulate_sensor_without_value 2 ARGS simulate -o ${SIM_OUT}_eq --sensor vignetting
  ERR "expected KEY=VALUE" ERR_LINES 1)
