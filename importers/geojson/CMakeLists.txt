# GeoJSON LineString / MultiLineString features -> lines for the topology builder (issue 4).
# Not the graph GeoJSON of core/io: see README.md.
rg_add_module(importers_geojson
  SOURCES src/geojson_lines.cpp
  PUBLIC_DEPS routegraph::importers_polylines routegraph::model
  PRIVATE_DEPS routegraph::geo routegraph::io nlohmann_json::nlohmann_json)
