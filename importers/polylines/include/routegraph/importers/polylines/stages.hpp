#pragma once
// Stage functions on a route graph (after OSMnx, whose every stage is graph -> graph): the
// clean-up passes of the topology builder (build_graph, polylines.hpp) as public functions on
// model::Graph, each with its options struct, so that any importer, bench or program can run
// them on any graph, and a pipeline is a plain list of stages, the same for every input kind.
//
// Each stage takes a graph and returns the cleaned graph; the input is not changed. build_graph
// runs the same stages in the same order (cleanup_pipeline's list, defined once): one route. A
// stage converts the graph to the builder's working graph, runs its passes of
// importers/polylines/src/cleanup.cpp and converts back; build_graph keeps its working graph
// between the passes in the form that round trip gives it (README, "Stage functions").
//
// What a stage keeps: graph name, origin, levels; node ids, names and levels; corridor ids,
// names, widths, provenance (united when corridors merge), one-way direction (a corridor
// one-way against its stored direction is stored reversed), geometry (the polyline, split
// with its corridor; see StraightenOptions for merged corridors). Nodes made by a stage are
// "n<k>" with the lowest k not taken; pieces of a split corridor are "<id>", "<id>-2", ...
// Corridors with a vertical link (lift, stairs, ...) or a measured_length are fixed: never
// dissolved into another or split, and they cross nothing (they may still be dropped with
// their component or as a fragment, and merge_duplicate_corridors merges them like any).
// Nodes that a stage leaves without corridors are removed; nodes that had none before stay
// (except in keep_largest_component).
//
// Frame: metres of the graph's local frame; angles in degrees. Every stage throws
// ContractError for options out of range and for a corridor that refers to a missing node.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

struct BuildOptions;

/// What a route graph does not say by itself but a stage must respect. build_graph passes its
/// own (the OSM layers and levels of its lines, the corners its straightening made); for an
/// authored or imported graph the defaults hold.
struct StageHints {
  /// Where a corridor lies: corridors on conflicting levels (both set and different) or on
  /// different layers cross without meeting (a bridge, a tunnel, another floor) and are never
  /// dissolved into one.
  struct Plane {
    std::optional<std::string> level;
    int layer = 0;
  };
  /// Empty: the level its two nodes share (none if they differ), layer 0.
  std::function<Plane(const model::Corridor&)> plane;
  /// Nodes that straighten never dissolves (corners). Empty: none.
  std::function<bool(const model::Node&)> corner;
};

/// consolidate_junctions: junctions closer than the tolerance become one node.
struct ConsolidateOptions {
  /// Metres, >= 0: junction nodes (3 or more corridors) closer than this are joined by single
  /// linkage; each cluster becomes its first node (lowest index) at the cluster's centroid,
  /// corridors inside a cluster disappear; nodes of different levels are never joined. 0: off.
  double tolerance_m = 0.0;
};

/// snap_to_grid: node positions rounded to a grid.
struct GridOptions {
  /// Metres, > 0: node positions are rounded to multiples of this; nodes that land on one grid
  /// point merge (the first one stays) unless their levels conflict; corridors that become
  /// loops go.
  double resolution_m = 0.001;
};

/// drop_fragments: short dead-end branches go.
struct FragmentOptions {
  /// Metres, >= 0: a dead-end branch (from a dead end through nodes of two corridors to a
  /// junction or another dead end) shorter than this in total is dropped; repeated until
  /// none is left. 0: off.
  double min_length_m = 1.0;
};

/// straighten: nodes that are no corners are dissolved.
struct StraightenOptions {
  /// Degrees, in (0, 180): a node of exactly two corridors that agree (width, name, level,
  /// layer, direction) and turn by at most this is dissolved into one corridor between its
  /// neighbours...
  double bend_threshold_deg = 20.0;
  /// Metres, >= 0: ... if every point of the two corridors' polylines stays this close to the
  /// straight corridor.
  double tolerance_m = 1.0;
  /// false: a merged corridor is straight (no geometry); true: its geometry is the polyline
  /// through the dissolved nodes (so that a later straighten still checks the original points).
  bool keep_geometry = false;
};

/// Junction clusters closer than the tolerance become one node (OSMnx consolidate_intersections
/// with the same tolerance); corridors that then cross get a node (as node_crossings).
model::Graph consolidate_junctions(const model::Graph& graph, const ConsolidateOptions& options = {},
                                   const StageHints& hints = {});
/// A node at every crossing of two corridors without one (exact predicates, CGAL inside);
/// corridors apart (StageHints::Plane) cross without meeting.
model::Graph node_crossings(const model::Graph& graph, const StageHints& hints = {});
/// Node positions rounded to the grid (GridOptions); nodes on one grid point merge.
model::Graph snap_to_grid(const model::Graph& graph, const GridOptions& options = {}, const StageHints& hints = {});
/// Drops dead-end branches shorter than options.min_length_m (slivers from crossings, snaps).
model::Graph drop_fragments(const model::Graph& graph, const FragmentOptions& options = {}, const StageHints& hints = {});
/// Dissolves nodes of two agreeing corridors that are no corners (StraightenOptions).
model::Graph straighten(const model::Graph& graph, const StraightenOptions& options = {}, const StageHints& hints = {});
/// Corridors between the same two nodes merge into the first: directions united (opposite
/// one-ways make a two-way corridor), the larger width, the first name, provenance united.
model::Graph merge_duplicate_corridors(const model::Graph& graph, const StageHints& hints = {});
/// Keeps the weakly connected component with the most nodes (ties: the one with the first
/// node); every other node and corridor goes, nodes without corridors too.
model::Graph keep_largest_component(const model::Graph& graph, const StageHints& hints = {});

/// One stage of a pipeline: a name (for reports) and graph -> graph.
struct Stage {
  std::string name;  ///< "keep_largest_component", ...
  std::function<model::Graph(const model::Graph&)> run;
};
using Pipeline = std::vector<Stage>;

/// What one stage of run_pipeline did.
struct StageRecord {
  std::string name;
  std::size_t nodes_before = 0, nodes_after = 0;
  std::size_t corridors_before = 0, corridors_after = 0;
};

/// What run_pipeline made: the graph and, per stage in order, what it did.
struct PipelineResult {
  model::Graph graph;
  std::vector<StageRecord> records;
};

/// build_graph's clean-up after its straightening, as a pipeline with its options, for a graph
/// from any source (build_graph runs exactly this list): consolidate_junctions (if
/// options.consolidate_tolerance_m > 0), snap_to_grid (1 mm), "drop_fragments" (drop_fragments
/// and straighten with keep_geometry in turn until drop_fragments drops nothing: dropping a
/// fragment can leave a straight node, dissolving one a shorter dead end),
/// merge_duplicate_corridors, keep_largest_component (if options.keep_largest_component).
Pipeline cleanup_pipeline(const BuildOptions& options, const StageHints& hints = {});

/// Runs the stages in order. An empty pipeline returns the graph unchanged. Throws what a stage
/// throws.
PipelineResult run_pipeline(model::Graph graph, const Pipeline& pipeline);

}  // namespace routegraph::importers
