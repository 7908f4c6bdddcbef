// import_trajectory: legs (legs.cpp) -> planar graph (planar_builder.cpp, cleanup.cpp) ->
// route graph -> keep_largest_component (importers/polylines stages.hpp) -> bend geometry,
// widths and provenance (here).
#include "routegraph/importers/trajectory/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "legs.hpp"
#include "planar_builder.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/polylines/stages.hpp"

namespace routegraph::importers {
namespace {

using detail::PathPoint;
using detail::PlanarGraph;
using detail::Vec2;

void check_options(const TrajectoryOptions& o) {
  auto positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0.0))
      throw ContractError(std::string("TrajectoryOptions::") + name + " must be finite and > 0");
  };
  positive(o.step_m, "step_m");
  positive(o.simplify_tolerance_m, "simplify_tolerance_m");
  positive(o.max_leg_deviation_m, "max_leg_deviation_m");
  positive(merge_radius(o), "merge_radius_m");
  positive(o.min_length_m, "min_length_m");
  positive(o.default_width_m, "default_width_m");
  positive(o.max_side_sum_m, "max_side_sum_m");
  if (!(o.min_corner_deg > 0.0 && o.min_corner_deg < 180.0))
    throw ContractError("TrajectoryOptions::min_corner_deg must be in (0, 180)");
  if (!(o.max_parallel_deg > 0.0 && o.max_parallel_deg < 90.0))
    throw ContractError("TrajectoryOptions::max_parallel_deg must be in (0, 90)");
}

// The cleaned planar graph as a route graph of straight corridors: node k is planar node k's
// position under the id "<k>" (planar numbers, for the renumbering at the end), corridors
// "<a>-<b>"; nodes without corridors are left out.
model::Graph straight_graph(const PlanarGraph& planar) {
  model::Graph graph;
  std::vector<char> used(planar.nodes().size(), 0);
  for (const auto& c : planar.corridors())
    if (c.alive) used[c.a] = used[c.b] = 1;
  for (std::size_t n = 0; n < planar.nodes().size(); ++n)
    if (used[n]) graph.nodes.push_back({std::to_string(n), std::nullopt, planar.position(n), std::nullopt});
  for (const auto& c : planar.corridors())
    if (c.alive) graph.corridors.push_back({std::to_string(c.a) + "-" + std::to_string(c.b), std::to_string(c.a), std::to_string(c.b)});
  return graph;
}

// A final corridor: a chain of nodes (indices into the straight graph), the ends are
// route-graph nodes, the inner ones gentle bends (geometry).
struct Chain {
  std::vector<std::size_t> nodes;
  bool alive = true;
};

// Degree-2 nodes bending by less than min_corner_deg become geometry of one corridor, unless
// that would join a node to itself or duplicate a corridor. The turn is the local one, at the
// node between its neighbours along the chains (not the chord's, as importers::straighten).
std::vector<Chain> chains_with_bends(const model::Graph& graph, double min_corner_deg) {
  std::map<std::string, std::size_t> index;
  for (std::size_t n = 0; n < graph.nodes.size(); ++n) index[graph.nodes[n].id] = n;
  const auto position = [&](std::size_t n) { return graph.nodes[n].position; };
  std::vector<Chain> chains;
  std::map<std::size_t, std::vector<std::size_t>> at;  // node -> chains ending there
  for (const model::Corridor& c : graph.corridors) {
    const std::size_t a = index.at(c.from), b = index.at(c.to);
    chains.push_back({{a, b}, true});
    at[a].push_back(chains.size() - 1);
    at[b].push_back(chains.size() - 1);
  }
  auto joined = [&](std::size_t u, std::size_t v) {
    for (std::size_t k : at[u]) {
      const auto& n = chains[k].nodes;
      if (chains[k].alive && ((n.front() == u && n.back() == v) || (n.front() == v && n.back() == u))) return true;
    }
    return false;
  };
  for (auto& [node, ends] : at) {
    std::erase_if(ends, [&](std::size_t k) { return !chains[k].alive; });
    if (ends.size() != 2 || ends[0] == ends[1]) continue;
    std::vector<std::size_t> in = chains[ends[0]].nodes, out = chains[ends[1]].nodes;
    if (in.back() != node) std::reverse(in.begin(), in.end());
    if (out.front() != node) std::reverse(out.begin(), out.end());
    const Vec2 here = position(node);
    const double turn = model::turn_deg(here - position(in[in.size() - 2]), position(out[1]) - here);
    if (turn >= min_corner_deg || in.front() == out.back() || joined(in.front(), out.back())) continue;
    in.insert(in.end(), out.begin() + 1, out.end());
    for (std::size_t k : ends) chains[k].alive = false;
    chains.push_back({std::move(in), true});
    const std::size_t merged = chains.size() - 1;
    for (std::size_t end : {chains[merged].nodes.front(), chains[merged].nodes.back()}) at[end].push_back(merged);
    ends.clear();
  }
  std::erase_if(chains, [](const Chain& c) { return !c.alive; });
  return chains;
}

