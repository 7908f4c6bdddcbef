#pragma once
// Stage functions on a route graph (after OSMnx, whose every stage is graph -> graph): the
// clean-up passes of the topology builder (build_graph, polylines.hpp) as public functions on
// model::Graph, each with its options struct, so that any importer, bench or program can run
// them on any graph, and a pipeline is a plain list of stages, the same for every input kind.
//
// Each stage takes a graph and returns the cleaned graph; the input is not changed. The passes
// are the very ones build_graph runs (importers/polylines/src/cleanup.cpp): a stage converts
// the graph to the builder's working graph, runs the pass and converts back.
//
// What a stage keeps: graph name, origin, levels; node ids, names and levels; corridor ids,
// names, widths, provenance (united when corridors merge), one-way direction (a corridor
// one-way against its stored direction is stored reversed), geometry (the polyline, split
// with its corridor; see StraightenOptions for merged corridors). Nodes made by a stage are
// "n<k>" with the lowest k not taken; pieces of a split corridor are "<id>", "<id>-2", ...
// Corridors with a vertical link (lift, stairs, ...) or a measured_length are fixed: never
// dissolved into another or split, and they cross nothing (they may still be dropped with
// their component or as a fragment, and merge_duplicate_corridors merges them like any). Nodes that a stage leaves without corridors are removed; nodes that had none
// before stay (except in keep_largest_component).
//
// Frame: metres of the graph's local frame; angles in degrees. Every stage throws
// ContractError for options out of range and for a corridor that refers to a missing node.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

struct BuildOptions;

/// consolidate_junctions: junctions closer than the tolerance become one node.
struct ConsolidateOptions {
  /// Metres, >= 0: junction nodes (3 or more corridors) closer than this are joined by single
  /// linkage; each cluster becomes its first node (lowest index) at the cluster's centroid,
  /// corridors inside a cluster disappear; nodes of different levels are never joined. 0: off.
  double tolerance_m = 0.0;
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
  /// direction) and turn by at most this is dissolved into one corridor between its neighbours...
  double bend_threshold_deg = 20.0;
  /// Metres, >= 0: ... if every point of the two corridors' polylines stays this close to the
  /// straight corridor.
  double tolerance_m = 1.0;
  /// false: a merged corridor is straight (no geometry), as build_graph makes them; true: its
  /// geometry is the polyline through the dissolved nodes.
  bool keep_geometry = false;
};

/// Junction clusters closer than the tolerance become one node (OSMnx consolidate_intersections
/// with the same tolerance); corridors that then cross get a node (as node_crossings).
model::Graph consolidate_junctions(const model::Graph& graph, const ConsolidateOptions& options = {});
/// A node at every crossing of two corridors without one (exact predicates, CGAL inside);
/// corridors of different levels cross without meeting (a bridge).
model::Graph node_crossings(const model::Graph& graph);
/// Drops dead-end branches shorter than options.min_length_m (slivers from crossings, snaps).
model::Graph drop_fragments(const model::Graph& graph, const FragmentOptions& options = {});
/// Dissolves nodes of two agreeing corridors that are no corners (StraightenOptions).
model::Graph straighten(const model::Graph& graph, const StraightenOptions& options = {});
/// Corridors between the same two nodes merge into the first: directions united (opposite
/// one-ways make a two-way corridor), the larger width, the first name, provenance united.
model::Graph merge_duplicate_corridors(const model::Graph& graph);
/// Keeps the weakly connected component with the most nodes (ties: the one with the first
/// node); every other node and corridor goes, nodes without corridors too.
model::Graph keep_largest_component(const model::Graph& graph);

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

/// The clean-up stages of build_graph after its straightening, as a pipeline with the given
/// options: consolidate_junctions, drop_fragments and straighten (build_graph repeats the two
/// until nothing changes), merge_duplicate_corridors, keep_largest_component (if
/// options.keep_largest_component). For a graph from any source.
Pipeline cleanup_pipeline(const BuildOptions& options);

/// Runs the stages in order; records what each did in `records` if given. An empty pipeline
/// returns the graph unchanged. Throws what a stage throws.
model::Graph run_pipeline(model::Graph graph, const Pipeline& pipeline, std::vector<StageRecord>* records = nullptr);

}  // namespace routegraph::importers
