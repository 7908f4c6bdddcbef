// Step 3 of the trajectory importer: passes that turn the grown graph into a clean route graph.
#include <algorithm>
#include <numeric>

#include "planar_builder.hpp"

namespace routegraph::importers::detail {
namespace {

constexpr int kMaxRounds = 50;  // each pass converges in a few rounds; this only bounds bad cases

// Nodes closer than the radius (the means drifted together): the closest pair first.
bool merge_close_nodes(PlanarGraph& graph) {
  bool changed = false;
  for (int round = 0; round < kMaxRounds; ++round) {
    double best = graph.radius();
    std::size_t keep = 0, gone = 0;
    const auto& nodes = graph.nodes();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!nodes[i].alive) continue;
      for (std::size_t j = i + 1; j < nodes.size(); ++j) {
        if (!nodes[j].alive) continue;
        const double d = (graph.position(i) - graph.position(j)).norm();
        if (d < best) best = d, keep = i, gone = j;
      }
    }
    if (keep == gone) break;
    graph.merge_nodes(keep, gone);
    changed = true;
  }
  return changed;
}

// A corridor passing within the radius of a node is split there (a corner or junction on it).
bool route_through_nodes(PlanarGraph& graph) {
  bool changed = false;
  // Only the corridors there when the pass began: the halves of a split wait for the next
  // round, so that a pass always ends (kMaxRounds bounds the rounds).
  const std::size_t existing = graph.corridors().size();
  for (std::size_t c = 0; c < existing; ++c) {
    const PlanarCorridor corridor = graph.corridors()[c];
    if (!corridor.alive) continue;
    const Vec2 a = graph.position(corridor.a), b = graph.position(corridor.b);
    double best = graph.radius();
    std::size_t on = SIZE_MAX;
    for (std::size_t n = 0; n < graph.nodes().size(); ++n) {
      if (!graph.nodes()[n].alive || n == corridor.a || n == corridor.b) continue;
      const double s = model::project_param(graph.position(n), a, b);
      const double d = model::segment_distance(graph.position(n), a, b);
      if (s > 0.0 && s < 1.0 && d < best) best = d, on = n;
    }
    if (on == SIZE_MAX) continue;
    graph.split(c, on);
    changed = true;
  }
  return changed;
}

// Corridors that cross without a node get one at the crossing.
bool node_every_crossing(PlanarGraph& graph) {
  bool changed = false;
  const std::size_t existing = graph.corridors().size();  // as in route_through_nodes
  for (std::size_t c = 0; c < existing; ++c) {
    for (std::size_t d = c + 1; d < existing; ++d) {
      const PlanarCorridor x = graph.corridors()[c], y = graph.corridors()[d];
      if (!x.alive) break;
      if (!y.alive || x.a == y.a || x.a == y.b || x.b == y.a || x.b == y.b) continue;
      const Vec2 p = graph.position(x.a), q = graph.position(x.b);
      const auto s = model::crossing_param(p, q, graph.position(y.a), graph.position(y.b));
      if (!s) continue;
      const Vec2 at = p + *s * (q - p);
      const auto near = graph.node_near(at);
      const std::size_t n = near ? *near : graph.add_node(at);
      graph.split(c, n);
      graph.split(d, n);
      changed = true;
    }
  }
  return changed;
}

// Corridors shorter than min_length: a dead-end stub is dropped, anything else contracted
// if `contract`.
bool remove_short_corridors(PlanarGraph& graph, double min_length, bool contract) {
  bool changed = false;
  for (std::size_t c = 0; c < graph.corridors().size(); ++c) {
    const PlanarCorridor corridor = graph.corridors()[c];
    if (!corridor.alive || graph.length(c) >= min_length) continue;
    const bool a_end = graph.degree(corridor.a) == 1, b_end = graph.degree(corridor.b) == 1;
    if (!a_end && !b_end && !contract) continue;
    if (a_end || b_end) {
      graph.remove_corridor(c);
      if (a_end) graph.kill_node(corridor.a);
      if (b_end) graph.kill_node(corridor.b);
    } else {
      graph.merge_nodes(corridor.a, corridor.b);
    }
    changed = true;
  }
  // Nodes left without corridors are gone.
  for (std::size_t n = 0; n < graph.nodes().size(); ++n)
    if (graph.nodes()[n].alive && graph.degree(n) == 0) graph.kill_node(n);
  return changed;
}

}  // namespace

void clean_up(PlanarGraph& graph, const CleanUpPasses& passes) {
  for (int round = 0; round < kMaxRounds; ++round) {
    bool changed = merge_close_nodes(graph);
    if (passes.route_through_nodes) changed |= route_through_nodes(graph);
    if (passes.node_every_crossing) changed |= node_every_crossing(graph);
    changed |= remove_short_corridors(graph, passes.min_length, passes.contract_short_corridors);
    if (!changed) break;
  }
}

}  // namespace routegraph::importers::detail
