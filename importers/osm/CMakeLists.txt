# OpenStreetMap XML -> lines for the topology builder (issue 4). Width and oneway values, origin
# and local frame come from importers/polylines (wgs84_lines.hpp, shared with importers/geojson).
rg_add_module(importers_osm
  SOURCES src/xml_stream.cpp src/tag_filter.cpp src/osm.cpp
  PUBLIC_DEPS routegraph::importers_polylines routegraph::model
  PRIVATE_DEPS routegraph::geo routegraph::io tinyxml2::tinyxml2 ZLIB::ZLIB)
