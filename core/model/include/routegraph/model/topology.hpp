#pragma once
// Derived, immutable view of a Graph for algorithms: directed corridors, junctions and
// turn-junctions (RouteLoc paper, sections III and IV-C), with adjacency in flat arrays.
//
// Conventions
// - A two-way corridor `c` (from a to b) gives two directed corridors: `c` (a -> b) and
//   `c~` (b -> a); a one-way corridor gives only `c`. The two of a pair know each other.
// - A junction is an ordered pair (incoming directed corridor x -> n, outgoing n -> y) where
//   the outgoing corridor is not the incoming one's reverse. Its angle is the signed turn
//   angle in degrees, in (-180, 180]: 0 = straight on, positive = left (counter-clockwise, as
//   seen from above with x east and y north), negative = right. It is measured between the
//   last segment of the incoming geometry and the first segment of the outgoing geometry.
// - A turn-junction is (c, reverse(c)) with angle 180, one per directed corridor whose
//   reverse exists. It is shared by every junction whose outgoing corridor is c (the paper's
//   junctions cdh and kdh share turn-junction dhd). Turn-junctions are stored after the
//   ordinary junctions in the same array and flagged `turn`.
// - Corridors whose nodes are missing (dangling references) are left out; validation
//   reports them.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "routegraph/model/graph.hpp"
#include "routegraph/model/planar.hpp"  // wrap_angle, for junction angles

namespace routegraph::model {

using NodeIndex = std::uint32_t;
using DirectedIndex = std::uint32_t;
using JunctionIndex = std::uint32_t;
inline constexpr std::uint32_t kNone = 0xffffffffu;

struct DirectedCorridor {
  std::string id;               ///< corridor id, with "~" appended for the reverse direction
  std::uint32_t corridor = 0;   ///< index into Graph::corridors
  bool forward = true;          ///< false: runs against the corridor's geometry
  NodeIndex from = 0, to = 0;   ///< node indices (Graph::nodes order)
  double length = 0.0;          ///< metres (measured length if set, else geometric)
  std::optional<double> width;  ///< metres
  DirectedIndex reverse = kNone;///< the opposite direction, kNone if one-way
  double start_heading = 0.0;   ///< radians, counter-clockwise from +x (east), first segment
  double end_heading = 0.0;     ///< radians, last segment
  std::vector<Vec2> polyline;   ///< metres, in driving direction, end points included
};

struct Junction {
  DirectedIndex in = 0;       ///< incoming directed corridor (ends at `node`)
  DirectedIndex out = 0;      ///< outgoing directed corridor (starts at `node`)
  NodeIndex node = 0;         ///< where the turn happens
  double angle_deg = 0.0;     ///< signed turn angle in (-180, 180], 180 for turn-junctions
  double out_length = 0.0;    ///< metres, length of the outgoing corridor
  bool turn = false;          ///< a turn-junction (U-turn into the reverse corridor)
};

/// A place on a directed corridor.
struct CorridorPoint {
  DirectedIndex corridor = kNone;
  double offset = 0.0;    ///< metres from the corridor's start, in [0, length of the polyline]
  double distance = 0.0;  ///< metres from the query point (for nearest_corridor)
  Vec2 point{0.0, 0.0};   ///< metres, local frame
};

class Topology {
 public:
  /// Builds the view. Never throws for defective graphs: corridors with dangling node
  /// references are skipped; duplicate node ids resolve to the first node.
  explicit Topology(const Graph& graph);

  std::size_t node_count() const noexcept { return node_ids_.size(); }
  const std::string& node_id(NodeIndex n) const { return node_ids_.at(n); }
  std::optional<NodeIndex> find_node(const std::string& id) const;
  const Vec2& node_position(NodeIndex n) const { return node_positions_.at(n); }

  std::span<const DirectedCorridor> corridors() const noexcept { return corridors_; }
  const DirectedCorridor& corridor(DirectedIndex c) const { return corridors_.at(c); }
  std::optional<DirectedIndex> find_corridor(const std::string& directed_id) const;
  /// The directed corridor from node `from` to node `to` (first if several); nullopt if none.
  std::optional<DirectedIndex> find_corridor(NodeIndex from, NodeIndex to) const;
  std::span<const DirectedIndex> corridors_out_of(NodeIndex n) const;
  std::span<const DirectedIndex> corridors_into(NodeIndex n) const;

  /// All junctions, ordinary ones first, then turn-junctions.
  std::span<const Junction> junctions() const noexcept { return junctions_; }
  const Junction& junction(JunctionIndex j) const { return junctions_.at(j); }
  std::size_t junction_count() const noexcept { return ordinary_junctions_; }
  std::size_t turn_junction_count() const noexcept { return junctions_.size() - ordinary_junctions_; }
  /// Junctions (and the turn-junction) whose incoming corridor is c: where a robot on c can go.
  std::span<const JunctionIndex> junctions_out_of(DirectedIndex c) const;
  /// Junctions (including turn-junctions) whose outgoing corridor is c: how a robot enters c.
  std::span<const JunctionIndex> junctions_into(DirectedIndex c) const;
  /// Successors of a junction: the junctions that start on its outgoing corridor.
  std::span<const JunctionIndex> successors(JunctionIndex j) const { return junctions_out_of(junction(j).out); }
  /// The turn-junction (c, reverse(c)), if c has a reverse.
  std::optional<JunctionIndex> turn_junction_of(DirectedIndex c) const;
  /// Label "a>n>b" from node ids (a: start of `in`, n: the junction's node, b: end of `out`).
  std::string junction_label(JunctionIndex j) const;

  /// Nearest point on any directed corridor (both directions of a pair are equally near: the
  /// forward/first one is returned). nullopt if the graph has no corridor. Builds a
  /// CorridorIndex (corridor_index.hpp) each call, linear in the number of corridors: for many
  /// queries build the index once.
  std::optional<CorridorPoint> nearest_corridor(const Vec2& p) const;
  /// The point `offset` metres along directed corridor c, measured along its polyline and
  /// clamped to [0, polyline length]. Throws ContractError for an unknown corridor.
  Vec2 point_at(DirectedIndex c, double offset) const;

 private:
  std::vector<std::string> node_ids_;
  std::vector<Vec2> node_positions_;
  // Id look-up: open-addressing hash tables (power-of-two size, linear probing) whose slots
  // hold indices into node_ids_ / corridors_ (kNone = empty). No per-id allocation, no copy
  // of the ids (an unordered_map cost two thirds of the build time on large grids).
  std::vector<std::uint32_t> node_slots_;
  std::vector<DirectedCorridor> corridors_;
  std::vector<std::uint32_t> corridor_slots_;
  std::vector<std::uint32_t> out_offsets_, out_list_, in_offsets_, in_list_;  // per node (CSR)
  std::vector<Junction> junctions_;
  std::size_t ordinary_junctions_ = 0;
  std::vector<std::uint32_t> jout_offsets_, jout_list_, jin_offsets_, jin_list_;  // per corridor (CSR)
  std::vector<JunctionIndex> turn_of_;  // per corridor, kNone if none
};

}  // namespace routegraph::model
