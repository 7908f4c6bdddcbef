#pragma once
// Internal stages of build_graph (not installed). Data flows:
//   SourceLine -> CleanLine (builder.cpp) -> Noded (noding.cpp: shared vertices, crossings,
//   snaps) -> chains and straight corridors in a WorkGraph (chains.cpp) -> StagedGraph
//   (staged.cpp) -> the clean-up stages of stages.hpp as passes of cleanup.cpp (stages.cpp),
//   run on the StagedGraph -> the output model::Graph (staged.cpp).
// The public stage functions run the same passes on a model::Graph, converting it to a
// WorkGraph and back around every pass; the StagedGraph keeps one WorkGraph and puts it, between
// the passes, into the form that round trip would give it, without making the model::Graph.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/importers/polylines/stages.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::importers::detail {

using model::Vec2;

/// Strings (levels, names) as small integers; 0 means "none".
class StringTable {
 public:
  int intern(const std::optional<std::string>& text);
  const std::string& text(int id) const { return texts_.at(static_cast<std::size_t>(id - 1)); }

 private:
  std::vector<std::string> texts_;
  std::unordered_map<std::string, int> ids_;
};

/// A line that survived cleaning: finite, no consecutive duplicates, >= 2 points.
struct CleanLine {
  std::uint32_t input = 0;       // index into the input vector (provenance, report)
  std::vector<Vec2> points;
  std::optional<double> width;   // positive and finite, else unset
  bool oneway = false;
  int level = 0;                 // StringTable id
  int name = 0;                  // StringTable id
  int layer = 0;                 // SourceLine::layer
};

/// Two levels conflict (a bridge, not a meeting) when both are set and differ.
inline bool levels_conflict(int a, int b) { return a != 0 && b != 0 && a != b; }
/// Lines cross without meeting: on conflicting levels or on different layers.
inline bool apart(int level_a, int layer_a, int level_b, int layer_b) {
  return levels_conflict(level_a, level_b) || layer_a != layer_b;
}

/// The attributes that must agree for two pieces of line to form one corridor.
struct Attributes {
  bool forward = true;   // the piece may be driven in its own direction
  bool backward = true;  // ... and against it
  std::optional<double> width;
  int name = 0;
  int level = 0;
  int layer = 0;
  bool same_except_direction(const Attributes& other) const {
    return width == other.width && name == other.name && level == other.level && layer == other.layer;
  }
};

/// Segments of any lines that lie along one straight line (within 1e-7 m) and overlap each
/// other, not all copies of one piece (overlaps.cpp): noded as one carrier polyline.
struct CollinearOverlap {
  std::vector<Vec2> points;                                      // the carrier: members' ends sorted along the line
  std::vector<std::pair<std::uint32_t, std::uint32_t>> members;  // (line, segment index), sorted
  int level = 0, layer = 0;                                      // of every member
};
/// Every such set of segments, in O(n log n) for n segments (sorted by direction, offset and
/// position along the line). Lines along a direction of about 7.07 degrees (mod 180) may not
/// be grouped (they are then noded pairwise, as other overlaps).
std::vector<CollinearOverlap> find_collinear_overlaps(const std::vector<CleanLine>& lines);

/// A member segment after noding: it covers pieces [lo, hi) of its carrier's vertices.
struct Span {
  std::uint32_t line = 0, lo = 0, hi = 0;
  bool ascending = true;  // drawn along the carrier's vertex order
};
/// A carrier after noding: its vertex ids in order (crossings and snaps inserted), the spans.
struct OverlapSpans {
  std::vector<std::uint32_t> vertices;
  std::vector<Span> spans;
  int level = 0, layer = 0;
};

/// Lines after noding: every shared vertex, crossing and snap point is a common vertex id.
struct Noded {
  std::vector<Vec2> positions;                      // per vertex id, metres
  std::vector<std::vector<std::uint32_t>> sequences;// per clean line: its vertex ids in order
  /// Per clean line: the indices k (sorted) of the steps sequence[k] -> sequence[k + 1] that
  /// are spans of a carrier; their edges are the carrier's pieces in `overlaps`.
  std::vector<std::vector<std::uint32_t>> span_steps;
  std::vector<OverlapSpans> overlaps;
  std::size_t crossings = 0;
  std::size_t snapped_ends = 0;
};

