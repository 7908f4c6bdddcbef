// Medial axis -> straight corridor lines: spur pruning, junction clusters, Douglas-Peucker.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <span>
#include <utility>

#include "internal.hpp"
#include "routegraph/model/simplify.hpp"
#include "routegraph/model/disjoint_sets.hpp"

namespace routegraph::importers::occupancy_detail {
namespace {

using geometry::MedialAxis;
using model::Vec2;

// The medial axis as an undirected graph whose vertices can be removed.
class AxisGraph {
 public:
  explicit AxisGraph(const MedialAxis& axis) : axis_(axis), neighbours_(axis.vertices.size()), alive_(axis.vertices.size(), 1) {
    std::set<std::pair<std::size_t, std::size_t>> seen;
    for (const auto& [a, b] : axis.edges)
      if (a != b && seen.insert(std::minmax(a, b)).second) {
        neighbours_[a].push_back(b);
        neighbours_[b].push_back(a);
      }
    degree_.resize(neighbours_.size());
    for (std::size_t v = 0; v < neighbours_.size(); ++v) degree_[v] = neighbours_[v].size();
  }

  std::size_t size() const { return neighbours_.size(); }
  bool alive(std::size_t v) const { return alive_[v] != 0; }
  std::size_t degree(std::size_t v) const { return degree_[v]; }
  const Vec2& position(std::size_t v) const { return axis_.vertices[v]; }
  double clearance(std::size_t v) const { return axis_.clearance[v]; }
  double distance(std::size_t a, std::size_t b) const { return (position(a) - position(b)).norm(); }

  template <class F>
  void for_alive_neighbours(std::size_t v, F&& f) const {
    for (std::size_t n : neighbours_[v])
      if (alive_[n]) f(n);
  }
  // The alive neighbour of a degree-2 vertex other than `previous`.
  std::size_t next_along(std::size_t v, std::size_t previous) const {
    for (std::size_t n : neighbours_[v])
      if (alive_[n] && n != previous) return n;
    return previous;
  }
  void remove(std::size_t v) {
    if (!alive_[v]) return;
    alive_[v] = 0;
    for (std::size_t n : neighbours_[v])
      if (alive_[n]) --degree_[n];
  }

