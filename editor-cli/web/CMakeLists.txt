# `routegraph edit`: the local web editor (server, API, embedded page). The session, edit
# operations and layers are part of the routegraph executable; the HTTP server (server.cpp,
# cpp-httplib from Debian's libcpp-httplib-dev, pkg-config cpp-httplib) and the page are the
# module routegraph-web.so, loaded by module.cpp when `edit` runs: cpp-httplib links OpenSSL and
# Brotli, and loading them cost every other command a third of its start-up (docs/performance.md).
# The module takes the session's code from the executable (ENABLE_EXPORTS) and links the same
# libraries for anything the executable does not hold.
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
               ${CMAKE_CURRENT_SOURCE_DIR}/layers.cpp ${CMAKE_CURRENT_SOURCE_DIR}/module.cpp)
set_target_properties(routegraph PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(routegraph PRIVATE ${CMAKE_DL_LIBS})
set(web_module_reldir ${CMAKE_INSTALL_LIBDIR}/routegraph)
target_compile_definitions(routegraph PRIVATE ROUTEGRAPH_WEB_MODULE_RELDIR="${web_module_reldir}")

cmake_path(GET CMAKE_CURRENT_BINARY_DIR PARENT_PATH routegraph_dir)  # where the executable is
add_library(routegraph_web MODULE ${CMAKE_CURRENT_SOURCE_DIR}/server.cpp)
target_include_directories(routegraph_web PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(routegraph_web PRIVATE routegraph_editor_assets PkgConfig::HTTPLIB routegraph::io
                      routegraph::validation routegraph::model CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(routegraph_web PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(routegraph_web PROPERTIES PREFIX "" OUTPUT_NAME routegraph-web CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${routegraph_dir})
add_dependencies(routegraph routegraph_web)  # building the executable builds the module beside it
install(TARGETS routegraph_web LIBRARY DESTINATION ${web_module_reldir})
