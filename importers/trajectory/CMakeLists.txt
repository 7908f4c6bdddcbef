# Route graphs from a driven (ground-truth) trajectory: corners become nodes, legs corridors.
rg_add_module(importers_trajectory
  SOURCES src/legs.cpp src/planar_builder.cpp src/cleanup.cpp src/trajectory.cpp
  PUBLIC_DEPS routegraph::model routegraph::drives routegraph::corners
  PRIVATE_DEPS routegraph::importers_polylines)
