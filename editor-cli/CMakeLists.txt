# The routegraph executable: main.cpp, shared helpers in common.cpp, one file per subcommand in
# commands/ (each registered explicitly in main.cpp, declared in commands/commands.hpp).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(routegraph main.cpp common.cpp progress.cpp trace_picture.cpp ${command_sources})
target_include_directories(routegraph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(web)  # `routegraph edit`: server, API and the embedded page
target_compile_options(routegraph PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(routegraph PRIVATE ROUTEGRAPH_VERSION="${PROJECT_VERSION}")
target_link_libraries(routegraph PRIVATE routegraph::io routegraph::validation routegraph::geo
                      routegraph::localization routegraph::integration routegraph::routing routegraph::simulation
                      routegraph::drives routegraph::evaluation routegraph::importers_registry routegraph::interop
                      routegraph::model CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS routegraph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
