#include "routegraph/routing/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "routegraph/error.hpp"

namespace routegraph::routing {
namespace {

using model::DirectedIndex;
using model::kNone;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Entry {                   // a way onto the goal corridor: drive `along` metres (cost) on `corridor`
  DirectedIndex corridor = kNone;
  double offset = 0.0;           // polyline metres on `corridor` where the goal is
  double along = 0.0;            // metres of cost from the corridor's start to the goal
};

}  // namespace

Planner::Planner(const model::Graph& graph, const model::Topology& topology, RouteOptions options)
    : graph_(graph), topology_(topology), options_(std::move(options)), index_(topology) {
  if (!std::isfinite(options_.turn_penalty_m_per_deg) || options_.turn_penalty_m_per_deg < 0.0)
    throw ContractError("turn penalty must be a finite number >= 0 (metres per degree)");
  if (!std::isfinite(options_.min_width_m) || options_.min_width_m < 0.0)
    throw ContractError("minimum width must be a finite number >= 0 (metres)");
  const std::size_t directed = topology.corridors().size();
  const std::size_t nodes = topology.node_count();
  levels_.assign(nodes, "");
  std::vector<std::uint8_t> level_set(nodes, 0);
  for (const model::Node& node : graph.nodes) {
    const auto n = topology.find_node(node.id);
    if (!n || level_set[*n]) continue;  // duplicate ids: the first node wins, as in Topology
    level_set[*n] = 1;
    if (node.level) levels_[*n] = *node.level;
  }
  std::vector<std::uint8_t> node_avoided(nodes, 0);
  usable_.assign(directed, 1);
  for (const std::string& id : options_.avoid) {
    if (const auto n = topology.find_node(id)) {
      node_avoided[*n] = 1;
    } else if (graph.find_corridor(id) != nullptr) {
      for (const std::string& directed_id : {id, id + "~"})
        if (const auto d = topology.find_corridor(directed_id)) usable_[*d] = 0;
    } else if (const auto d = topology.find_corridor(id)) {
      usable_[*d] = 0;
    } else {
      throw InputError("--avoid", std::nullopt, id, "no node or corridor has this id");
    }
  }
  vertical_.assign(directed, 0);
  metric_.assign(directed, 1.0);
  polyline_length_.assign(directed, 0.0);
  heuristic_scale_ = 1.0;
  for (DirectedIndex d = 0; d < directed; ++d) {
    const model::DirectedCorridor& c = topology.corridor(d);
    if (c.width && *c.width < options_.min_width_m) usable_[d] = 0;
    if (node_avoided[c.from] || node_avoided[c.to]) usable_[d] = 0;
    // A vertical link: declared (Corridor::vertical), or joining two different levels.
    vertical_[d] = graph.corridors[c.corridor].vertical.has_value() ||
                   (!levels_[c.from].empty() && !levels_[c.to].empty() && levels_[c.from] != levels_[c.to]);
    polyline_length_[d] = model::polyline_length(c.polyline);
    if (polyline_length_[d] > 0.0) {
      metric_[d] = c.length / polyline_length_[d];
      if (usable_[d]) heuristic_scale_ = std::min(heuristic_scale_, metric_[d]);
    }
    if (!std::isfinite(metric_[d]) || !std::isfinite(c.length)) heuristic_scale_ = 0.0;
  }
  for (model::NodeIndex n = 0; n < nodes; ++n) {
    const model::Vec2& p = topology.node_position(n);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) heuristic_scale_ = 0.0;
  }
  if (!(heuristic_scale_ > 0.0) || !options_.use_heuristic) heuristic_scale_ = 0.0;  // Dijkstra
  length_.resize(directed);
  end_.resize(directed);
  to_node_.resize(directed);
  next_offsets_.assign(directed + 1, 0);
  for (DirectedIndex d = 0; d < directed; ++d) {
    length_[d] = topology.corridor(d).length;
    to_node_[d] = topology.corridor(d).to;
    end_[d] = topology.node_position(to_node_[d]);
    for (model::JunctionIndex j : topology.junctions_out_of(d)) {
      const model::Junction& junction = topology.junction(j);
      if (usable_[junction.out]) next_.push_back({junction.out, turn_cost(d, junction.out, junction.angle_deg)});
    }
    next_offsets_[d + 1] = static_cast<std::uint32_t>(next_.size());
  }
  cost_.assign(directed, kInfinity);
  parent_.assign(directed, kNone);
  stamp_.assign(directed, 0);
  closed_.assign(directed, 0);
}

