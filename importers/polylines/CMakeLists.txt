# The topology builder shared by the polyline readers: lines -> straight corridors and nodes.
rg_add_module(importers_polylines
  SOURCES src/builder.cpp src/noding.cpp src/overlaps.cpp src/chains.cpp src/cleanup.cpp src/stages.cpp src/staged.cpp src/wgs84_lines.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS routegraph::geometry routegraph::geo routegraph::validation)
