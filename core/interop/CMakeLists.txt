# Interoperability (issue 14): Nav2 route graph GeoJSON, Open-RMF nav graph and building map,
# OSMnx GraphML, networkx node-link JSON, VDA 5050 LIF; readers for Nav2 and RMF.
find_package(yaml-cpp REQUIRED)
rg_add_module(interop
  SOURCES src/common.cpp src/export.cpp src/nav2.cpp src/rmf.cpp src/rmf_read.cpp src/graphml.cpp src/lif.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS routegraph::geo nlohmann_json::nlohmann_json yaml-cpp)
