# IndoorGML 1.0.3 navigation networks (issues 4, 14): States and Transitions -> the graph as authored, or SourceLines.
rg_add_module(importers_indoorgml
  SOURCES src/indoorgml_reader.cpp src/common.cpp src/indoorgml_lines.cpp src/indoorgml_graph.cpp
  PUBLIC_DEPS routegraph::importers_polylines routegraph::model
  PRIVATE_DEPS routegraph::geo routegraph::geometry routegraph::io tinyxml2::tinyxml2)
