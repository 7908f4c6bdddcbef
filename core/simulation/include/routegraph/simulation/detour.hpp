#pragma once
// A drive with a wrong turn, to test the route assistant (`routegraph simulate --detour`).
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace routegraph::simulation {

struct Detour {
  std::vector<Leg> legs;                          ///< the whole drive
  model::DirectedIndex wrong = model::kNone;      ///< the corridor taken instead of the route's
  model::DirectedIndex planned = model::kNone;    ///< the route's corridor out of the detour node
  std::size_t wrong_leg = 0;                      ///< index into legs of the wrong corridor
};

/// The route through node_ids (as route_through) up to node `detour`, where the robot takes the
/// wrong way: of the other corridors out of it (not back), the one whose turn differs most from
/// the route's. It drives that corridor to its end and then the shortest way (routing::Planner,
/// default options) to the last node. Throws ContractError naming the node if `detour` is not an
/// inner node of the route or offers no other way, or if the last node cannot be reached after it;
/// route_through's errors otherwise.
Detour detour_route(const model::Graph& graph, const model::Topology& topology, const std::vector<std::string>& node_ids,
                    const std::string& detour);

}  // namespace routegraph::simulation
