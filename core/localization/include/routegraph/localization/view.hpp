#pragma once
// The graph as the robot perceives it: a coarser view of any route graph that the localizer
// matches corners against, with every estimate mapped back to the original graph's ids.
//
// Graphs made from maps, plans or by hand hold detail finer than the route generalizer
// resolves (about 1 m of straight travel, 30 degrees of turn, a corridor's half width): door
// spurs every few metres, bubbles around pillars, knots of 1-3 m corridors where corridors
// meet, corridors split at straight-through nodes, and polylines whose last segment is a few
// centimetres long and points anywhere. None of that is a corner for the robot. The view:
//  1. drops dead ends shorter than spur_max_m whose other node stays a junction (door spurs,
//     skeleton twigs), repeatedly;
//  2. of parallel corridors between the same two nodes keeps the shortest (bubbles around
//     pillars and furniture);
//  3. merges corridors through degree-2 nodes that turn by less than straight_max_deg;
//  4. contracts knots: nodes joined by corridors shorter than knot_max_m become one node at
//     their mean position (a cluster at most knot_extent_m across), then merges again (3);
//  5. simplifies every polyline to simplify_m, so that a junction's angle is measured between
//     stretches of about a corridor's width, not between the last few centimetres.
//  6. optionally (split_bends, off by default) splits polyline corridors where the route
//     generalizer, driving along them, finds a corner.
// Lengths and headings then come from the simplified geometry. Where the view changes nothing
// (the hand-made reference graphs) it is the original graph.
//
// Frames: metres in the graph's local frame. Nothing here throws for valid topologies.
#include <cstddef>
#include <memory>
#include <vector>

#include "routegraph/corners/generalizer.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::localization {

// The route generalizer of core/corners, as the localizer and its view use it.
using corners::Corner;
using corners::GeneralizerOptions;
using corners::RouteGeneralizer;
using corners::generalize;

struct ViewOptions {
  bool enabled = true;
  /// Metres: dead ends shorter than this are not places a robot's corners can tell apart from
  /// the corridor they leave (doors, niches, skeleton twigs).
  double spur_max_m = 3.0;
  /// Degrees: a degree-2 node that turns less than this is no corner (the generalizer's
  /// min_corner_angle_deg).
  double straight_max_deg = 30.0;
  /// Metres: corridors shorter than this are inside one junction area. 1.5: 2.5 m joined real
  /// junctions of the graphs made from drives (CSAIL: seeds meeting the criterion 4 -> 2 of 4).
  double knot_max_m = 1.5;
  /// Metres: a contracted knot is at most this far across (bounding-box diagonal).
  double knot_extent_m = 5.0;
  /// Metres: Douglas-Peucker tolerance of the view's polylines (headings over ~ a corridor's
  /// half width).
  double simplify_m = 0.4;
  /// Metres: no polyline vertex this close to a corridor's ends, so that the first and last
  /// segments, between which junction angles are measured, are at least this long (or the
  /// whole corridor). Without it, on the CSAIL trajectory graph with knots contracted, exact
  /// odometry was right 36 % of the time after localizing instead of 88 %.
  double end_segment_min_m = 1.5;
  /// Split polyline corridors where the route generalizer, driving them, finds corners
  /// (gradual bends over 10-30 m of curved outdoor paths and skeletons). Off: on the synthetic
  /// curved campus (tests/unit/localization/test_independent_graphs.cpp) it made the robot
  /// confident but wrong 17-23 % of the time, where the curves unsplit leave it unsure.
  bool split_bends = false;
  /// Metres: the heading at a node is the chord to the point this far along the corridor
  /// (or its whole length), used to decide whether a degree-2 node is straight.
  double heading_chord_m = 3.0;
};

/// A place on the original graph.
struct OriginalPoint {
  model::DirectedIndex corridor = model::kNone;  ///< original directed corridor
  double offset = 0.0;                           ///< metres along it
};

class LocalizationView {
 public:
  /// Builds the view of `original` (which must outlive the view).
  LocalizationView(const model::Topology& original, const ViewOptions& options = {});
  LocalizationView(const LocalizationView&) = delete;
  LocalizationView& operator=(const LocalizationView&) = delete;

  /// The topology to localize on: the original itself when the view changes nothing.
  const model::Topology& topology() const { return identity_ ? original_ : *view_topology_; }
  /// True when the view is the original graph.
  bool identity() const { return identity_; }
  const model::Topology& original() const { return original_; }
  /// The view graph (empty when identity()).
  const model::Graph& graph() const { return view_graph_; }

  /// The original directed corridor (running the same way) nearest to `position` among those
  /// the view's directed corridor `c` was made of, with the offset of the projection. For an
  /// identity view: (c, offset).
  OriginalPoint to_original(model::DirectedIndex c, double offset, const model::Vec2& position) const;

 private:
  const model::Topology& original_;
  bool identity_ = true;
  model::Graph view_graph_;
  std::unique_ptr<model::Topology> view_topology_;
  /// Per view directed corridor, the original directed corridors it was made of, in order.
  std::vector<std::vector<model::DirectedIndex>> members_;
};

}  // namespace routegraph::localization
