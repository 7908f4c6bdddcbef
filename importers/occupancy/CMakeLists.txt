# Occupancy-grid maps (ROS map_server) -> route graphs (issue 6). importers_polylines is public:
# the API hands out SourceLine / BuildOptions / BuildReport from its header.
rg_add_module(importers_occupancy
  SOURCES src/map_reader.cpp src/free_space.cpp src/corridors.cpp src/rooms.cpp src/quality.cpp src/occupancy.cpp
  PUBLIC_DEPS routegraph::model routegraph::importers_polylines
  PRIVATE_DEPS routegraph::geometry)