 private:
  const MedialAxis& axis_;
  std::vector<std::vector<std::size_t>> neighbours_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::size_t> degree_;
};

// A walk from a vertex of degree != 2 along degree-2 vertices to the next such vertex.
struct Chain {
  std::vector<std::size_t> vertices;  // first and last are the ends (equal for a loop)
  double length = 0.0;
};

Chain walk(const AxisGraph& graph, std::size_t start, std::size_t first_step) {
  Chain chain{{start}, 0.0};
  std::size_t previous = start, current = first_step;
  while (true) {
    chain.length += graph.distance(previous, current);
    chain.vertices.push_back(current);
    if (graph.degree(current) != 2 || current == start) break;
    const std::size_t next = graph.next_along(current, previous);
    previous = current;
    current = next;
  }
  return chain;
}

// Removes leaf branches shorter than prune_factor x the clearance of the junction they hang
// from, round after round until none is left. At a junction with at least one other branch
// all its spurs go (a room's corner branches all go, its centre becomes a dead end); a
// junction made only of spurs keeps its two longest.
std::size_t prune_spurs(AxisGraph& graph, double prune_factor) {
  std::size_t pruned = 0;
  while (true) {
    std::map<std::size_t, std::vector<Chain>> spurs_at;  // junction -> its spurs
    for (std::size_t v = 0; v < graph.size(); ++v) {
      if (!graph.alive(v) || graph.degree(v) != 1) continue;
      std::size_t step = v;
      graph.for_alive_neighbours(v, [&](std::size_t n) { step = n; });
      Chain chain = walk(graph, v, step);
      const std::size_t junction = chain.vertices.back();
      if (graph.degree(junction) >= 3 && chain.length < prune_factor * graph.clearance(junction))
        spurs_at[junction].push_back(std::move(chain));
    }
    std::size_t removed_now = 0;
    for (auto& [junction, spurs] : spurs_at) {
      std::sort(spurs.begin(), spurs.end(), [](const Chain& a, const Chain& b) { return a.length < b.length; });
      const std::size_t others = graph.degree(junction) - spurs.size();
      const std::size_t removable = others >= 1 ? spurs.size() : spurs.size() - 2;
      for (std::size_t k = 0; k < removable; ++k) {
        for (std::size_t i = 0; i + 1 < spurs[k].vertices.size(); ++i) graph.remove(spurs[k].vertices[i]);
        ++removed_now;
      }
    }
    pruned += removed_now;
    if (removed_now == 0) return pruned;
  }
}

// Every chain between vertices of degree != 2, each once, plus the pure cycles.
std::vector<Chain> all_chains(const AxisGraph& graph) {
  std::vector<Chain> chains;
  std::vector<std::uint8_t> used(graph.size(), 0);  // inner (degree-2) vertices already walked
  std::set<std::pair<std::size_t, std::size_t>> direct;  // key-to-key single edges
  for (std::size_t v = 0; v < graph.size(); ++v) {
    if (!graph.alive(v) || graph.degree(v) == 2 || graph.degree(v) == 0) continue;
    graph.for_alive_neighbours(v, [&](std::size_t n) {
      if (graph.degree(n) == 2) {
        if (used[n]) return;
      } else if (!direct.insert(std::minmax(v, n)).second) {
        return;
      }
      Chain chain = walk(graph, v, n);
      for (std::size_t i = 1; i + 1 < chain.vertices.size(); ++i) used[chain.vertices[i]] = 1;
      chains.push_back(std::move(chain));
    });
  }
  for (std::size_t v = 0; v < graph.size(); ++v) {
    if (!graph.alive(v) || graph.degree(v) != 2 || used[v]) continue;
    used[v] = 1;
    Chain chain = walk(graph, v, graph.next_along(v, v));
    for (std::size_t u : chain.vertices) used[u] = 1;
    chains.push_back(std::move(chain));
  }
  return chains;
}

// Length-weighted median of the clearance along points[first..last] (edge midpoints).
double median_clearance(const std::vector<Vec2>& points, const std::vector<double>& clearance, std::size_t first,
                        std::size_t last) {
  std::vector<std::pair<double, double>> weighted;  // clearance, length
  double total = 0.0;
  for (std::size_t i = first; i < last; ++i) {
    const double length = (points[i + 1] - points[i]).norm();
    weighted.emplace_back(0.5 * (clearance[i] + clearance[i + 1]), length);
    total += length;
  }
  std::sort(weighted.begin(), weighted.end());
  double sum = 0.0;
  for (const auto& [value, length] : weighted) {
    sum += length;
    if (sum >= 0.5 * total) return value;
  }
  return weighted.empty() ? clearance[first] : weighted.back().first;
}

// The given percentile of the clearance sampled every `step` metres along the straight piece
// a-b (both ends included): what the band around the line itself has room for.
double line_clearance_percentile(const Vec2& a, const Vec2& b, double step, double percentile,
                                 const ClearanceAt& line_clearance) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  std::vector<double> samples;
  samples.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) samples.push_back(line_clearance(a + (b - a) * (double(k) / steps)));
  const auto nth = samples.begin() + static_cast<std::ptrdiff_t>(std::floor(percentile * (samples.size() - 1)));
  std::nth_element(samples.begin(), nth, samples.end());
  return *nth;
}

}  // namespace

