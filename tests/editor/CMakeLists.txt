# `routegraph edit`: API tests (every op, token, 422, 409, recovery) and the browser test
# (headless Chromium through Selenium; skipped where Debian's chromium, chromium-driver or
# python3-selenium is missing). Debian's python3 on purpose: a python3 earlier on PATH may lack
# python3-selenium. Label "editor".
if(NOT TARGET routegraph)
  return()
endif()
set(editor_python /usr/bin/python3)
if(NOT EXISTS ${editor_python})
  message(STATUS "tests/editor: ${editor_python} missing, editor tests not added")
  return()
endif()
foreach(test api browser)
  add_test(NAME editor.${test}
           COMMAND ${editor_python} ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.py $<TARGET_FILE:routegraph>
                   ${CMAKE_CURRENT_SOURCE_DIR}/fixture ${CMAKE_CURRENT_BINARY_DIR}/${test})
  set_tests_properties(editor.${test} PROPERTIES LABELS editor TIMEOUT 180 SKIP_RETURN_CODE 77
                       FIXTURES_REQUIRED editor.work)
endforeach()
add_test(NAME editor.work COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/api
                                  ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(editor.work PROPERTIES FIXTURES_SETUP editor.work LABELS editor)
