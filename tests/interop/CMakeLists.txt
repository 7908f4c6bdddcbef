# Interoperability checks with the other tools themselves (issue 14): OSMnx and networkx load
# the GraphML and node-link exports. Skipped (exit 77) where Debian's python3-osmnx is missing.
if(NOT TARGET routegraph)
  return()
endif()
find_program(BASH_PROGRAM bash REQUIRED)
add_test(NAME interop.osmnx
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/osmnx-load-test.sh $<TARGET_FILE:routegraph>
                 ${PROJECT_SOURCE_DIR} ${ROUTEGRAPH_SHARED_DATA} ${CMAKE_CURRENT_BINARY_DIR}/osmnx-out)
set_tests_properties(interop.osmnx PROPERTIES LABELS "cli;interop" SKIP_RETURN_CODE 77 TIMEOUT 300)
