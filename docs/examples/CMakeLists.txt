# Small example programs, built in CI so they cannot rot. Each is docs/examples/<name>.cpp.
file(GLOB examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${examples})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE routegraph::io routegraph::validation routegraph::geo routegraph::model
                        routegraph::importers_registry routegraph::localization routegraph::simulation)
  # Default input of the examples that read a graph (an argument overrides it).
  target_compile_definitions(example_${name} PRIVATE ROUTEGRAPH_EXAMPLE_GRAPH="${PROJECT_SOURCE_DIR}/graphs/office-floor.rgx"
                             ROUTEGRAPH_EXAMPLE_OSM="${PROJECT_SOURCE_DIR}/tests/cli/import/okay-osm-campus-paths/paths.osm")
endforeach()
if(ROUTEGRAPH_BUILD_TESTS)
  foreach(source ${examples})
    get_filename_component(name ${source} NAME_WE)
    add_test(NAME example.${name} COMMAND example_${name})
    set_tests_properties(example.${name} PROPERTIES LABELS example)
  endforeach()
endif()
