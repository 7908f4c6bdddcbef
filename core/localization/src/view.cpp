#include "routegraph/localization/view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "routegraph/corners/generalizer.hpp"
#include "routegraph/model/disjoint_sets.hpp"
#include "routegraph/model/planar.hpp"
#include "routegraph/model/simplify.hpp"

namespace routegraph::localization {
namespace {

using model::DirectedIndex;
using model::kNone;
using model::NodeIndex;
using model::Vec2;

// A physical corridor of the view under construction: its polyline runs a -> b; `forward`
// lists the original directed corridors driven a -> b in order, `backward` those driven b -> a
// (empty for one-way corridors).
struct Edge {
  NodeIndex a = 0, b = 0;
  std::vector<Vec2> line;
  std::vector<DirectedIndex> forward, backward;
  std::optional<double> width;
  double measured = 0.0;         // metres, sum of the originals' lengths
  bool has_measured = false;     // some original carries a measured length
  bool alive = true;
  bool oneway() const { return backward.empty(); }
  double length() const;
  void reverse() {
    std::swap(a, b);
    std::reverse(line.begin(), line.end());
    std::swap(forward, backward);
  }
};

double polyline_length(const std::vector<Vec2>& line) {
  double sum = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) sum += (line[i] - line[i - 1]).norm();
  return sum;
}

double Edge::length() const { return polyline_length(line); }

// The point `distance` metres along `line` from its start (its end if shorter).
Vec2 along(const std::vector<Vec2>& line, double distance) {
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double step = (line[i] - line[i - 1]).norm();
    if (step >= distance && step > 0.0) return line[i - 1] + (distance / step) * (line[i] - line[i - 1]);
    distance -= step;
  }
  return line.back();
}

class Builder {
 public:
  Builder(const model::Topology& original, const ViewOptions& options) : original_(original), options_(options) {
    positions_.resize(original.node_count());
    for (NodeIndex n = 0; n < original.node_count(); ++n) positions_[n] = original.node_position(n);
    for (DirectedIndex d = 0; d < original.corridors().size(); ++d) {
      const model::DirectedCorridor& c = original.corridor(d);
      if (!c.forward) continue;
      Edge e{c.from, c.to, c.polyline, {d}, {}, c.width, c.length, false, true};
      if (c.reverse != kNone) e.backward.push_back(c.reverse);
      e.has_measured = std::abs(c.length - polyline_length(c.polyline)) > 1e-6;
      edges_.push_back(std::move(e));
    }
  }

  bool build() {
    prune_spurs();
    drop_bubbles();
    merge_straight();
    contract_knots();
    drop_bubbles();
    merge_straight();
    prune_spurs();
    merge_straight();
    simplify();
    if (options_.split_bends) split_bends();
    return changed_;
  }