// Rounds to `per_unit` steps per metre (1000: millimetres); integer / per_unit is the double
// nearest to the decimal, so files show "12.026", not "12.026000000000002".
double round_to(double value, double per_unit) { return std::round(value * per_unit) / per_unit; }

// Where along a polyline a point lies: the nearest segment's distance, the arc offset and the
// segment's direction.
struct Placement {
  double distance = 0.0, offset = 0.0;
  Vec2 direction{1.0, 0.0};
};
Placement place(const Vec2& p, const std::vector<Vec2>& line) {
  const model::PolylinePoint at = model::nearest_on_polyline(p, line);
  if (at.segment + 1 >= line.size()) return {at.distance, at.offset, {1.0, 0.0}};
  const Vec2 d = line[at.segment + 1] - line[at.segment];
  return {at.distance, at.offset, d / std::max(d.norm(), 1e-12)};
}

std::string file_name_of(const std::string& source) {
  const std::string name = std::filesystem::path(source).filename().string();
  return name.empty() ? source : name;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Widths and provenance: every resampled pose is given to the nearest parallel corridor
// within the radius; runs of poses along one corridor are its provenance.
void attach_samples(model::Graph& graph, const std::vector<PathPoint>& path, const drives::Drive& drive,
                    const TrajectoryOptions& options, const std::string& label, std::size_t& measured) {
  std::vector<std::vector<Vec2>> lines;
  for (const model::Corridor& c : graph.corridors) lines.push_back(model::corridor_polyline(graph, c));
  const double min_cos = std::cos(model::deg_to_rad(options.max_parallel_deg));
  std::vector<std::vector<double>> widths(lines.size());
  struct Run {
    std::size_t corridor, first, last;
  };
  std::vector<Run> runs;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Vec2 motion = path[std::min(i + 1, path.size() - 1)].position - path[i == 0 ? 0 : i - 1].position;
    if (motion.norm() <= 0.0) continue;
    std::optional<std::size_t> best;
    Placement best_place;
    for (std::size_t c = 0; c < lines.size(); ++c) {
      const Placement at = place(path[i].position, lines[c]);
      if (at.distance >= merge_radius(options) || std::abs(at.direction.dot(motion.normalized())) < min_cos) continue;
      if (!best || at.distance < best_place.distance) best = c, best_place = at;
    }
    if (!best) continue;
    const std::size_t sample = path[i].sample;
    if (!runs.empty() && runs.back().corridor == *best) {
      runs.back().last = sample;
    } else {
      runs.push_back({*best, sample, sample});
    }
    const double length = model::polyline_length(lines[*best]);
    const double margin = std::min(merge_radius(options), 0.25 * length);
    const drives::Sample& s = drive.samples[sample];
    if (s.left && s.right && best_place.offset > margin && best_place.offset < length - margin) {
      const double sum = *s.left + *s.right;
      if (sum <= options.max_side_sum_m) widths[*best].push_back(sum);
    }
  }
  for (const Run& run : runs)
    graph.corridors[run.corridor].provenance.push_back(label + ":samples:" + std::to_string(run.first) + "-" +
                                                       std::to_string(run.last));
  measured = 0;
  for (std::size_t c = 0; c < graph.corridors.size(); ++c) {
    graph.corridors[c].width = widths[c].empty() ? options.default_width_m : round_to(median(widths[c]), 100);
    measured += !widths[c].empty();
  }
}

}  // namespace

double merge_radius(const TrajectoryOptions& options) {
  if (options.merge_radius_m) return *options.merge_radius_m;
  return options.corners == TrajectoryCorners::generalizer ? 1.5 : 2.5;
}

