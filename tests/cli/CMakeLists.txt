# CLI tests: one CTest test per fixture directory tests/cli/<command>/{okay,fail}-<name>/,
# run by run-fixture.sh (convention in README.md). Label "cli".
if(NOT TARGET routegraph)
  return()
endif()
find_program(BASH_PROGRAM bash REQUIRED)
# Seconds per fixture; the sanitized build (scripts/sanitize.sh) runs them several times slower.
set(ROUTEGRAPH_CLI_TEST_TIMEOUT 60 CACHE STRING "time limit of one CLI fixture test, seconds")
file(GLOB fixtures LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/okay-* ${CMAKE_CURRENT_SOURCE_DIR}/*/fail-*)
foreach(fixture IN LISTS fixtures)
  if(NOT IS_DIRECTORY ${fixture})
    continue()
  endif()
  get_filename_component(name ${fixture} NAME)
  get_filename_component(command_dir ${fixture} DIRECTORY)
  get_filename_component(command ${command_dir} NAME)
  add_test(NAME cli.${command}.${name}
           COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run-fixture.sh $<TARGET_FILE:routegraph> ${fixture})
  set_tests_properties(cli.${command}.${name} PROPERTIES LABELS cli TIMEOUT ${ROUTEGRAPH_CLI_TEST_TIMEOUT})
endforeach()

# Issue 14: the three-level building through IndoorGML import, validation, every export and back.
add_test(NAME cli.levels-chain
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/levels-chain-test.sh $<TARGET_FILE:routegraph>
                 ${CMAKE_CURRENT_BINARY_DIR}/levels-chain-out)
set_tests_properties(cli.levels-chain PROPERTIES LABELS cli TIMEOUT 300)

# The README's main job, end to end (scripts/main-job.sh).
add_test(NAME cli.main-job
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/main-job-test.sh $<TARGET_FILE:routegraph>
                 ${CMAKE_CURRENT_BINARY_DIR}/main-job-out)
set_tests_properties(cli.main-job PROPERTIES LABELS cli TIMEOUT 300)

# The independent-graph matrix's visible rows (scripts/evaluate-independent.sh): never confident
# while wrong on graphs not made from the drive; the trajectory baseline still localizes.
add_test(NAME cli.independent-graphs
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/independent-graphs-test.sh $<TARGET_FILE:routegraph>
                 ${CMAKE_CURRENT_BINARY_DIR}/independent-graphs-out)
set_tests_properties(cli.independent-graphs PROPERTIES LABELS cli TIMEOUT 900)
