#pragma once
// Shared by `route` and `assist`: places from the command line, and a route as text and JSON.
#include <filesystem>
#include <string>
#include <vector>

#include "common.hpp"
#include "routegraph/routing/instructions.hpp"
#include "routegraph/routing/planner.hpp"

namespace routegraph::cli {

/// --avoid, --min-width and --turn-penalty, shared by `route` and `assist`.
struct RouteArguments {
  std::vector<std::string> avoid;
  double min_width = 0.0, turn_penalty = 0.0;
  /// Declares the three options on a subcommand.
  void declare(CLI::App& app);
  routing::RouteOptions options() const;
};

/// NODE id or "X,Y" (metres, snapped to the nearest usable corridor). Throws InputError naming
/// the graph and the id for an unknown node (exit 1), or if no corridor can be snapped to.
routing::Place parse_place(const routing::Planner& planner, const std::filesystem::path& graph_path, const std::string& text);
/// {"node": id} or {"x", "y", "corridor", "offset_m", "snap_distance_m"}.
Json place_json(const routing::Planner& planner, const routing::Place& place);
/// Keys: length_m, cost, nodes, corridors [{id, corridor, from, to, length_m, turn_deg,
/// from_offset_m, to_offset_m, vertical}], instructions [{action, node, after_m, at_m, angle_deg,
/// junctions, text}].
Json route_json(const routing::Planner& planner, const routing::Route& route,
                const std::vector<routing::Instruction>& instructions);
/// "1. start at node a into corridor c" ... one line per instruction, then "total: 35.2 m".
std::vector<std::string> route_lines(const routing::Route& route, const std::vector<routing::Instruction>& instructions);

}  // namespace routegraph::cli
