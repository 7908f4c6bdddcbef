# `routegraph edit`: the local web editor (server, API, embedded page). Added to the routegraph
# executable; cpp-httplib from Debian's libcpp-httplib-dev (pkg-config cpp-httplib).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

file(GLOB_RECURSE editor_assets CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/assets
     ${CMAKE_CURRENT_SOURCE_DIR}/assets/*)
list(SORT editor_assets)
set(editor_asset_paths ${editor_assets})
list(TRANSFORM editor_asset_paths PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/assets/)
string(REPLACE ";" "|" editor_asset_list "${editor_assets}")  # a ; would split the argument
set(editor_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
add_custom_command(
  OUTPUT ${editor_assets_cpp}
  COMMAND ${CMAKE_COMMAND} "-DASSET_DIR=${CMAKE_CURRENT_SOURCE_DIR}/assets" "-DFILES=${editor_asset_list}"
          -DOUTPUT=${editor_assets_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${editor_asset_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the editor's page (${CMAKE_CURRENT_SOURCE_DIR}/assets)"
  VERBATIM)

# A library of its own: a custom command's output only builds in the directory that defines it.
add_library(routegraph_editor_assets STATIC ${editor_assets_cpp})
target_include_directories(routegraph_editor_assets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

target_sources(routegraph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/session.cpp ${CMAKE_CURRENT_SOURCE_DIR}/edit_ops.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/layers.cpp ${CMAKE_CURRENT_SOURCE_DIR}/server.cpp)
target_link_libraries(routegraph PRIVATE routegraph_editor_assets PkgConfig::HTTPLIB)