  model::Graph graph() const {
    model::Graph g;
    g.name = "localization view";
    std::vector<bool> used(positions_.size(), false);
    for (const Edge& e : edges_)
      if (e.alive) used[e.a] = used[e.b] = true;
    for (NodeIndex n = 0; n < positions_.size(); ++n)
      if (used[n]) g.nodes.push_back(model::Node{"n" + std::to_string(n), std::nullopt, positions_[n], std::nullopt});
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      const Edge& e = edges_[k];
      if (!e.alive) continue;
      model::Corridor c;
      c.id = "v" + std::to_string(k);
      c.from = "n" + std::to_string(e.a);
      c.to = "n" + std::to_string(e.b);
      c.oneway = e.oneway();
      c.width = e.width;
      c.geometry = e.line;
      if (e.has_measured) c.measured_length = e.measured;
      g.corridors.push_back(std::move(c));
    }
    return g;
  }

  // Per graph corridor (in graph() order), the edge it came from.
  std::vector<const Edge*> alive_edges() const {
    std::vector<const Edge*> out;
    for (const Edge& e : edges_)
      if (e.alive) out.push_back(&e);
    return out;
  }

 private:
  std::vector<std::vector<std::size_t>> incidence() const {
    std::vector<std::vector<std::size_t>> at(positions_.size());
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      if (!edges_[k].alive) continue;
      at[edges_[k].a].push_back(k);
      at[edges_[k].b].push_back(k);
    }
    return at;
  }

  void kill(std::size_t k) {
    edges_[k].alive = false;
    changed_ = true;
  }

  void prune_spurs() {
    for (bool again = true; again;) {
      again = false;
      auto at = incidence();
      const auto degree = [&](NodeIndex n) {
        return std::count_if(at[n].begin(), at[n].end(), [&](std::size_t k) { return edges_[k].alive; });
      };
      for (std::size_t k = 0; k < edges_.size(); ++k) {
        Edge& e = edges_[k];
        if (!e.alive || e.a == e.b || e.length() >= options_.spur_max_m) continue;
        const auto da = degree(e.a), db = degree(e.b);
        if ((da == 1 && db >= 3) || (db == 1 && da >= 3)) {
          kill(k);
          again = true;
        }
      }
    }
  }

  // Parallel corridors between the same two nodes (and loops back to one node), all of them
  // short: a bubble around a pillar or a table. The shortest stays.
  void drop_bubbles() {
    constexpr double kBubbleMaxM = 10.0;
    auto at = incidence();
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      Edge& e = edges_[k];
      if (!e.alive) continue;
      if (e.a == e.b) {
        if (e.length() < kBubbleMaxM) kill(k);
        continue;
      }
      for (std::size_t other : at[e.a]) {
        if (other == k || !edges_[other].alive) continue;
        Edge& f = edges_[other];
        const bool same_way = f.a == e.a && f.b == e.b, opposite = f.a == e.b && f.b == e.a;
        if (f.oneway() != e.oneway() || !(same_way || (opposite && !e.oneway()))) continue;
        if (std::max(e.length(), f.length()) >= kBubbleMaxM) continue;
        kill(e.length() <= f.length() ? other : k);
        if (!e.alive) break;
      }
    }
  }

  double heading_from(const std::vector<Vec2>& line, bool at_start) const {
    const double reach = std::min(options_.heading_chord_m, polyline_length(line));
    if (at_start) {
      const Vec2 d = along(line, reach) - line.front();
      return std::atan2(d.y(), d.x());
    }
    std::vector<Vec2> back(line.rbegin(), line.rend());
    const Vec2 d = line.back() - along(back, reach);
    return std::atan2(d.y(), d.x());
  }

  void merge_straight() {
    for (bool again = true; again;) {
      again = false;
      auto at = incidence();
      for (NodeIndex n = 0; n < at.size(); ++n) {
        std::vector<std::size_t> live;
        for (std::size_t k : at[n])
          if (edges_[k].alive) live.push_back(k);
        if (live.size() != 2 || live[0] == live[1]) continue;
        if (edges_[live[0]].a == edges_[live[0]].b || edges_[live[1]].a == edges_[live[1]].b) continue;
        if (edges_[live[0]].oneway() != edges_[live[1]].oneway()) continue;
        // Orient the pair as first -> n -> second; one-way corridors must then both run that
        // way (reversing a one-way edge empties its `forward`), else try the pair swapped.
        const auto oriented = [&](std::size_t into, std::size_t out_of) {
          std::pair<Edge, Edge> pair{edges_[into], edges_[out_of]};
          if (pair.first.b != n) pair.first.reverse();
          if (pair.second.a != n) pair.second.reverse();
          return pair;
        };
        auto [first, second] = oriented(live[0], live[1]);
        if (first.forward.empty() || second.forward.empty()) std::tie(first, second) = oriented(live[1], live[0]);
        if (first.forward.empty() || second.forward.empty()) continue;
        if (first.a == second.b) continue;  // would close a loop onto one node
        const double turn = model::wrap_angle(heading_from(second.line, true) - heading_from(first.line, false));
        if (model::rad_to_deg(std::abs(turn)) >= options_.straight_max_deg) continue;
        Edge merged = first;
        merged.b = second.b;
        merged.line.insert(merged.line.end(), second.line.begin() + 1, second.line.end());
        merged.forward.insert(merged.forward.end(), second.forward.begin(), second.forward.end());
        merged.backward.insert(merged.backward.begin(), second.backward.begin(), second.backward.end());
        merged.measured += second.measured;
        merged.has_measured = first.has_measured || second.has_measured;
        if (first.width && second.width) merged.width = std::min(*first.width, *second.width);
        else merged.width = first.width ? first.width : second.width;
        kill(live[0]);
        kill(live[1]);
        // Incidence kept up to date in place (dead entries are skipped): rebuilding it per
        // merge would be quadratic on large imported graphs full of degree-2 nodes.
        const std::size_t index = edges_.size();
        at[merged.a].push_back(index);
        at[merged.b].push_back(index);
        edges_.push_back(std::move(merged));
        again = true;
      }
    }
  }

  void contract_knots() {
    const std::size_t n = positions_.size();
    model::DisjointSets sets(n);
    std::vector<Vec2> low(positions_), high(positions_);  // per root: bounding box
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      const Edge& e = edges_[k];
      if (!e.alive || e.a == e.b || e.length() >= options_.knot_max_m) continue;
      const std::size_t ra = sets.find(e.a), rb = sets.find(e.b);
      if (ra == rb) continue;
      const Vec2 lo = low[ra].cwiseMin(low[rb]), hi = high[ra].cwiseMax(high[rb]);
      if ((hi - lo).norm() > options_.knot_extent_m) continue;
      sets.unite(ra, rb);
      const std::size_t root = sets.find(ra);
      low[root] = lo;
      high[root] = hi;
    }
    std::vector<Vec2> sum(n, Vec2(0.0, 0.0));
    std::vector<int> count(n, 0);
    for (NodeIndex v = 0; v < n; ++v) {
      sum[sets.find(v)] += positions_[v];
      ++count[sets.find(v)];
    }
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      Edge& e = edges_[k];
      if (!e.alive) continue;
      const auto ra = static_cast<NodeIndex>(sets.find(e.a)), rb = static_cast<NodeIndex>(sets.find(e.b));
      if (ra == rb && count[ra] > 1) {
        kill(k);  // inside the knot
        continue;
      }
      if (count[ra] > 1) {
        e.line.insert(e.line.begin(), sum[ra] / count[ra]);
        changed_ = true;
      }
      if (count[rb] > 1) {
        e.line.push_back(sum[rb] / count[rb]);
        changed_ = true;
      }
      e.a = ra;
      e.b = rb;
    }
    for (NodeIndex v = 0; v < n; ++v)
      if (sets.find(v) == v && count[v] > 1) positions_[v] = sum[v] / count[v];
  }

  // Douglas-Peucker to simplify_m, then no inner vertex closer than end_segment_min_m to
  // either end: a junction's angle is taken between first and last segments, which are then
  // long enough to point where the corridor goes (a knot's centre or a skeleton's last
  // centimetres otherwise decide it).
  void simplify() {
    for (Edge& e : edges_) {
      if (!e.alive || e.line.size() <= 2) continue;
      const auto keep = model::douglas_peucker(e.line, options_.simplify_m);
      std::vector<Vec2> line;
      const Vec2 first = e.line.front(), last = e.line.back();
      for (std::size_t k = 0; k < keep.size(); ++k) {
        const Vec2& p = e.line[keep[k]];
        const bool inner = k > 0 && k + 1 < keep.size();
        if (inner && ((p - first).norm() < options_.end_segment_min_m || (p - last).norm() < options_.end_segment_min_m))
          continue;
        line.push_back(p);
      }
      if (line.size() == e.line.size()) continue;
      e.line = std::move(line);
      changed_ = true;
    }
  }

  // A corridor that bends gradually (a curved path, a skeleton following a rounded corner) has
  // no node where the robot sees its corner. Drive it with the route generalizer (centre line,
  // side readings from its width) and split it where the generalizer finds corners, so the
  // view has a junction with that turn where the robot will report one.
  void split_bends() {
    constexpr double kStepM = 0.1;
    const std::size_t count = edges_.size();
    for (std::size_t k = 0; k < count; ++k) {
      if (!edges_[k].alive || edges_[k].line.size() <= 2) continue;
      const Edge e = edges_[k];
      std::vector<drives::Sample> samples;
      const double half = e.width.value_or(2.0) / 2.0;
      double t = 0.0;
      for (std::size_t i = 1; i < e.line.size(); ++i) {
        const Vec2 d = e.line[i] - e.line[i - 1];
        const double length = d.norm();
        const double heading = std::atan2(d.y(), d.x());
        for (double u = 0.0; u < length; u += kStepM, t += 0.1)
          samples.push_back({t, e.line[i - 1].x() + u / length * d.x(), e.line[i - 1].y() + u / length * d.y(), heading, half, half});
      }
      samples.push_back({t, e.line.back().x(), e.line.back().y(), 0.0, half, half});
      std::vector<double> cuts;  // offsets along the line
      for (const Corner& c : generalize(samples)) {
        if (c.first) continue;
        const double offset = c.odometer_m;
        if (offset > options_.end_segment_min_m && offset < e.length() - options_.end_segment_min_m &&
            (cuts.empty() || offset - cuts.back() > options_.end_segment_min_m))
          cuts.push_back(offset);
      }
      if (cuts.empty()) continue;
      kill(k);
      std::vector<Vec2> rest = e.line;
      NodeIndex from = e.a;
      double done = 0.0;
      for (double cut : cuts) {
        auto [head, tail] = split_at(rest, cut - done);
        done = cut;
        const auto node = static_cast<NodeIndex>(positions_.size());
        positions_.push_back(head.back());
        Edge piece = e;
        piece.a = from;
        piece.b = node;
        piece.line = std::move(head);
        piece.has_measured = false;
        edges_.push_back(std::move(piece));
        rest = std::move(tail);
        from = node;
      }
      Edge last = e;
      last.a = from;
      last.line = std::move(rest);
      last.has_measured = false;
      edges_.push_back(std::move(last));
    }
  }

  // The polyline cut `offset` metres along it: the part before (ending at the cut point) and
  // the part after (starting there).
  static std::pair<std::vector<Vec2>, std::vector<Vec2>> split_at(const std::vector<Vec2>& line, double offset) {
    std::vector<Vec2> head{line.front()}, tail;
    for (std::size_t i = 1; i < line.size(); ++i) {
      const double step = (line[i] - line[i - 1]).norm();
      if (tail.empty() && step >= offset && step > 0.0) {
        const Vec2 cut = line[i - 1] + (offset / step) * (line[i] - line[i - 1]);
        head.push_back(cut);
        tail.push_back(cut);
      }
      if (tail.empty()) {
        head.push_back(line[i]);
        offset -= step;
      } else if ((line[i] - tail.back()).norm() > 1e-9) {
        tail.push_back(line[i]);
      }
    }
    if (tail.empty()) tail.push_back(line.back());
    if (tail.size() == 1) tail.push_back(line.back());
    return {head, tail};
  }

  const model::Topology& original_;
  const ViewOptions& options_;
  std::vector<Vec2> positions_;
  std::vector<Edge> edges_;
  bool changed_ = false;
};


}  // namespace

