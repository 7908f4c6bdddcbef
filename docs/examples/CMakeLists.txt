# Small example programs, built in CI so they cannot rot. Each is docs/examples/<name>.cpp.
file(GLOB examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${examples})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE routegraph::io routegraph::validation routegraph::geo routegraph::model)
endforeach()
