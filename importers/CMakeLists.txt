# Format readers (issues 4, 6). polylines/ is the topology builder shared by the polyline
# readers (osm/, geojson/, svg/, indoorgml/); trajectory/ makes graphs from driven paths;
# occupancy/ grids and walls/ (SVG wall plans, rasterised) go through a skeleton.
add_subdirectory(trajectory)
foreach(module polylines osm geojson svg indoorgml occupancy walls)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
