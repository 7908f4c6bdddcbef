#include "routegraph/simulation/detour.hpp"

#include <algorithm>
#include <cmath>

#include "routegraph/error.hpp"
#include "routegraph/routing/planner.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::simulation {

Detour detour_route(const model::Graph& graph, const model::Topology& topology, const std::vector<std::string>& node_ids,
                    const std::string& detour) {
  const std::vector<Leg> route = route_through(topology, node_ids);
  const auto at = std::find(node_ids.begin(), node_ids.end(), detour);
  if (at == node_ids.end() || at == node_ids.begin() || at + 1 == node_ids.end())
    throw ContractError("detour node '" + detour + "' is not an inner node of the route");
  const auto k = static_cast<std::size_t>(at - node_ids.begin());  // legs[k - 1] ends at the detour node
  Detour result;
  const model::DirectedIndex in = route[k - 1].corridor;
  result.planned = route[k].corridor;
  double planned_angle = 0.0;
  for (model::JunctionIndex j : topology.junctions_out_of(in))
    if (topology.junction(j).out == result.planned) planned_angle = topology.junction(j).angle_deg;
  double widest = -1.0;
  for (model::JunctionIndex j : topology.junctions_out_of(in)) {
    const model::Junction& junction = topology.junction(j);
    if (junction.turn || junction.out == result.planned) continue;
    const double difference = std::abs(model::wrap_angle(model::deg_to_rad(junction.angle_deg - planned_angle)));
    if (difference > widest) {
      widest = difference;
      result.wrong = junction.out;
    }
  }
  if (result.wrong == model::kNone) throw ContractError("detour node '" + detour + "' offers no other way than the route's");

  result.legs.assign(route.begin(), route.begin() + static_cast<std::ptrdiff_t>(k));
  result.wrong_leg = result.legs.size();
  const double wrong_length = topology.corridor(result.wrong).length;
  result.legs.push_back({result.wrong, 0.0, wrong_length});
  const routing::Planner planner(graph, topology);
  const auto goal = topology.find_node(node_ids.back());
  const double end = model::polyline_length(topology.corridor(result.wrong).polyline);
  const auto back = planner.plan(routing::Place::on_corridor(result.wrong, end), routing::Place::at_node(*goal));
  if (!back) throw ContractError("node '" + node_ids.back() + "' cannot be reached after the detour at '" + detour + "'");
  for (const routing::Step& step : back->steps) {
    const double metric = planner.metric(step.corridor);
    const double from = step.from_offset * metric, to = step.to_offset * metric;
    if (to - from <= 0.0 && step.corridor == result.wrong) continue;  // still at the wrong corridor's end
    result.legs.push_back({step.corridor, from, std::min(to, topology.corridor(step.corridor).length)});
  }
  return result;
}

}  // namespace routegraph::simulation
