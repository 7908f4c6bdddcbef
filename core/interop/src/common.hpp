#pragma once
// Shared by the writers and readers of core/interop: ids, levels, polylines, lint helpers.
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "routegraph/interop/interop.hpp"
#include "routegraph/model/node_lookup.hpp"

namespace routegraph::interop::detail {

/// The graph indexed once: its nodes by id (the one index of them for every writer), each
/// corridor's polyline.
struct Indexed {
  explicit Indexed(const model::Graph& g) : graph(&g), nodes(g) {}
  const model::Graph* graph;
  model::NodeLookup nodes;
  std::vector<std::vector<model::Vec2>> polylines;  ///< per corridor; empty if a node is missing
  /// Index in graph->nodes of a node that exists (the writers run after the lint); throws
  /// ContractError naming the id otherwise.
  std::size_t node_index(const std::string& id) const;
};
Indexed index_graph(const model::Graph& graph);

/// Rules every target shares: unique ids, corridors between existing nodes, finite numbers.
void lint_common(const model::Graph& graph, std::vector<LintIssue>& issues);

/// The level id of a node as the level-aware targets use it: its own, else `fallback`.
std::string level_of(const model::Node& node, const std::string& fallback);
/// Levels in the order the targets write them: declared ones (file order) first, then any
/// other level a node names (first use), then `fallback` if some node has none.
std::vector<std::string> level_order(const model::Graph& graph, const std::string& fallback);
/// Elevation of a declared level, else NaN.
double elevation_of(const model::Graph& graph, const std::string& level);

/// Shortest text that reads back to the same double ("1", "0.1", "1e+300").
std::string number_text(double value);

/// Throws LintError for the first issue, naming the target and how many more there are.
void throw_if_issues(Target target, const std::vector<LintIssue>& issues);

// Per target (nav2.cpp, rmf.cpp, graphml.cpp, lif.cpp): lint, then write (lint passed).
std::vector<LintIssue> lint_nav2(const model::Graph& graph, const Nav2Options& options);
std::string write_nav2(const model::Graph& graph, const Nav2Options& options);
std::vector<LintIssue> lint_rmf(const model::Graph& graph, const RmfOptions& options);
std::string write_rmf_nav_graph(const model::Graph& graph, const RmfOptions& options);
std::string write_rmf_building(const model::Graph& graph, const RmfOptions& options);
std::vector<std::string> rmf_losses(const model::Graph& graph);
std::vector<LintIssue> lint_graphml(const model::Graph& graph, const GraphmlOptions& options);
std::string write_graphml(const model::Graph& graph, const GraphmlOptions& options);
std::string write_node_link(const model::Graph& graph);
std::vector<LintIssue> lint_lif(const model::Graph& graph, const LifOptions& options);
std::string write_lif(const model::Graph& graph, const LifOptions& options);

}  // namespace routegraph::interop::detail
