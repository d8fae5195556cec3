# A furrow command whose writes fail (a file-size limit, as a full disk): exit 2, one stderr line
# matching ERR (which names the file the user asked for), NO_PATH absent afterwards, and nothing
# hidden (a staging folder, a temporary) left in PARENT.
#   cmake -DFURROW=furrow -DARGS="run|log|-o|out" -DLIMIT=8 -DERR=regex -DNO_PATH=out
#         -DPARENT=folder -P check_write_error.cmake
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE_RECURSE ${NO_PATH})
file(MAKE_DIRECTORY ${PARENT})
execute_process(COMMAND sh -c "ulimit -f ${LIMIT} && exec \"$@\"" sh ${FURROW} ${args}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("exit ${code}\nstderr: ${err}")
if(NOT code STREQUAL "2")
  message(FATAL_ERROR "expected exit code 2, got ${code}")
endif()
if(NOT err MATCHES "^furrow: error: [^\n]*${ERR}[^\n]*\n$")
  message(FATAL_ERROR "expected one stderr line matching ${ERR}")
endif()
if(EXISTS ${NO_PATH})
  message(FATAL_ERROR "the failed write left ${NO_PATH}")
endif()
file(GLOB hidden LIST_DIRECTORIES true ${PARENT}/.*staging* ${PARENT}/.*.tmp.*)
if(hidden)
  message(FATAL_ERROR "the failed write left: ${hidden}")
endif()
