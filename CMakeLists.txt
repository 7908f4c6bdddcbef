cmake_minimum_required(VERSION 3.22)
project(RouteGraph VERSION 0.1.0
        DESCRIPTION "Route graphs: authoring, checking and localizing in topological-metric maps"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ROUTEGRAPH_BUILD_TESTS "Build the unit and CLI tests" ON)
option(ROUTEGRAPH_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(ROUTEGRAPH_BUILD_EXAMPLES "Build docs/examples" ON)
set(ROUTEGRAPH_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Real data shared beside the checkout (drives, maps, OSM)")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" /usr/share/cmake/geographiclib)
include(GNUInstallDirs)
include(RouteGraphHelpers)
include(RouteGraphSanitizers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(FindGeographicLibTarget)
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CGAL REQUIRED)
find_package(ZLIB REQUIRED)

if(ROUTEGRAPH_BUILD_TESTS)
  enable_testing()  # before docs/examples, which registers its programs as tests
endif()

add_subdirectory(core)
add_subdirectory(importers)
add_subdirectory(editor-cli)

if(ROUTEGRAPH_BUILD_EXAMPLES)
  add_subdirectory(docs/examples)
endif()
if(ROUTEGRAPH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ROUTEGRAPH_FUZZ)
  add_subdirectory(fuzz)
endif()
if(ROUTEGRAPH_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# find_package(RouteGraph) from an installed prefix
include(CMakePackageConfigHelpers)
install(EXPORT RouteGraphTargets NAMESPACE routegraph::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RouteGraph)
configure_package_config_file(cmake/RouteGraphConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/RouteGraphConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RouteGraph)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/RouteGraphConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/RouteGraphConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/RouteGraphConfigVersion.cmake"
              cmake/FindGeographicLibTarget.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RouteGraph)
