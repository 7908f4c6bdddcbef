# The import pipeline (issue 13): the explicit list of importers, their options as data and
# their reports as JSON. The CLI, bench/ and docs/examples import through it.
rg_add_module(importers_registry
  SOURCES src/registry.cpp src/lines.cpp src/occupancy.cpp src/trajectory.cpp src/report_json.cpp src/option_text.cpp src/interop_kinds.cpp
  PUBLIC_DEPS routegraph::importers_osm routegraph::importers_geojson routegraph::importers_svg
              routegraph::importers_indoorgml routegraph::importers_occupancy routegraph::importers_walls
              routegraph::importers_trajectory routegraph::interop routegraph::io routegraph::model nlohmann_json::nlohmann_json
  PRIVATE_DEPS routegraph::drives routegraph::geo)
