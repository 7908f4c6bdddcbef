# OpenStreetMap XML -> lines for the topology builder (issue 4). wgs84_lines.hpp is shared with
# importers/geojson (width and oneway values, origin and local frame).

# Until importers/polylines (build_graph) exists, the readers compile against its header only
# and tests that need build_graph skip (ROUTEGRAPH_HAVE_BUILD_GRAPH=0). Temporary.
function(rg_link_polylines module)
  if(TARGET routegraph::importers_polylines)
    target_link_libraries(routegraph_${module} PUBLIC routegraph::importers_polylines)
    target_compile_definitions(routegraph_${module} INTERFACE ROUTEGRAPH_HAVE_BUILD_GRAPH=1)
  else()
    target_include_directories(routegraph_${module} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/importers/polylines/include>)
    target_compile_definitions(routegraph_${module} INTERFACE ROUTEGRAPH_HAVE_BUILD_GRAPH=0)
  endif()
endfunction()

rg_add_module(importers_osm
  SOURCES src/xml_stream.cpp src/tag_filter.cpp src/osm.cpp src/wgs84_lines.cpp
  PUBLIC_DEPS routegraph::model
  PRIVATE_DEPS routegraph::geo tinyxml2::tinyxml2)
rg_link_polylines(importers_osm)
