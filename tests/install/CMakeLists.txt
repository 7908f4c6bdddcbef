# Installs the project into a scratch prefix and builds a separate consumer project against it
# with find_package(RouteGraph): the exported targets must be usable as documented.
add_test(NAME install.find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DGRAPH=${PROJECT_SOURCE_DIR}/graphs/office-floor.rgx
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run-install-test.cmake)
set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 600)
