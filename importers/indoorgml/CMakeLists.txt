# IndoorGML 1.0.3 navigation networks (issue 4): States and Transitions -> SourceLines.
rg_add_module(importers_indoorgml
  SOURCES src/indoorgml_reader.cpp src/indoorgml_lines.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS routegraph::geo tinyxml2::tinyxml2)
# TODO(remove once importers/polylines/CMakeLists.txt lands): until then its header suffices.
if(TARGET routegraph::importers_polylines)
  target_link_libraries(routegraph_importers_indoorgml PUBLIC routegraph::importers_polylines)
else()
  target_include_directories(routegraph_importers_indoorgml PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/importers/polylines/include>)
endif()
