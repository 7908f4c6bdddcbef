# IndoorGML 1.0.3 navigation networks (issue 4): States and Transitions -> SourceLines.
rg_add_module(importers_indoorgml
  SOURCES src/indoorgml_reader.cpp src/indoorgml_lines.cpp
  PUBLIC_DEPS routegraph::importers_polylines routegraph::model
  PRIVATE_DEPS routegraph::geo routegraph::io tinyxml2::tinyxml2)
