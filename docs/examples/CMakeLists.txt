# Small example programs, built in CI so they cannot rot. Each is docs/examples/<name>.cpp.
file(GLOB examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${examples})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE routegraph::io routegraph::validation routegraph::geo routegraph::model)
  # Default input of the examples that read a graph (an argument overrides it).
  target_compile_definitions(example_${name} PRIVATE ROUTEGRAPH_EXAMPLE_GRAPH="${PROJECT_SOURCE_DIR}/graphs/office-floor.rgx")
endforeach()
