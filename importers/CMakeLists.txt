# Format readers (issue 4, 6) live here: topology/ osm/ geojson/ svg/ indoorgml/ occupancy/.
add_subdirectory(trajectory)
