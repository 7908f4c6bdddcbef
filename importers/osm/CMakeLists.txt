# OpenStreetMap XML -> lines for the topology builder (issue 4). wgs84_lines.hpp is shared with
# importers/geojson (width and oneway values, origin and local frame).
rg_add_module(importers_osm
  SOURCES src/xml_stream.cpp src/tag_filter.cpp src/osm.cpp src/wgs84_lines.cpp
  PUBLIC_DEPS routegraph::importers_polylines routegraph::model
  PRIVATE_DEPS routegraph::geo tinyxml2::tinyxml2 ZLIB::ZLIB)
