#pragma once
// `routegraph import KIND INPUT -o OUT`: the generic part (import.cpp) and one file per family of
// kinds (import_trajectory.cpp, ...). A kind declares its own options on the subcommand (into
// state it keeps) and turns INPUT into a graph plus its report entries; import.cpp validates,
// reports and writes.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands/commands.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::cli::import {

/// Options every kind understands.
struct CommonOptions {
  std::optional<double> default_width_m;  ///< --default-width: metres, for corridors without one
  std::string graph_name;                 ///< --name: Graph::name (default: the input's file name)
  std::string origin;                     ///< --origin: LAT,LON (osm, geojson), LAT,LON[,YAW_DEG] (occupancy, walls)
  std::string svg;                        ///< --svg: also draw the result (written by import.cpp)
  bool skip_bad_lines = false;            ///< --skip-bad-lines (line-based inputs)
};

/// What one importer made: the graph and its kind-specific report entries, in report order.
struct Imported {
  model::Graph graph;
  Json report = Json::object();
  std::vector<io::SvgOverlay> overlays;  ///< drawn over the graph with --svg (e.g. the map's free space)
};

/// A kind of input.
struct Kind {
  std::string name;  ///< KIND on the command line
  std::string what;  ///< one line for --help and the man page
  /// Declares the kind's own options (in an option group named after the kind) on `sub`; the
  /// values go to state the kind keeps. May be empty.
  std::function<void(CLI::App& sub)> add_options;
  /// The import: INPUT -> graph and report entries. Throws InputError for bad input.
  std::function<Imported(const std::string& input, const CommonOptions& common, const Context& context)> run;
};

/// The trajectory kind (import_trajectory.cpp).
std::vector<Kind> trajectory_kinds();
/// osm, geojson, svg, indoorgml: readers and the topology builder (import_lines.cpp).
std::vector<Kind> line_kinds();
/// occupancy: ROS occupancy grids through the medial axis; walls: SVG wall plans rasterised
/// into such a grid (import_occupancy.cpp).
std::vector<Kind> occupancy_kinds();

}  // namespace routegraph::cli::import