std::optional<model::CorridorPoint> Planner::snap(const model::Vec2& p) const {
  return index_.nearest(p, [this](DirectedIndex d) {
    const DirectedIndex r = topology_.corridor(d).reverse;
    return usable(d) || (r != kNone && usable(r));
  });
}

double Planner::turn_cost(DirectedIndex in, DirectedIndex out, double angle_deg) const {
  if (vertical_[in] || vertical_[out]) return 0.0;
  return options_.turn_penalty_m_per_deg * std::abs(angle_deg);
}

std::optional<Route> Planner::plan(const Place& from, const Place& to) const {
  const std::size_t directed = topology_.corridors().size();
  for (const Place* place : {&from, &to}) {
    if (place->is_node() ? place->node >= topology_.node_count()
                         : place->point.corridor >= directed || !std::isfinite(place->point.offset))
      throw ContractError("route place: unknown node or corridor index, or a non-finite offset");
  }
  if (++generation_ == 0) {  // wrapped: forget every stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  const auto touch = [&](DirectedIndex d) {
    if (stamp_[d] != generation_) {
      stamp_[d] = generation_;
      cost_[d] = kInfinity;
      parent_[d] = kNone;
      closed_[d] = 0;
    }
  };
  const auto clamp_offset = [&](const model::CorridorPoint& p) {
    return std::clamp(p.offset, 0.0, polyline_length_[p.corridor]);
  };

  Route route;
  route.from = from;
  route.to = to;
  // Goal: a node, or the ways onto the goal corridor (both directions where they exist).
  std::vector<Entry> entries;
  model::Vec2 goal;
  if (to.is_node()) {
    goal = topology_.node_position(to.node);
  } else {
    const DirectedIndex g = to.point.corridor;
    const double offset = clamp_offset(to.point);
    goal = topology_.point_at(g, offset);
    if (usable(g)) entries.push_back({g, offset, offset * metric_[g]});
    const DirectedIndex r = topology_.corridor(g).reverse;
    const double back = polyline_length_[g] - offset;
    if (r != kNone && usable(r)) entries.push_back({r, back, back * metric_[r]});
  }
  if (from.is_node() && to.is_node() && from.node == to.node) return route;

  double best = kInfinity;
  DirectedIndex best_last = kNone;                 // last fully driven corridor (kNone: none)
  Entry best_entry;                                // the goal corridor, driven in part (if corridor set)
  std::optional<Step> direct;                      // start and goal on one corridor
  const auto consider_direct = [&](const Step& step, double cost) {
    if (cost < best) {
      best = cost;
      best_last = kNone;
      best_entry = Entry{};
      direct = step;
    }
  };

  using Item = std::pair<double, DirectedIndex>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto heuristic = [&](DirectedIndex d) {
    return heuristic_scale_ == 0.0 ? 0.0 : heuristic_scale_ * (end_[d] - goal).norm();
  };
  const auto push = [&](DirectedIndex d, double cost, DirectedIndex parent) {
    touch(d);
    if (closed_[d] || cost >= cost_[d]) return;
    cost_[d] = cost;
    parent_[d] = parent;
    open.emplace(cost + heuristic(d), d);
  };

  // Starts: every corridor out of a node, or both directions from a corridor point.
  double start_offset[2] = {0.0, 0.0};
  DirectedIndex start_corridor[2] = {kNone, kNone};
  if (from.is_node()) {
    for (DirectedIndex o : topology_.corridors_out_of(from.node)) {
      if (!usable(o)) continue;
      push(o, length_[o], kNone);
      for (const Entry& e : entries)
        if (e.corridor == o) consider_direct(Step{o, 0.0, e.offset, e.along, 0.0}, e.along);
    }
  } else {
    const DirectedIndex c = from.point.corridor;
    const DirectedIndex r = topology_.corridor(c).reverse;
    const double offset = clamp_offset(from.point);
    start_corridor[0] = c;
    start_offset[0] = offset;
    start_corridor[1] = r;
    start_offset[1] = polyline_length_[c] - offset;
    for (int k = 0; k < 2; ++k) {
      const DirectedIndex s = start_corridor[k];
      if (s == kNone || !usable(s)) continue;
      const double turn = k == 0 ? 0.0 : turn_cost(c, s, 180.0);
      push(s, turn + (polyline_length_[s] - start_offset[k]) * metric_[s], kNone);
      for (const Entry& e : entries)
        if (e.corridor == s && e.offset >= start_offset[k])
          consider_direct(Step{s, start_offset[k], e.offset, (e.offset - start_offset[k]) * metric_[s], k ? 180.0 : 0.0},
                          turn + (e.offset - start_offset[k]) * metric_[s]);
    }
  }

  while (!open.empty()) {
    const auto [f, d] = open.top();
    open.pop();
    if (closed_[d]) continue;
    if (f >= best) break;
    closed_[d] = 1;
    ++route.settled;
    const double here = cost_[d];
    if (to.is_node() && to_node_[d] == to.node) {
      if (here < best) {
        best = here;
        best_last = d;
        best_entry = Entry{};
        direct.reset();
      }
      continue;
    }
    for (std::uint32_t k = next_offsets_[d]; k < next_offsets_[d + 1]; ++k) {
      const DirectedIndex o = next_[k].corridor;
      const double base = here + next_[k].turn;
      for (const Entry& e : entries)
        if (e.corridor == o && base + e.along < best) {
          best = base + e.along;
          best_last = d;
          best_entry = e;
          direct.reset();
        }
      push(o, base + length_[o], d);
    }
  }
  if (best == kInfinity) return std::nullopt;

  // Walk back from the last full corridor, then add the start's and the goal's partial ones.
  const auto angle_between = [&](DirectedIndex in, DirectedIndex out) {
    for (model::JunctionIndex j : topology_.junctions_out_of(in))
      if (topology_.junction(j).out == out) return topology_.junction(j).angle_deg;
    return 0.0;
  };
  if (direct) {
    route.steps.push_back(*direct);
  } else {
    std::vector<DirectedIndex> chain;
    for (DirectedIndex d = best_last; d != kNone; d = parent_[d]) chain.push_back(d);
    std::reverse(chain.begin(), chain.end());
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const DirectedIndex d = chain[i];
      Step step{d, 0.0, polyline_length_[d], topology_.corridor(d).length, 0.0};
      if (i > 0) step.turn_deg = angle_between(chain[i - 1], d);
      else if (!from.is_node()) {
        const int k = d == start_corridor[0] ? 0 : 1;
        step.from_offset = start_offset[k];
        step.length_m = (polyline_length_[d] - start_offset[k]) * metric_[d];
        step.turn_deg = k == 0 ? 0.0 : 180.0;
      }
      route.steps.push_back(step);
    }
    if (best_entry.corridor != kNone) {
      const DirectedIndex e = best_entry.corridor;
      route.steps.push_back(
          Step{e, 0.0, best_entry.offset, best_entry.along, chain.empty() ? 0.0 : angle_between(chain.back(), e)});
    }
  }
  route.cost = best;
  for (const Step& step : route.steps) route.length_m += step.length_m;
  return route;
}

}  // namespace routegraph::routing