LocalizationView::LocalizationView(const model::Topology& original, const ViewOptions& options) : original_(original) {
  if (!options.enabled) return;
  Builder builder(original, options);
  if (!builder.build()) return;
  view_graph_ = builder.graph();
  const auto edges = builder.alive_edges();
  view_topology_ = std::make_unique<model::Topology>(view_graph_);
  if (view_topology_->junction_count() == 0) {  // nothing left to localize on: keep the original
    view_topology_.reset();
    view_graph_ = {};
    return;
  }
  identity_ = false;
  members_.resize(view_topology_->corridors().size());
  for (DirectedIndex d = 0; d < view_topology_->corridors().size(); ++d) {
    const model::DirectedCorridor& c = view_topology_->corridor(d);
    members_[d] = c.forward ? edges[c.corridor]->forward : edges[c.corridor]->backward;
  }
}

OriginalPoint LocalizationView::to_original(DirectedIndex c, double offset, const Vec2& position) const {
  if (identity_) return {c, offset};
  OriginalPoint best;
  double nearest = std::numeric_limits<double>::infinity();
  for (DirectedIndex m : members_.at(c)) {
    const model::PolylinePoint at = model::nearest_on_polyline(position, original_.corridor(m).polyline);
    if (at.distance < nearest) nearest = at.distance, best = {m, at.offset};
  }
  if (best.corridor == kNone) {  // cannot happen for a view built here; keep the contract
    const auto q = original_.nearest_corridor(position);
    if (q) best = {q->corridor, q->offset};
  }
  return best;
}

}  // namespace routegraph::localization