TrajectoryImport import_trajectory(const drives::Drive& truth, const TrajectoryOptions& options) {
  check_options(options);
  const std::vector<PathPoint> path = detail::resample(truth, options.step_m);
  const std::vector<detail::Leg> legs = options.corners == TrajectoryCorners::generalizer
                                            ? detail::generalized_legs(truth, path, options)
                                            : detail::straight_legs(path, options);

  PlanarGraph planar(merge_radius(options));
  if (options.corners == TrajectoryCorners::generalizer) {
    std::vector<Vec2> corners;
    for (const detail::Leg& leg : legs) corners.push_back(path[leg.first].position);
    if (!legs.empty()) corners.push_back(path[legs.back().last].position);
    planar = detail::graph_of_corners(corners, merge_radius(options));
  } else {
    for (const detail::Leg& leg : legs) planar.add_leg(path[leg.first].position, path[leg.last].position);
  }
  // Generalizer corners keep the legs as driven: a node where two legs cross, or where a leg
  // passes a corner, or a contracted short leg would be a junction at which the robot never
  // turned (and detects no corner), which the localizer then has to consider everywhere.
  detail::CleanUpPasses passes;
  passes.min_length = options.min_length_m;
  passes.route_through_nodes = passes.node_every_crossing = passes.contract_short_corridors =
      options.corners == TrajectoryCorners::simplify;
  detail::clean_up(planar, passes);
  // The route-graph stages (importers/polylines stages.hpp), then the bends into geometry.
  const model::Graph straight = straight_graph(planar);
  const model::Graph largest = keep_largest_component(straight);
  const std::size_t dropped = straight.nodes.size() - largest.nodes.size();
  const std::vector<Chain> chains = chains_with_bends(largest, options.min_corner_deg);
  if (chains.empty())
    throw InputError(truth.source, "the drive does not move far enough for a corridor of " +
                                       std::to_string(options.min_length_m) + " m");

  TrajectoryImport result;
  model::Graph& graph = result.graph;
  graph.name = options.graph_name.empty() ? file_name_of(truth.source) : options.graph_name;
  std::map<std::size_t, std::string> ids;  // node of `largest` -> id, in creation (first visit) order
  for (const Chain& chain : chains) ids[chain.nodes.front()], ids[chain.nodes.back()];
  const auto rounded = [&](std::size_t n) {
    const Vec2 p = largest.nodes[n].position;
    return Vec2(round_to(p.x(), 1000), round_to(p.y(), 1000));
  };
  for (auto& [node, id] : ids) {
    id = "n" + std::to_string(graph.nodes.size() + 1);
    graph.nodes.push_back({id, std::nullopt, rounded(node), std::nullopt});
  }
  for (Chain chain : chains) {
    if (chain.nodes.front() > chain.nodes.back()) std::reverse(chain.nodes.begin(), chain.nodes.end());
    model::Corridor corridor;
    corridor.from = ids[chain.nodes.front()];
    corridor.to = ids[chain.nodes.back()];
    corridor.id = corridor.from + "-" + corridor.to;
    if (chain.nodes.size() > 2)
      for (std::size_t n : chain.nodes) corridor.geometry.push_back(rounded(n));
    graph.corridors.push_back(std::move(corridor));
  }
  std::sort(graph.corridors.begin(), graph.corridors.end(), [](const model::Corridor& x, const model::Corridor& y) {
    const auto number = [](const std::string& id) { return std::stoul(id.substr(1)); };
    return std::pair(number(x.from), number(x.to)) < std::pair(number(y.from), number(y.to));
  });

  std::size_t measured = 0;
  const std::string label = options.source_label.empty() ? file_name_of(truth.source) : options.source_label;
  attach_samples(graph, path, truth, options, label, measured);

  TrajectoryReport& report = result.report;
  report.samples = truth.samples.size();
  report.resampled = path.size();
  report.legs = legs.size();
  report.corners = legs.empty() ? 0 : legs.size() - 1;
  report.nodes = graph.nodes.size();
  report.corridors = graph.corridors.size();
  report.dropped_nodes = dropped;
  report.measured_widths = measured;
  report.total_length_m = model::total_length(graph);
  return result;
}

}  // namespace routegraph::importers
