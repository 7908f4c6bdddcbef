# Google Benchmark suites: bench/bench_*.cpp (built with the project, not run in CI).
# bench/run-commands.sh times whole `routegraph` commands; results in docs/performance.md.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${benches})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE routegraph::io routegraph::validation routegraph::geo
                        routegraph::localization routegraph::integration routegraph::routing routegraph::simulation routegraph::drives
                        routegraph::model benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE ROUTEGRAPH_SHARED_DATA="${ROUTEGRAPH_SHARED_DATA}"
                             ROUTEGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The streaming OSM reader on a synthetic file of a million nodes (importers/osm).
add_executable(osm_read_driver osm_read_driver.cpp)
target_link_libraries(osm_read_driver PRIVATE routegraph::importers_osm)
# One whole import of any kind through the registry (importers/registry).
add_executable(import_driver import_driver.cpp)
target_link_libraries(import_driver PRIVATE routegraph::importers_registry)
# The benchmark grid as a graph file (native or GeoJSON), for whole-command timings.
add_executable(grid_driver grid_driver.cpp)
target_link_libraries(grid_driver PRIVATE routegraph::io routegraph::model)
# Read / write / ambiguity drivers for instruction counts (scripts/count-instructions.sh).
add_executable(io_driver io_driver.cpp)
target_link_libraries(io_driver PRIVATE routegraph::io routegraph::validation routegraph::model)
