// Per-corridor checks: lengths, widths, geometry ends, loops and duplicates.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "checks.hpp"

namespace routegraph::validation::checks {
namespace {

std::string metres(double value) { return format_number(value) + " m"; }

// Warns when a valid value lies outside [low, high].
void report_outside(const CheckContext& context, const model::Corridor& corridor, const char* what, double value,
                    double low, double high) {
  if (!positive_finite(value) || (value >= low && value <= high)) return;
  context.report(Severity::warning, corridor.id,
                 std::string(what) + " " + metres(value) + " is outside the plausible range [" + format_number(low) +
                     ", " + format_number(high) + "] m");
}

}  // namespace

void length_invalid(const CheckContext& context) {
  for (const model::Corridor& corridor : context.graph.corridors) {
    if (corridor.measured_length && !positive_finite(*corridor.measured_length))
      context.report(Severity::error, corridor.id,
                     "measured length " + metres(*corridor.measured_length) + " is not a positive finite length");
    const auto geometric = geometric_length(context, corridor);
    // A lift is a point in the plan: a vertical link's length is its measured length.
    if (corridor.vertical && corridor.measured_length && geometric && *geometric == 0.0) continue;
    if (geometric && !positive_finite(*geometric))
      context.report(Severity::error, corridor.id,
                     "geometric length " + metres(*geometric) + " is not a positive finite length");
  }
}

void length_implausible(const CheckContext& context) {
  const Options& o = context.options;
  for (const model::Corridor& corridor : context.graph.corridors)
    if (const auto length = effective_length(context, corridor))
      report_outside(context, corridor, corridor.measured_length ? "measured length" : "length", *length,
                     o.min_plausible_length_m, o.max_plausible_length_m);
}

void width_invalid(const CheckContext& context) {
  for (const model::Corridor& corridor : context.graph.corridors)
    if (corridor.width && !positive_finite(*corridor.width))
      context.report(Severity::error, corridor.id, "width " + metres(*corridor.width) + " is not a positive finite width");
}

void width_implausible(const CheckContext& context) {
  const Options& o = context.options;
  for (const model::Corridor& corridor : context.graph.corridors)
    if (corridor.width)
      report_outside(context, corridor, "width", *corridor.width, o.min_plausible_width_m, o.max_plausible_width_m);
}

void geometry_endpoint_mismatch(const CheckContext& context) {
  const double tolerance = context.options.endpoint_tolerance_m;
  for (const model::Corridor& corridor : context.graph.corridors) {
    const auto& geometry = corridor.geometry;
    if (geometry.empty()) continue;  // the straight segment between the nodes
    if (geometry.size() == 1) {
      context.report(Severity::error, corridor.id, "geometry has a single point; it needs at least its two end points");
      continue;
    }
    const auto& nodes = nodes_of(context, corridor);
    for (const auto& [end, node_id, point, node] : {std::tuple{"starts", &corridor.from, geometry.front(), nodes.from},
                                                    std::tuple{"ends", &corridor.to, geometry.back(), nodes.to}}) {
      if (!node) continue;  // reference.dangling_node
      const double distance = (point - context.topology.node_position(*node)).norm();
      if (distance <= tolerance) continue;  // NaN falls through: reported too
      context.report(Severity::error, corridor.id,
                     std::string("geometry ") + end + " at " + format_point(point) + ", " + metres(distance) +
                         " from its node '" + *node_id + "' (tolerance " + metres(tolerance) + ")");
    }
  }
}

void length_mismatch(const CheckContext& context) {
  const Options& o = context.options;
  for (const model::Corridor& corridor : context.graph.corridors) {
    if (!corridor.measured_length || !positive_finite(*corridor.measured_length)) continue;
    if (corridor.vertical) continue;  // stairs, lifts: the measured length climbs, the plan does not
    const auto geometric = geometric_length(context, corridor);
    if (!geometric || !positive_finite(*geometric)) continue;  // corridor.length_invalid
    const double difference = std::fabs(*corridor.measured_length - *geometric);
    if (difference <= o.length_mismatch_ratio * *geometric || difference <= o.length_mismatch_min_m) continue;
    context.report(Severity::warning, corridor.id,
                   "measured length " + metres(*corridor.measured_length) + " differs from the geometric length " +
                       metres(*geometric) + " by " + metres(difference) + " (" +
                       format_number(100.0 * difference / *geometric) + " %)");
  }
}

void self_loop(const CheckContext& context) {
  for (const model::Corridor& corridor : context.graph.corridors)
    if (corridor.from == corridor.to)
      context.report(Severity::warning, corridor.id, "corridor starts and ends at the same node '" + corridor.from + "'");
}

void duplicate_parallel(const CheckContext& context) {
  const double ratio = context.options.parallel_length_ratio;
  const auto& corridors = context.graph.corridors;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<double> lengths(corridors.size(), 0.0);
  std::vector<std::size_t> like(corridors.size(), kNone);  // the earlier corridor it duplicates
  // The first earlier corridor of the same group with nearly the same length.
  const auto find_like = [&](std::size_t corridor, auto&& earlier_members) {
    for (std::size_t earlier : earlier_members) {
      const double other = lengths[earlier], length = lengths[corridor];
      if (std::fabs(other - length) > ratio * std::max(other, length)) continue;
      like[corridor] = earlier;
      return;
    }
  };
  // Corridors grouped by their unordered pair of end nodes: by node indices when both nodes
  // exist (an id names one node, the first of its name, so index pairs and id pairs agree:
  // sorted, each group's members in corridor order), by ids otherwise (a length-prefixed key,
  // so that the pairs ("ab", "c") and ("a", "bc") differ; an id without a node never equals one
  // with a node).
  std::vector<std::pair<std::uint64_t, std::size_t>> by_nodes;  // key, corridor
  std::unordered_map<std::string, std::vector<std::size_t>> by_ids;
  by_nodes.reserve(corridors.size());
  for (std::size_t i = 0; i < corridors.size(); ++i) {
    const model::Corridor& corridor = corridors[i];
    const auto length = effective_length(context, corridor);
    if (!length || !positive_finite(*length)) continue;
    lengths[i] = *length;
    const auto& [from, to] = nodes_of(context, corridor);
    if (from && to) {
      by_nodes.emplace_back((static_cast<std::uint64_t>(std::min(*from, *to)) << 32) | std::max(*from, *to), i);
    } else {
      const auto& [low, high] = std::minmax(corridor.from, corridor.to);
      auto& group = by_ids[std::to_string(low.size()) + ":" + low + high];
      find_like(i, group);
      group.push_back(i);
    }
  }
  std::sort(by_nodes.begin(), by_nodes.end());
  for (std::size_t begin = 0; begin < by_nodes.size();) {
    std::size_t end = begin + 1;
    while (end < by_nodes.size() && by_nodes[end].first == by_nodes[begin].first) ++end;
    for (std::size_t m = begin + 1; m < end; ++m) {
      std::vector<std::size_t> earlier;
      for (std::size_t e = begin; e < m; ++e) earlier.push_back(by_nodes[e].second);
      find_like(by_nodes[m].second, earlier);
    }
    begin = end;
  }
  for (std::size_t i = 0; i < corridors.size(); ++i) {  // one report per corridor, in corridor order
    if (like[i] == kNone) continue;
    const auto& [low, high] = std::minmax(corridors[i].from, corridors[i].to);
    context.report(Severity::warning, corridors[i].id,
                   "joins '" + low + "' and '" + high + "' like corridor '" + corridors[like[i]].id +
                       "', with nearly the same length (" + metres(lengths[i]) + " vs " + metres(lengths[like[i]]) + ")");
  }
}

}  // namespace routegraph::validation::checks
