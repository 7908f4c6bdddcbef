# SVG readers (issue 4): drawn shapes in root user units (svg_shapes.hpp) and centre lines on
# top of them (svg_lines.hpp). geo is public so callers can turn the local metres of a
# geo-referenced drawing back into lat/lon with the same LocalFrame.
rg_add_module(importers_svg
  SOURCES src/svg_syntax.cpp src/svg_path.cpp src/svg_shapes.cpp src/svg_lines.cpp
  PUBLIC_DEPS routegraph::model routegraph::geo
  PRIVATE_DEPS tinyxml2::tinyxml2)
# TODO(remove once importers/polylines/CMakeLists.txt lands): until then its header suffices.
if(TARGET routegraph::importers_polylines)
  target_link_libraries(routegraph_importers_svg PUBLIC routegraph::importers_polylines)
else()
  target_include_directories(routegraph_importers_svg PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/importers/polylines/include>)
endif()
