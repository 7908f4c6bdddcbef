#pragma once
// Steps 2 and 3 of the trajectory importer: a planar graph of straight corridors grown leg by
// leg, and the clean-up passes that make it a route graph. A node stays where it was first
// seen (a point of the path, or a projection onto a corridor): averaging the many points that
// join a busy junction lets it drift off the corridors, chains of merges even more so.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "routegraph/model/planar.hpp"

namespace routegraph::importers::detail {

using model::Vec2;

struct PlanarNode {
  Vec2 at{0.0, 0.0};   ///< metres
  double weight = 0.0; ///< how many points joined it (the heavier node survives a merge)
  bool alive = true;
  std::vector<std::size_t> corridors;  ///< incident corridors, alive or not (filter on use)
  const Vec2& position() const { return at; }
};

struct PlanarCorridor {
  std::size_t a = 0, b = 0;  ///< node indices, a != b
  bool alive = true;
};

class PlanarGraph {
 public:
  /// merge_radius: metres, points closer than this are one node (> 0).
  explicit PlanarGraph(double merge_radius) : radius_(merge_radius) {}

  /// Adds a driven leg from p to q (metres): snaps its ends, routes it through the nodes it
  /// passes and the corridors it crosses, and adds the corridors that are new.
  void add_leg(const Vec2& p, const Vec2& q);

  // --- primitives for the clean-up passes --------------------------------------------------
  std::size_t add_node(const Vec2& p);
  /// Joins u and v unless u == v or they are joined already.
  void connect(std::size_t u, std::size_t v);
  void remove_corridor(std::size_t c);
  /// Replaces corridor c = a-b by a-n and n-b (nothing if n is one of its ends).
  void split(std::size_t c, std::size_t n);
  /// Moves everything of `gone` onto `keep`, at the heavier one's position; drops self-loops.
  void merge_nodes(std::size_t keep, std::size_t gone);
  /// Alive corridors at node n.
  std::vector<std::size_t> incident(std::size_t n) const;
  std::size_t degree(std::size_t n) const { return incident(n).size(); }
  bool joined(std::size_t u, std::size_t v) const { return edges_.count(key(u, v)) > 0; }
  double length(std::size_t c) const;
  /// The nearest alive node within the merge radius of p other than the excluded ones.
  std::optional<std::size_t> node_near(const Vec2& p, std::size_t exclude_a = SIZE_MAX,
                                       std::size_t exclude_b = SIZE_MAX) const;

  double radius() const { return radius_; }
  const std::vector<PlanarNode>& nodes() const { return nodes_; }
  const std::vector<PlanarCorridor>& corridors() const { return corridors_; }
  Vec2 position(std::size_t n) const { return nodes_[n].position(); }
  void kill_node(std::size_t n);

 private:
  static std::pair<std::size_t, std::size_t> key(std::size_t u, std::size_t v) {
    return u < v ? std::pair{u, v} : std::pair{v, u};
  }
  std::size_t snap(const Vec2& p);
  /// The node on corridor c at crossing point p: a node near p, or a new one; c split there.
  std::size_t node_on(std::size_t c, const Vec2& p);

  double radius_;
  std::vector<PlanarNode> nodes_;
  std::vector<PlanarCorridor> corridors_;
  std::set<std::pair<std::size_t, std::size_t>> edges_;  // alive node pairs, (min, max)
};

/// Step 2 for corners that a route generalizer found: the corners (in driving order, with the
/// start and end of the drive) are clustered, each cluster becomes one node at the mean of its
/// corners, and consecutive corners' nodes are joined. Unlike add_leg, nodes are means: the
/// generalizer places one corner at a few tenths of a metre from where it places the same
/// corner on the next pass, and the mean keeps the junction angles those passes measure.
PlanarGraph graph_of_corners(const std::vector<Vec2>& corners, double merge_radius);

/// Which passes of step 3 run besides merging close nodes.
struct CleanUpPasses {
  bool route_through_nodes = true;    ///< corridors passing within the radius of a node are split there
  bool node_every_crossing = true;    ///< corridors crossing without a node get one
  /// Corridors shorter than min_length between two junctions are contracted into one node
  /// (dead-end stubs shorter than min_length are always dropped).
  bool contract_short_corridors = true;
  double min_length = 3.0;            ///< metres
};

/// Step 3: merges close nodes, drops dead-end stubs shorter than min_length and runs the
/// selected passes until nothing changes. (The largest component is kept afterwards, on the
/// route graph: importers::keep_largest_component.)
void clean_up(PlanarGraph& graph, const CleanUpPasses& passes);

}  // namespace routegraph::importers::detail
