#pragma once
// Shortest routes on a route graph (the route assistant of the RouteLoc paper, section VI).
//
// The search runs over directed corridors (state = "has driven corridor d to its end"), so that
// a turn penalty can be charged per junction: cost = metres driven + turn_penalty_m_per_deg *
// |turn angle| at every junction passed (a U-turn at a dead end counts 180 deg). One-way
// corridors are driven only forwards (the Topology has no reverse for them). It is A* with the
// straight-line distance to the goal, scaled by the smallest ratio corridor length / polyline
// length in the graph (so admissible even when measured lengths are shorter than the
// geometry); when that ratio is 0 or positions are not finite it is plain Dijkstra.
//
// Vertical links: a corridor whose two nodes carry different Node::level values is a vertical
// link (lift, stairs, ramp): it costs its length, no turn penalty is charged into or out of it,
// and instructions say "take ... to level L". The heuristic stays admissible for it.
//
// Frames and units: metres in the graph's local frame; offsets in metres along a directed
// corridor's polyline from its start; angles in degrees, + = left.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/model/corridor_index.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::routing {

struct RouteOptions {
  /// Metres of cost per degree of turn at a junction (0: shortest by length alone).
  double turn_penalty_m_per_deg = 0.0;
  /// Metres; corridors narrower than this are not driven. Corridors without a width are.
  double min_width_m = 0.0;
  /// Ids to avoid: node ids (no corridor into or out of them), physical corridor ids (both
  /// directions) or directed ids ("c~": only that direction). Unknown ids: see Planner.
  std::vector<std::string> avoid;
  /// false: plain Dijkstra (the heuristic is 0), for comparisons and tests.
  bool use_heuristic = true;
};

/// Where a route starts or ends: a node, or a point on a corridor.
struct Place {
  model::NodeIndex node = model::kNone;  ///< set: at this node
  /// Else: point.corridor and point.offset (polyline metres). As a start, the robot faces
  /// point.corridor's direction; it may turn around there, which counts as a 180 deg turn.
  model::CorridorPoint point;
  static Place at_node(model::NodeIndex n) { Place p; p.node = n; return p; }
  static Place on_corridor(model::DirectedIndex c, double offset) {
    Place p;
    p.point.corridor = c;
    p.point.offset = offset;
    return p;
  }
  bool is_node() const { return node != model::kNone; }
};

/// One directed corridor of a route, driven from from_offset to to_offset (polyline metres).
struct Step {
  model::DirectedIndex corridor = model::kNone;
  double from_offset = 0.0;
  double to_offset = 0.0;
  double length_m = 0.0;  ///< metres driven on it (in the corridor's length metric)
  double turn_deg = 0.0;  ///< signed turn entering it (0 for the first step unless turn-around: 180)
};

struct Route {
  Place from, to;
  std::vector<Step> steps;  ///< empty: from and to are the same place
  double length_m = 0.0;    ///< metres driven
  double cost = 0.0;        ///< length + turn penalties, metres
  std::size_t settled = 0;  ///< search states settled (a measure of the work done)
};

/// Plans routes on one graph. Holds scratch arrays reused across queries: not thread-safe
/// (use one Planner per thread). The graph and topology must outlive it.
class Planner {
 public:
  /// Throws routegraph::InputError naming the id if an avoided id is neither a node nor a
  /// corridor, ContractError for a negative or non-finite penalty or width.
  Planner(const model::Graph& graph, const model::Topology& topology, RouteOptions options = {});

  /// The cheapest route, or nullopt if the goal cannot be reached. Throws ContractError for a
  /// place with an unknown node or corridor index.
  std::optional<Route> plan(const Place& from, const Place& to) const;

  /// The nearest point to p (graph frame, metres) on a corridor that may be driven in at least
  /// one direction; nullopt if there is none. Uses the CorridorIndex.
  std::optional<model::CorridorPoint> snap(const model::Vec2& p) const;

  /// Whether directed corridor d may be driven (width, avoid list).
  bool usable(model::DirectedIndex d) const { return usable_[d] != 0; }
  /// True for a vertical link: its corridor has Corridor::vertical set, or its nodes carry
  /// different levels.
  bool vertical(model::DirectedIndex d) const { return vertical_[d] != 0; }
  /// The declared vertical link (kind, shaft) of directed corridor d; nullptr if none.
  const model::VerticalLink* vertical_link(model::DirectedIndex d) const {
    const auto& link = graph_.corridors[topology_.corridor(d).corridor].vertical;
    return link ? &*link : nullptr;
  }
  /// The level of node n ("" if none).
  const std::string& level(model::NodeIndex n) const { return levels_[n]; }
  /// Scale of the straight-line heuristic in [0, 1]; 0 means Dijkstra.
  double heuristic_scale() const { return heuristic_scale_; }
  /// Metres per polyline metre of corridor d (measured length / polyline length, 1 if none).
  double metric(model::DirectedIndex d) const { return metric_[d]; }
  const model::Graph& graph() const { return graph_; }
  const model::Topology& topology() const { return topology_; }
  const RouteOptions& options() const { return options_; }

 private:
  double turn_cost(model::DirectedIndex in, model::DirectedIndex out, double angle_deg) const;

  const model::Graph& graph_;
  const model::Topology& topology_;
  RouteOptions options_;
  model::CorridorIndex index_;
  std::vector<std::uint8_t> usable_, vertical_;
  std::vector<double> metric_, polyline_length_, length_;
  // Compact search graph (CSR per directed corridor): the usable ways on, each with its cost
  // (turn penalty + the next corridor's length) and the position the next corridor ends at.
  struct Next {
    model::DirectedIndex corridor;
    double turn;  // turn cost into it, metres
  };
  std::vector<std::uint32_t> next_offsets_;
  std::vector<Next> next_;
  std::vector<model::Vec2> end_;
  std::vector<model::NodeIndex> to_node_;
  std::vector<std::string> levels_;
  double heuristic_scale_ = 0.0;
  // Scratch per directed corridor; valid where stamp_ == generation_.
  mutable std::vector<double> cost_;
  mutable std::vector<std::uint32_t> parent_, stamp_;
  mutable std::vector<std::uint8_t> closed_;
  mutable std::uint32_t generation_ = 0;
};

}  // namespace routegraph::routing