/// Per piece of a carrier, the attributes its spans give it, by make_edges' rule for an edge
/// shared by lines: two-way if a span is, else the directions of its one-way spans; the largest
/// width; the name and level of the first line (lowest index) that has one. O(S log S).
std::vector<Attributes> piece_attributes(const OverlapSpans& overlap, const std::vector<CleanLine>& lines);
/// Appends to chain_lines[c] every line with a span over a piece of chain c (chain_of_piece:
/// per piece of the carrier, its chain), once per (line, run of pieces in one chain).
void add_overlap_lines(const OverlapSpans& overlap, const std::vector<std::uint32_t>& chain_of_piece,
                       std::vector<std::vector<std::uint32_t>>& chain_lines);

/// Shared vertices (within 1e-9 m), crossings (through routegraph::geometry::intersect, one
/// tag per segment so that self-crossings count) and snapping of line ends.
Noded node_lines(const std::vector<CleanLine>& lines, double snap_tolerance_m);

struct WorkNode {
  Vec2 position{0.0, 0.0};
  int level = 0;
  std::uint64_t rank = 0;  // first-seen order (output ids sort by it)
  bool bend = false;       // made by straightening: never dissolved again
  bool alive = true;
};

struct WorkCorridor {
  std::uint32_t from = 0, to = 0;  // WorkNode indices
  Attributes attributes;           // forward = from -> to
  std::vector<std::uint32_t> lines;// clean line indices, sorted, unique
  std::vector<Vec2> shape;         // original line points strictly between from and to
  bool alive = true;
};

struct WorkGraph {
  std::vector<WorkNode> nodes;
  std::vector<WorkCorridor> corridors;
};

/// Chains between junctions (degree-2 vertices with equal attributes dissolved), straightened
/// into corridors at bends and by Douglas-Peucker within the tolerance; chains whose
/// straightened corridors cross something are straightened again more tightly. bends: nodes
/// made inside chains; crossings_left: some corridors still cross (e.g. after a snap moved an
/// end), for split_at_crossings.
WorkGraph build_corridors(const std::vector<CleanLine>& lines, const Noded& noded, const BuildOptions& options,
                          std::size_t& bends, bool& crossings_left);

/// A corridor's polyline: its from node, its shape, its to node; reversed if asked.
inline std::vector<Vec2> polyline_of(const WorkGraph& graph, const WorkCorridor& corridor, bool reverse) {
  std::vector<Vec2> polyline{graph.nodes[corridor.from].position};
  polyline.insert(polyline.end(), corridor.shape.begin(), corridor.shape.end());
  polyline.push_back(graph.nodes[corridor.to].position);
  if (reverse) std::reverse(polyline.begin(), polyline.end());
  return polyline;
}

/// Sorted union of two sorted unique index lists.
std::vector<std::uint32_t> merge_lines(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b);

// Clean-up passes over the WorkGraph (cleanup.cpp). Each returns what it counted.
std::size_t consolidate(WorkGraph& graph, double tolerance_m);       // nodes merged away
std::size_t split_at_crossings(WorkGraph& graph);                    // crossing nodes made
void round_and_merge(WorkGraph& graph, double resolution_m);         // grid (1 mm in build_graph)
std::size_t drop_fragments(WorkGraph& graph, double min_length_m);  // corridors dropped
void dissolve_straight_nodes(WorkGraph& graph, double bend_threshold_deg, double tolerance_m);
void merge_duplicates(WorkGraph& graph);
std::size_t keep_largest(WorkGraph& graph);                          // nodes dropped

/// What build_graph reports of its clean-up stages.
struct CleanupCounts {
  std::size_t consolidated = 0, crossings = 0, fragments_dropped = 0, nodes_in_smaller_components = 0;
};

