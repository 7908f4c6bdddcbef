// Clean-up passes over the corridor graph: consolidation of close junctions, nodes at any
// remaining crossing, the 1 mm grid, dead-end fragments, straight degree-2 nodes, duplicate
// corridors and the largest component.
#include <algorithm>
#include <map>
#include <numeric>
#include <unordered_map>

#include "internal.hpp"
#include "routegraph/model/disjoint_sets.hpp"
#include "routegraph/model/flat_index_map.hpp"
#include "routegraph/geometry/intersect.hpp"
#include "spatial_grid.hpp"

namespace routegraph::importers::detail {
namespace {

constexpr std::uint32_t kNoIndex = 0xffffffffu;

// Alive corridors per node (CSR), built from the current graph.
struct Incidence {
  std::vector<std::uint32_t> offsets, corridors;
  explicit Incidence(const WorkGraph& graph) : offsets(graph.nodes.size() + 1, 0) {
    for (const WorkCorridor& c : graph.corridors)
      if (c.alive) ++offsets[c.from + 1], ++offsets[c.to + 1];
    for (std::size_t n = 0; n < graph.nodes.size(); ++n) offsets[n + 1] += offsets[n];
    corridors.resize(offsets.back());
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t i = 0; i < graph.corridors.size(); ++i)
      if (graph.corridors[i].alive) corridors[fill[graph.corridors[i].from]++] = i, corridors[fill[graph.corridors[i].to]++] = i;
  }
  std::uint32_t degree(std::uint32_t n) const { return offsets[n + 1] - offsets[n]; }
  std::uint32_t at(std::uint32_t n, std::uint32_t k) const { return corridors[offsets[n] + k]; }
};

std::uint32_t other_end(const WorkCorridor& c, std::uint32_t n) { return c.from == n ? c.to : c.from; }

double length(const WorkGraph& graph, const WorkCorridor& c) {
  return (graph.nodes[c.to].position - graph.nodes[c.from].position).norm();
}

// Points corridors at representatives (target[n], kNoIndex = unchanged); corridors that become
// loops disappear.
void redirect(WorkGraph& graph, const std::vector<std::uint32_t>& target) {
  for (WorkCorridor& c : graph.corridors) {
    if (!c.alive) continue;
    if (target[c.from] != kNoIndex) c.from = target[c.from];
    if (target[c.to] != kNoIndex) c.to = target[c.to];
    if (c.from == c.to) c.alive = false;
  }
}

// Merges each group (members listed by root) into its lowest-rank member, placed at `place`.
std::size_t merge_groups(WorkGraph& graph, const std::vector<std::vector<std::uint32_t>>& groups,
                         const std::vector<Vec2>& places) {
  std::vector<std::uint32_t> target(graph.nodes.size(), kNoIndex);
  std::size_t merged = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& members = groups[g];
    const std::uint32_t keep = *std::min_element(members.begin(), members.end(), [&](std::uint32_t a, std::uint32_t b) {
      return graph.nodes[a].rank < graph.nodes[b].rank;
    });
    WorkNode& kept = graph.nodes[keep];
    kept.position = places[g];
    for (std::uint32_t m : members) {
      if (!kept.level) kept.level = graph.nodes[m].level;
      if (m == keep) continue;
      target[m] = keep;
      graph.nodes[m].alive = false;
      ++merged;
    }
  }
  redirect(graph, target);
  return merged;
}

}  // namespace

