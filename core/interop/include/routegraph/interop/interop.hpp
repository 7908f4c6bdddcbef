#pragma once
// Route graphs for other robot and network tools (issue 14): the Nav2 route server's GeoJSON
// graph, the Open-RMF nav graph and rmf_traffic_editor building map, OSMnx GraphML and networkx
// node-link JSON, and the VDA 5050 Layout Interchange Format (LIF). docs/interop.md lists, per
// target, what is kept, lost and approximated, and the target's own parser each rule comes from.
//
// Every writer runs the target's lint first (lint()): a graph that the target's parser would
// refuse or misread (ids beyond uint16, duplicate names, a lift whose stops are not aligned,
// non-finite numbers) throws LintError with one line naming the element and the rule, before
// any text is made. Frames: positions are written in the graph's local metric frame (metres,
// x east, y north), never lon/lat; GraphML adds the UTM position (see GraphmlOptions).
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/error.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::interop {

/// The export targets. Names (to_string) are the FORMAT words of `routegraph export`.
enum class Target { nav2, rmf, rmf_building, graphml, node_link, lif };

/// "nav2", "rmf", "rmf-building", "graphml", "node-link", "lif".
const char* to_string(Target target);
/// Every target, in help order.
const std::vector<Target>& targets();
/// Inverse of to_string; ContractError for other text.
Target parse_target(std::string_view name);

/// A graph breaks a rule of the target (one line: "nav2: node 'x': ..."). Derives from
/// ContractError, so that the CLI exits 1 with the message.
class LintError : public ContractError {
 public:
  using ContractError::ContractError;
};

/// One broken rule: where (element, "" for the graph) and what.
struct LintIssue {
  std::string element;
  std::string message;
};

struct Nav2Options {
  std::string frame = "map";            ///< every node's `frame` property (a TF frame)
  double turn_penalty_m = 0.0;          ///< metres added to the cost of edges leaving a junction (>= 3 corridors)
  double speed_limit_percent = 0.0;     ///< > 0: `speed_limit` (percent of maximum speed) on every edge
};

struct RmfOptions {
  std::string building_name;            ///< empty: the graph's name, else "building"
  double lift_size_m = 2.0;             ///< rmf-building: lift cabin width and depth, metres (> 0)
};

struct GraphmlOptions {
  /// Projected CRS of the `crs` graph attribute: the UTM zone of the graph's origin (EPSG 326zz
  /// north, 327zz south) through GeographicLib; node x, y are the UTM easting and northing then.
  /// Without an origin: no UTM, x, y are the local metres and crs is "local metric frame".
  bool utm = true;
};

struct LifOptions {
  std::string vehicle_type = "routegraph";  ///< vehicleTypeId of every node and edge property
  std::string creator = "RouteGraph";
  std::string timestamp = "1970-01-01T00:00:00Z";  ///< metaInformation.exportTimestamp (ISO 8601, UTC)
};

struct ExportOptions {
  Nav2Options nav2;
  RmfOptions rmf;
  GraphmlOptions graphml;
  LifOptions lif;
};

/// The rules of `target` that `graph` breaks, in graph order; empty: it can be written. Common
/// to all: unique node and corridor ids, corridors between existing nodes, finite positions and
/// widths. Per target: nav2 ids (nodes, bends and directed edges together) below 65536; rmf
/// unique vertex names, every vertex on a level (nodes without one go to level "0" unless the
/// graph has several levels), lift stops of one shaft aligned within 0.1 m, vertical links
/// only between different levels; graphml/node-link an origin (for the UTM CRS) unless
/// GraphmlOptions::utm is off; lif ids unique across layouts.
std::vector<LintIssue> lint(const model::Graph& graph, Target target, const ExportOptions& options = {});

/// lint() and then the text of `target`. Throws LintError with the first issue (and how many
/// more) when lint() finds any. rmf-building: the rmf_traffic_editor `*.building.yaml`.
std::string export_graph(const model::Graph& graph, Target target, const ExportOptions& options = {});

/// What `target` does not carry of this graph, one line each for the user (rmf: stairs, ramps
/// and escalators, since RMF changes levels only by lift); empty when nothing is lost that the
/// graph has. docs/interop.md lists the rest per target.
std::vector<std::string> export_notes(const model::Graph& graph, Target target);

// --- readers (the targets that can be read back) ------------------------------------------------

/// Nav2 route-server GeoJSON -> graph. A file written by export_graph(nav2) comes back with
/// its ids, levels, vertical links, widths, one-way flags and bends (from the `routegraph_*`
/// metadata); any other Nav2 graph becomes nodes "n<id>", one corridor per edge pair (two
/// opposite edges of equal cost become one two-way corridor), ids "e<id>". Throws InputError
/// naming the source and the feature for bad JSON, a missing id/startid/endid, an edge to an
/// unknown node or coordinates that are not numbers.
model::Graph read_nav2(std::string_view text, const std::string& source);

/// Open-RMF nav graph YAML (what the fleet adapter's parse_graph reads) -> graph: one level
/// per `levels` key, vertices as nodes (named by `name`, else "<level>-v<index>"), lanes as
/// corridors (a lane and its reverse become one two-way corridor), the vertices of one `lift`
/// on consecutive levels joined by vertical lift corridors (shaft = lift name), as the fleet
/// adapter joins them. A file written by export_graph(rmf) comes back with its corridor ids,
/// widths, bends and level elevations. Throws InputError for YAML syntax (with the line), a
/// missing `levels` map, lanes naming vertices that do not exist, coordinates that are not numbers.
model::Graph read_rmf_nav_graph(std::string_view text, const std::string& source);

}  // namespace routegraph::interop