/// One clean-up pass of cleanup.cpp on a working graph whose corridor i has lines == {i} (the
/// corridors of the stage's input graph); returns what the pass counts.
using PassBody = std::function<std::size_t(WorkGraph&)>;

/// Runs passes on a graph and, after each, brings the result into the form of the next pass's
/// input: what writing it to a model::Graph and reading it back gives (stages.cpp: from_work,
/// to_work). keep_merged_geometry: corridors merged in the pass keep their shape (else they
/// are straight, StraightenOptions::keep_geometry); drop_isolated: nodes that had no corridor
/// before the pass are dropped too (keep_largest_component).
class PassRunner {
 public:
  virtual ~PassRunner() = default;
  virtual std::size_t pass(const PassBody& body, bool keep_merged_geometry, bool drop_isolated) = 0;
};

/// A clean-up stage of stages.hpp as the passes it runs (one or more).
struct PassStage {
  std::string name;  // the stage function's name
  std::function<void(PassRunner&)> run;
};

/// cleanup_pipeline (stages.hpp) as pass stages, with node_crossings after consolidation if
/// `node_crossings`; the stages add what they count to *counts if given (it must outlive them).
std::vector<PassStage> cleanup_pass_stages(const BuildOptions& options, bool node_crossings, CleanupCounts* counts);

/// Runs a pass stage as the stage functions do: on a model::Graph, converted to a working graph
/// and back around every pass (stages.cpp).
model::Graph run_on_model(const model::Graph& graph, const StageHints& hints, const PassStage& stage);

/// build_graph's corridors during the clean-up (staged.cpp): one WorkGraph in the form the
/// stage functions would give it, kept so between passes without a model::Graph. It holds
/// what that graph would carry: per corridor its provenance (clean line indices) and whether
/// it has geometry, per node its id number (k of "n<k>") and whether it was isolated, and the
/// ids of the corners (the bends, which straighten never dissolves). Corridor levels and
/// layers come from the provenance, as build_graph's StageHints gave them (the level of the
/// first line that has one, the layer of the last line).
class StagedGraph final : public PassRunner {
 public:
  /// From build_corridors' result (corridor lines = clean line indices): the nodes with an
  /// alive corridor in first-seen order, ids n1, n2, ...
  StagedGraph(WorkGraph work, const std::vector<CleanLine>& lines);
  std::size_t pass(const PassBody& body, bool keep_merged_geometry, bool drop_isolated) override;
  /// Per clean line: 1 if an alive corridor came from it.
  std::vector<char> lines_present() const;
  /// The output graph: nodes "n1", ... and corridors "c1", ... in order, straight, positions on
  /// the 1 mm grid, provenance the lines' ids in input order (ids of `input`).
  model::Graph write(const std::vector<SourceLine>& input, const StringTable& strings,
                     const std::optional<double>& default_width_m) const;
  const WorkGraph& work() const { return work_; }
  const std::vector<std::vector<std::uint32_t>>& provenance() const { return provenance_; }
  const std::vector<std::uint32_t>& node_ids() const { return id_; }

 private:
  // The round trip after a pass: input_nodes nodes (and ids) were there before it.
  void settle(std::size_t input_nodes, bool keep_merged_geometry, bool drop_isolated);
  // A corridor as read back: stored in a direction it may be driven in, level and layer from
  // its provenance, its only line itself, a loop dead.
  void read_back(WorkCorridor& corridor, std::uint32_t index);

  WorkGraph work_;
  const std::vector<CleanLine>& lines_;
  std::vector<std::vector<std::uint32_t>> provenance_;  // per corridor: clean lines, sorted, unique
  std::vector<char> has_shape_;                         // per corridor: it has geometry
  std::vector<std::uint32_t> id_;                       // per node: k of "n<k>"
  std::vector<char> isolated_;                          // per node: no corridor refers to it
  std::vector<char> corner_id_;                         // per id number k: n<k> is a corner
};

}  // namespace routegraph::importers::detail