std::size_t consolidate(WorkGraph& graph, double tolerance_m) {
  if (tolerance_m <= 0.0) return 0;
  const Incidence incidence(graph);
  SpatialGrid grid(tolerance_m);
  std::vector<std::uint32_t> junctions;
  for (std::uint32_t n = 0; n < graph.nodes.size(); ++n)
    if (graph.nodes[n].alive && incidence.degree(n) >= 3) junctions.push_back(n), grid.insert(graph.nodes[n].position, n);
  model::DisjointSets forest(graph.nodes.size());  // a cluster's representative: its lowest node
  for (std::uint32_t n : junctions)
    grid.near(graph.nodes[n].position, tolerance_m, [&](std::uint32_t m) {
      if (m != n && (graph.nodes[m].position - graph.nodes[n].position).norm() < tolerance_m &&
          !levels_conflict(graph.nodes[m].level, graph.nodes[n].level))
        forest.unite_lowest(m, n);
    });
  std::map<std::size_t, std::vector<std::uint32_t>> clusters;
  for (std::uint32_t n : junctions) clusters[forest.find(n)].push_back(n);
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<Vec2> centroids;
  for (auto& [root, members] : clusters) {
    if (members.size() < 2) continue;
    Vec2 sum(0.0, 0.0);
    for (std::uint32_t m : members) sum += graph.nodes[m].position;
    centroids.push_back(sum / double(members.size()));
    groups.push_back(std::move(members));
  }
  return merge_groups(graph, groups, centroids);
}

std::size_t split_at_crossings(WorkGraph& graph) {
  std::vector<geometry::TaggedPolyline> segments;
  for (std::uint32_t i = 0; i < graph.corridors.size(); ++i) {
    const WorkCorridor& c = graph.corridors[i];
    if (c.alive) segments.push_back({i, {graph.nodes[c.from].position, graph.nodes[c.to].position}});
  }
  geometry::IntersectOptions options;
  options.endpoint_tolerance_m = 1e-9;
  struct Split {
    std::uint32_t corridor;
    double t;
    std::uint32_t node;
    bool operator<(const Split& o) const { return corridor != o.corridor ? corridor < o.corridor : t < o.t; }
  };
  std::vector<Split> splits;
  std::map<std::pair<double, double>, std::uint32_t> made;
  for (const geometry::Crossing& crossing : geometry::intersect(segments, options)) {
    const std::uint32_t ids[2] = {static_cast<std::uint32_t>(crossing.tag_a), static_cast<std::uint32_t>(crossing.tag_b)};
    const WorkCorridor& a = graph.corridors[ids[0]];
    const WorkCorridor& b = graph.corridors[ids[1]];
    if (apart(a.attributes.level, a.attributes.layer, b.attributes.level, b.attributes.layer)) continue;
    if (std::minmax(a.from, a.to) == std::minmax(b.from, b.to)) continue;  // duplicates: merged later
    std::uint32_t node = kNoIndex;
    for (const WorkCorridor* c : {&a, &b})
      for (std::uint32_t end : {c->from, c->to})
        if (node == kNoIndex && (graph.nodes[end].position - crossing.point).norm() <= 1e-7) node = end;
    if (node == kNoIndex) {
      auto [it, added] = made.try_emplace({crossing.point.x(), crossing.point.y()}, static_cast<std::uint32_t>(graph.nodes.size()));
      if (added) {
        WorkNode created;
        created.position = crossing.point;
        created.level = a.attributes.level ? a.attributes.level : b.attributes.level;
        created.rank = (std::uint64_t(1) << 40) + made.size();  // after every input vertex
        graph.nodes.push_back(created);
      }
      node = it->second;
    }
    for (std::uint32_t id : ids) {
      const WorkCorridor& c = graph.corridors[id];
      if (node == c.from || node == c.to) continue;
      const Vec2 from = graph.nodes[c.from].position, d = graph.nodes[c.to].position - from;
      splits.push_back({id, (graph.nodes[node].position - from).dot(d) / d.squaredNorm(), node});
    }
  }
  std::sort(splits.begin(), splits.end());
  for (std::size_t k = 0; k < splits.size();) {
    const std::uint32_t id = splits[k].corridor;
    WorkCorridor original = graph.corridors[id];
    const Vec2 from = graph.nodes[original.from].position, d = graph.nodes[original.to].position - from;
    std::uint32_t start = original.from;
    std::size_t shape_next = 0;
    bool first = true;
    auto emit = [&](std::uint32_t end, double t_end) {
      WorkCorridor piece = original;
      piece.from = start;
      piece.to = end;
      piece.shape.clear();
      for (; shape_next < original.shape.size() && (original.shape[shape_next] - from).dot(d) / d.squaredNorm() < t_end;
           ++shape_next)
        piece.shape.push_back(original.shape[shape_next]);
      if (first) graph.corridors[id] = std::move(piece);
      else graph.corridors.push_back(std::move(piece));
      first = false;
      start = end;
    };
    for (; k < splits.size() && splits[k].corridor == id; ++k)
      if (splits[k].node != start) emit(splits[k].node, splits[k].t);
    emit(original.to, 2.0);
  }
  return made.size();
}

