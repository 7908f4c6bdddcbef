#include "planar_builder.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace routegraph::importers::detail {

std::size_t PlanarGraph::add_node(const Vec2& p) {
  PlanarNode node;
  node.at = p;
  node.weight = 1.0;
  nodes_.push_back(std::move(node));
  return nodes_.size() - 1;
}

void PlanarGraph::connect(std::size_t u, std::size_t v) {
  if (u == v || joined(u, v)) return;
  corridors_.push_back({u, v, true});
  const std::size_t c = corridors_.size() - 1;
  nodes_[u].corridors.push_back(c);
  nodes_[v].corridors.push_back(c);
  edges_.insert(key(u, v));
}

void PlanarGraph::remove_corridor(std::size_t c) {
  PlanarCorridor& corridor = corridors_[c];
  if (!corridor.alive) return;
  corridor.alive = false;
  edges_.erase(key(corridor.a, corridor.b));
}

void PlanarGraph::split(std::size_t c, std::size_t n) {
  const PlanarCorridor corridor = corridors_[c];
  if (!corridor.alive || n == corridor.a || n == corridor.b) return;
  remove_corridor(c);
  connect(corridor.a, n);
  connect(n, corridor.b);
}

void PlanarGraph::kill_node(std::size_t n) {
  for (std::size_t c : incident(n)) remove_corridor(c);
  nodes_[n].alive = false;
}

void PlanarGraph::merge_nodes(std::size_t keep, std::size_t gone) {
  if (keep == gone) return;
  std::vector<std::size_t> others;
  for (std::size_t c : incident(gone)) {
    others.push_back(corridors_[c].a == gone ? corridors_[c].b : corridors_[c].a);
    remove_corridor(c);
  }
  if (nodes_[gone].weight > nodes_[keep].weight) nodes_[keep].at = nodes_[gone].at;
  nodes_[keep].weight += nodes_[gone].weight;
  nodes_[gone].alive = false;
  for (std::size_t other : others) connect(keep, other);
}

std::vector<std::size_t> PlanarGraph::incident(std::size_t n) const {
  std::vector<std::size_t> alive;
  for (std::size_t c : nodes_[n].corridors)
    if (corridors_[c].alive && std::find(alive.begin(), alive.end(), c) == alive.end()) alive.push_back(c);
  return alive;
}

double PlanarGraph::length(std::size_t c) const {
  return (position(corridors_[c].a) - position(corridors_[c].b)).norm();
}

std::optional<std::size_t> PlanarGraph::node_near(const Vec2& p, std::size_t exclude_a, std::size_t exclude_b) const {
  std::optional<std::size_t> best;
  double best_distance = radius_;
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    if (!nodes_[n].alive || n == exclude_a || n == exclude_b) continue;
    const double d = (position(n) - p).norm();
    if (d < best_distance) best_distance = d, best = n;
  }
  return best;
}

std::size_t PlanarGraph::snap(const Vec2& p) {
  if (const auto n = node_near(p)) {
    nodes_[*n].weight += 1.0;
    return *n;
  }
  // A point beside a corridor driven before: a T-junction (or a corner) in its middle.
  std::optional<std::size_t> best;
  double best_distance = radius_;
  for (std::size_t c = 0; c < corridors_.size(); ++c) {
    if (!corridors_[c].alive) continue;
    const double d = model::segment_distance(p, position(corridors_[c].a), position(corridors_[c].b));
    if (d < best_distance) best_distance = d, best = c;
  }
  if (!best) return add_node(p);
  const Vec2 a = position(corridors_[*best].a), b = position(corridors_[*best].b);
  const std::size_t n = add_node(a + model::project_param(p, a, b) * (b - a));
  split(*best, n);
  return n;
}

std::size_t PlanarGraph::node_on(std::size_t c, const Vec2& p) {
  const auto near = node_near(p);
  const std::size_t n = near ? *near : add_node(p);
  split(c, n);
  return n;
}

