# The bad-input corpus (README.md): one test runs every case of cases.txt. Label "corpus".
if(NOT TARGET routegraph)
  return()
endif()
find_program(BASH_PROGRAM bash REQUIRED)
add_test(NAME corpus.bad-input
         COMMAND ${BASH_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/run-corpus.sh $<TARGET_FILE:routegraph>)
set_tests_properties(corpus.bad-input PROPERTIES LABELS corpus TIMEOUT 900)