void round_and_merge(WorkGraph& graph, double resolution_m) {
  const Incidence incidence(graph);
  const double scale = 1.0 / resolution_m;  // 1000 exactly for 1 mm
  // Groups per grid key; nodes of conflicting levels on one grid point (a lift's landings)
  // get groups of their own.
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> groups_of;
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<Vec2> places;
  std::vector<int> group_level;
  for (std::uint32_t n = 0; n < graph.nodes.size(); ++n) {
    if (!graph.nodes[n].alive || incidence.degree(n) == 0) continue;
    const Vec2& p = graph.nodes[n].position;
    const auto x = std::llround(p.x() * scale), y = std::llround(p.y() * scale);
    const Vec2 place(double(x) / scale, double(y) / scale);
    const int level = graph.nodes[n].level;
    const std::uint64_t key = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(y);
    std::vector<std::size_t>& candidates = groups_of[key];
    // A hash collision of different millimetres only costs a separate group.
    auto it = std::find_if(candidates.begin(), candidates.end(),
                           [&](std::size_t g) { return places[g] == place && !levels_conflict(group_level[g], level); });
    std::size_t g = 0;
    if (it == candidates.end()) {
      g = groups.size();
      candidates.push_back(g);
      groups.emplace_back(), places.push_back(place), group_level.push_back(level);
    } else {
      g = *it;
      if (!group_level[g]) group_level[g] = level;
    }
    groups[g].push_back(n);
  }
  merge_groups(graph, groups, places);
}

std::size_t drop_fragments(WorkGraph& graph, double min_length_m) {
  if (min_length_m <= 0.0) return 0;
  std::size_t dropped = 0;
  for (bool changed = true; changed;) {
    changed = false;
    const Incidence incidence(graph);
    std::vector<std::uint32_t> doomed;
    for (std::uint32_t dead_end = 0; dead_end < graph.nodes.size(); ++dead_end) {
      if (incidence.degree(dead_end) != 1) continue;
      // Walk the branch through degree-2 nodes to a junction or another dead end.
      std::vector<std::uint32_t> branch;
      double total = 0.0;
      std::uint32_t node = dead_end, corridor = incidence.at(dead_end, 0);
      while (true) {
        branch.push_back(corridor);
        total += length(graph, graph.corridors[corridor]);
        if (total >= min_length_m) break;
        node = other_end(graph.corridors[corridor], node);
        if (incidence.degree(node) != 2) break;
        corridor = incidence.at(node, 0) == corridor ? incidence.at(node, 1) : incidence.at(node, 0);
        if (corridor == branch.front()) break;
      }
      if (total < min_length_m) doomed.insert(doomed.end(), branch.begin(), branch.end());
    }
    for (std::uint32_t c : doomed)
      if (graph.corridors[c].alive) graph.corridors[c].alive = false, ++dropped, changed = true;
  }
  return dropped;
}

