# `furrow pgo` whose write fails (a file-size limit of 512 bytes, as a full disk): exit 2, one
# stderr line naming the output, and the output folder left empty (no output, no temporary).
#   cmake -DFURROW=path/to/furrow -DGRAPH=in.g2o -DOUT=folder -P check_pgo_write_error.cmake
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND sh -c "ulimit -f 1 && exec \"$0\" pgo \"$1\" -o \"$2\"" ${FURROW}
                        ${GRAPH} ${OUT}/out.g2o
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("exit ${code}\nstdout: ${out}\nstderr: ${err}")
if(NOT code STREQUAL "2")
  message(FATAL_ERROR "expected exit code 2, got ${code}")
endif()
if(NOT err MATCHES "^furrow: error: [^\n]*out\\.g2o: write failed[^\n]*\n$")
  message(FATAL_ERROR "expected one stderr line naming out.g2o")
endif()
file(GLOB left LIST_DIRECTORIES true ${OUT}/* ${OUT}/.*)
if(left)
  message(FATAL_ERROR "the failed write left: ${left}")
endif()