std::vector<SourceLine> corridor_lines(const MedialAxis& axis, const OccupancyOptions& options,
                                       const SegmentTest& segment_free, const ClearanceAt& line_clearance,
                                       double sample_step_m, CorridorStats& stats) {
  AxisGraph graph(axis);
  stats.spurs_pruned = prune_spurs(graph, options.prune_factor);
  const std::vector<Chain> chains = all_chains(graph);

  // Junction clusters: junctions joined by a chain shorter than the merge factor x the
  // smaller of their clearances are one junction.
  model::DisjointSets clusters(graph.size());
  std::vector<std::uint8_t> internal(chains.size(), 0);
  for (std::size_t k = 0; k < chains.size(); ++k) {
    const std::size_t a = chains[k].vertices.front(), b = chains[k].vertices.back();
    if (a == b || graph.degree(a) < 3 || graph.degree(b) < 3) continue;
    if (chains[k].length < options.junction_merge_factor * std::min(graph.clearance(a), graph.clearance(b))) {
      internal[k] = 1;
      stats.junctions_merged += clusters.unite(a, b);
    }
  }
  // Each cluster is represented by its junction of largest clearance: a true medial-axis
  // point whose clearance disc holds the cluster, so lines from it stay in free space.
  std::vector<std::size_t> representative(graph.size(), graph.size());
  for (std::size_t v = 0; v < graph.size(); ++v)
    if (graph.alive(v) && graph.degree(v) >= 3) {
      std::size_t& best = representative[clusters.find(v)];
      if (best == graph.size() || graph.clearance(v) > graph.clearance(best)) best = v;
    }
  auto end_vertex = [&](std::size_t v) {
    const std::size_t best = graph.degree(v) >= 3 ? representative[clusters.find(v)] : graph.size();
    return best == graph.size() ? v : best;
  };

  const bool capping = line_clearance && options.band_clearance_percentile < 1.0;
  auto line_room = [&](const Vec2& a, const Vec2& b) {
    return line_clearance_percentile(a, b, sample_step_m, options.band_clearance_percentile, line_clearance);
  };
  std::vector<SourceLine> lines;
  for (std::size_t k = 0; k < chains.size(); ++k) {
    const Chain& chain = chains[k];
    if (internal[k]) // inside a junction cluster
      continue;
    std::vector<Vec2> points;
    std::vector<double> clearance;
    for (std::size_t i = 0; i < chain.vertices.size(); ++i) {
      const bool end = i == 0 || i + 1 == chain.vertices.size();
      const std::size_t v = end ? end_vertex(chain.vertices[i]) : chain.vertices[i];
      points.push_back(graph.position(v));
      clearance.push_back(graph.clearance(v));
    }
    // Douglas-Peucker over points[begin..end]; a span is also split where its straight
    // segment would leave free space.
    auto straighten = [&](std::size_t begin, std::size_t end) {
      const std::span<const Vec2> part(points.data() + begin, end - begin + 1);
      std::vector<std::size_t> kept_part =
          model::douglas_peucker(part, options.straighten_tolerance_m, [&](std::size_t first, std::size_t last) {
            return !segment_free(points[begin + first], points[begin + last]);
          });
      for (std::size_t& i : kept_part) i += begin;
      return kept_part;
    };
    // A loop (first == last) is split at its farthest point so that DP sees two open halves.
    std::vector<std::size_t> kept;
    if ((points.front() - points.back()).norm() < 1e-9 && points.size() > 2) {
      std::size_t far = 1;
      for (std::size_t i = 1; i + 1 < points.size(); ++i)
        if ((points[i] - points.front()).norm() > (points[far] - points.front()).norm()) far = i;
      kept = straighten(0, far);
      for (std::size_t i : straighten(far, points.size() - 1))
        if (i > far) kept.push_back(i);
    } else {
      kept = straighten(0, points.size() - 1);
    }
    for (std::size_t p = 0; p + 1 < kept.size(); ++p) {
      const Vec2 a = points[kept[p]], b = points[kept[p + 1]];
      if ((a - b).norm() < 1e-6) continue;
      SourceLine line;
      line.points = {a, b};
      line.id = "skeleton:chain" + std::to_string(k) + "/" + std::to_string(p);
      const double skeleton = median_clearance(points, clearance, kept[p], kept[p + 1]);
      double half_width = skeleton;
      if (capping) {
        const double along_line = line_room(a, b);
        if (along_line < skeleton) {
          half_width = std::max(along_line, options.min_width_m / 2.0);
          ++stats.widths_capped;
        }
      }
      line.width = 2.0 * half_width;
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

}  // namespace routegraph::importers::occupancy_detail
