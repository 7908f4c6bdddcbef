# Format readers (issues 4, 6, 13). polylines/ is the topology builder shared by the polyline
# readers (osm/, geojson/, svg/, indoorgml/); trajectory/ makes graphs from driven paths;
# occupancy/ grids and walls/ (SVG wall plans, rasterised) go through a skeleton; registry/
# lists them all: every import runs through it.
add_subdirectory(polylines)
add_subdirectory(osm)
add_subdirectory(geojson)
add_subdirectory(svg)
add_subdirectory(indoorgml)
add_subdirectory(trajectory)
add_subdirectory(occupancy)
add_subdirectory(walls)
add_subdirectory(registry)
