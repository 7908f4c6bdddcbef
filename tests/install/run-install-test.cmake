# cmake -P script: install, configure + build the consumer, run it on a graph.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${GRAPH})
# The installed `routegraph edit` finds its web module (lib/.../routegraph/routegraph-web.so):
# it loads the module before reading any input, so a graph that does not exist must be the
# error it reports, not the module.
execute_process(COMMAND ${WORK_DIR}/prefix/bin/routegraph edit ${WORK_DIR}/no-such-graph.rgx --no-browser
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "no-such-graph" OR err MATCHES "module")
  message(FATAL_ERROR "installed routegraph edit: expected the missing graph as the error (${rc}): ${err}")
endif()
message(STATUS "installed routegraph edit: ${err}")
