# One GoogleTest executable per module: tests/unit/<module>/test_*.cpp
function(rg_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_fixture.cpp)
  if(sources)
    rg_add_unit_test(test_${module} SOURCES ${sources} DEPS ${ARGN})
  endif()
endfunction()

rg_module_tests(model routegraph::model)
rg_module_tests(geo routegraph::geo)
rg_module_tests(geometry routegraph::geometry)
rg_module_tests(io routegraph::io routegraph::geo)
rg_module_tests(interop routegraph::interop routegraph::io nlohmann_json::nlohmann_json)
rg_module_tests(validation routegraph::validation routegraph::io)
rg_module_tests(graphs routegraph::io routegraph::validation routegraph::model)
rg_module_tests(drives routegraph::drives)
rg_module_tests(corners routegraph::corners routegraph::drives)
rg_module_tests(localization routegraph::localization routegraph::drives routegraph::simulation routegraph::io)
rg_module_tests(integration routegraph::integration routegraph::simulation routegraph::io)
rg_module_tests(simulation routegraph::simulation routegraph::io)
rg_module_tests(evaluation routegraph::evaluation routegraph::simulation routegraph::localization routegraph::io)
# Importers: one executable per module (tests/unit/importers_<module>).
foreach(module polylines osm geojson svg indoorgml occupancy walls trajectory registry)
  rg_module_tests(importers_${module} routegraph::importers_${module} routegraph::io routegraph::validation)
endforeach()
# The builder's internal working form (importers/polylines/src/internal.hpp) is tested too.
target_include_directories(test_importers_polylines PRIVATE ${PROJECT_SOURCE_DIR}/importers/polylines/src)
rg_module_tests(routing routegraph::routing routegraph::io routegraph::simulation routegraph::localization)
