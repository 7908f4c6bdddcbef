# SVG wall plans -> occupancy grid -> route graphs (issue 6): reuses the SVG reader and its
# placement (importers_svg) and the whole occupancy pipeline (importers_occupancy).
rg_add_module(importers_walls
  SOURCES src/wall_plan.cpp
  PUBLIC_DEPS routegraph::importers_occupancy routegraph::importers_svg routegraph::model)
