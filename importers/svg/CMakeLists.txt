# SVG readers (issue 4): drawn shapes in root user units (svg_shapes.hpp) and centre lines on
# top of them (svg_lines.hpp). geo is public so callers can turn the local metres of a
# geo-referenced drawing back into lat/lon with the same LocalFrame.
rg_add_module(importers_svg
  SOURCES src/svg_syntax.cpp src/svg_path.cpp src/svg_shapes.cpp src/svg_placement.cpp src/svg_lines.cpp
  PUBLIC_DEPS routegraph::importers_polylines routegraph::model routegraph::geo
  PRIVATE_DEPS routegraph::io tinyxml2::tinyxml2)