void PlanarGraph::add_leg(const Vec2& p, const Vec2& q) {
  const std::size_t from = snap(p);
  const std::size_t to = snap(q);
  if (from == to) return;
  const Vec2 a = position(from), b = position(to);

  // What the leg passes on its way, by the parameter along it: nodes within the radius and
  // crossings with corridors (a node is made there).
  struct Event {
    double s;
    std::size_t index;
    bool crossing;
  };
  std::vector<Event> events;
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    if (!nodes_[n].alive || n == from || n == to) continue;
    const double s = model::project_param(position(n), a, b);
    if (s > 0.0 && s < 1.0 && model::segment_distance(position(n), a, b) < radius_) events.push_back({s, n, false});
  }
  const std::size_t existing = corridors_.size();  // corridors added below are the leg's own
  for (std::size_t c = 0; c < existing; ++c) {
    const PlanarCorridor& corridor = corridors_[c];
    if (!corridor.alive || corridor.a == from || corridor.a == to || corridor.b == from || corridor.b == to) continue;
    if (const auto s = model::crossing_param(a, b, position(corridor.a), position(corridor.b))) events.push_back({*s, c, true});
  }
  std::sort(events.begin(), events.end(), [](const Event& x, const Event& y) { return x.s < y.s; });

  std::vector<std::size_t> chain{from};
  for (const Event& event : events) {
    std::size_t n = event.index;
    if (event.crossing) {
      if (!corridors_[event.index].alive) continue;
      n = node_on(event.index, a + event.s * (b - a));
    }
    if (n != chain.back() && n != to) chain.push_back(n);
  }
  chain.push_back(to);
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) connect(chain[k], chain[k + 1]);
}

PlanarGraph graph_of_corners(const std::vector<Vec2>& corners, double merge_radius) {
  // Greedy clustering in driving order, then one pass that moves every corner to its nearest
  // mean (the early means were made of few corners) and recomputes the means.
  std::vector<Vec2> sums;
  std::vector<double> counts;
  std::vector<std::size_t> cluster_of(corners.size());
  const auto nearest = [&](const Vec2& p) {
    std::size_t best = SIZE_MAX;
    double best_distance = merge_radius;
    for (std::size_t k = 0; k < sums.size(); ++k) {
      if (counts[k] == 0.0) continue;
      const double d = (sums[k] / counts[k] - p).norm();
      if (d < best_distance) best_distance = d, best = k;
    }
    return best;
  };
  for (std::size_t i = 0; i < corners.size(); ++i) {
    std::size_t k = nearest(corners[i]);
    if (k == SIZE_MAX) {
      sums.push_back(Vec2(0.0, 0.0));
      counts.push_back(0.0);
      k = sums.size() - 1;
    }
    sums[k] += corners[i];
    counts[k] += 1.0;
    cluster_of[i] = k;
  }
  std::vector<Vec2> means(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k) means[k] = sums[k] / counts[k];
  std::fill(sums.begin(), sums.end(), Vec2(0.0, 0.0));
  std::fill(counts.begin(), counts.end(), 0.0);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    std::size_t best = cluster_of[i];
    for (std::size_t k = 0; k < means.size(); ++k)
      if ((means[k] - corners[i]).norm() < (means[best] - corners[i]).norm()) best = k;
    cluster_of[i] = best;
    sums[best] += corners[i];
    counts[best] += 1.0;
  }

  PlanarGraph graph(merge_radius);
  std::vector<std::size_t> node_of(sums.size(), SIZE_MAX);
  for (std::size_t i = 0; i < corners.size(); ++i) {  // nodes in first-visit order
    const std::size_t k = cluster_of[i];
    if (node_of[k] != SIZE_MAX) continue;
    node_of[k] = graph.add_node(sums[k] / counts[k]);
  }
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) graph.connect(node_of[cluster_of[i]], node_of[cluster_of[i + 1]]);
  return graph;
}

}  // namespace routegraph::importers::detail