void dissolve_straight_nodes(WorkGraph& graph, double bend_threshold_deg, double tolerance_m) {
  Incidence incidence(graph);
  for (std::uint32_t n = 0; n < graph.nodes.size(); ++n) {
    if (!graph.nodes[n].alive || graph.nodes[n].bend || incidence.degree(n) != 2) continue;
    const std::uint32_t i1 = incidence.at(n, 0), i2 = incidence.at(n, 1);
    WorkCorridor& c1 = graph.corridors[i1];
    WorkCorridor& c2 = graph.corridors[i2];
    if (i1 == i2 || !c1.alive || !c2.alive) continue;
    const std::uint32_t a = other_end(c1, n), b = other_end(c2, n);
    if (a == b || !c1.attributes.same_except_direction(c2.attributes)) continue;
    // Directions along a -> n -> b.
    const bool c1_forward = c1.to == n, c2_forward = c2.from == n;
    const bool along = c1_forward ? c1.attributes.forward : c1.attributes.backward;
    const bool against = c1_forward ? c1.attributes.backward : c1.attributes.forward;
    if (along != (c2_forward ? c2.attributes.forward : c2.attributes.backward) ||
        against != (c2_forward ? c2.attributes.backward : c2.attributes.forward))
      continue;
    const Vec2 &pa = graph.nodes[a].position, &pn = graph.nodes[n].position, &pb = graph.nodes[b].position;
    if (model::turn_deg(pa, pn, pb) > bend_threshold_deg) continue;
    std::vector<Vec2> shape = c1.shape;
    if (!c1_forward) std::reverse(shape.begin(), shape.end());
    shape.push_back(pn);
    if (c2_forward) shape.insert(shape.end(), c2.shape.begin(), c2.shape.end());
    else shape.insert(shape.end(), c2.shape.rbegin(), c2.shape.rend());
    if (std::any_of(shape.begin(), shape.end(), [&](const Vec2& p) { return model::segment_distance(p, pa, pb) > tolerance_m; }))
      continue;
    c1.from = a;
    c1.to = b;
    c1.attributes.forward = along;
    c1.attributes.backward = against;
    c1.lines = merge_lines(c1.lines, c2.lines);
    c1.shape = std::move(shape);
    c2.alive = false;
    graph.nodes[n].alive = false;
    for (std::uint32_t k = incidence.offsets[b]; k < incidence.offsets[b + 1]; ++k)
      if (incidence.corridors[k] == i2) incidence.corridors[k] = i1;
  }
}

void merge_duplicates(WorkGraph& graph) {
  model::FlatIndexMap first(graph.corridors.size());
  for (std::uint32_t i = 0; i < graph.corridors.size(); ++i) {
    WorkCorridor& c = graph.corridors[i];
    if (!c.alive) continue;
    const std::uint64_t key = (std::uint64_t(std::min(c.from, c.to)) << 32) | std::max(c.from, c.to);
    const auto [kept_index, added] = first.try_emplace(key, i);
    if (added) continue;
    WorkCorridor& kept = graph.corridors[kept_index];
    const bool same = kept.from == c.from;
    kept.attributes.forward |= same ? c.attributes.forward : c.attributes.backward;
    kept.attributes.backward |= same ? c.attributes.backward : c.attributes.forward;
    if (c.attributes.width && (!kept.attributes.width || *c.attributes.width > *kept.attributes.width))
      kept.attributes.width = c.attributes.width;
    if (!kept.attributes.name) kept.attributes.name = c.attributes.name;
    kept.lines = merge_lines(kept.lines, c.lines);
    c.alive = false;
  }
}

std::size_t keep_largest(WorkGraph& graph) {
  model::DisjointSets forest(graph.nodes.size());  // a component's representative: its lowest node
  std::vector<char> used(graph.nodes.size(), 0);
  for (const WorkCorridor& c : graph.corridors)
    if (c.alive) forest.unite_lowest(c.from, c.to), used[c.from] = used[c.to] = 1;
  std::unordered_map<std::size_t, std::size_t> size;
  for (std::uint32_t n = 0; n < graph.nodes.size(); ++n)
    if (used[n]) ++size[forest.find(n)];
  // Largest by node count; ties go to the component seen first (lowest root index).
  std::uint32_t best = kNoIndex;
  for (std::uint32_t n = 0; n < graph.nodes.size(); ++n)
    if (used[n] && forest.find(n) == n && (best == kNoIndex || size[n] > size[best])) best = n;
  std::size_t dropped = 0;
  for (std::uint32_t n = 0; n < graph.nodes.size(); ++n)
    if (used[n] && forest.find(n) != best) ++dropped;
  for (WorkCorridor& c : graph.corridors)
    if (c.alive && forest.find(c.from) != best) c.alive = false;
  return dropped;
}

}  // namespace routegraph::importers::detail
