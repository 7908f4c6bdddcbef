#pragma once
// Node look-up by id, built once, for loops over many corridors (writers, exporters).
//
// Graph::find_node and the Graph overloads of corridor_polyline / corridor_length (graph.hpp)
// search the nodes linearly, O(nodes) per call, which makes a loop over the corridors
// quadratic (minutes on a 10^6-junction graph). A NodeLookup indexes the ids once (O(nodes))
// and gives the same results and errors in O(1) per call. Frame and units as graph.hpp.
#include <cstddef>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::model {

/// The nodes of a graph by id; a duplicate id finds its first node, as Graph::find_node. Holds
/// a pointer to the graph and views of its node ids: valid while the graph's nodes are not
/// changed (no node added, removed or renamed). The one id index of a graph's nodes for
/// writers, exporters and importers' passes.
class NodeLookup {
 public:
  explicit NodeLookup(const Graph& graph);
  /// The first node with this id; nullptr if absent.
  const Node* find(std::string_view id) const;
  /// Its index in graph.nodes; nullopt if absent.
  std::optional<std::size_t> index_of(std::string_view id) const;

 private:
  const Graph* graph_;
  std::unordered_map<std::string_view, std::size_t> nodes_;
};

/// corridor_polyline(graph, corridor) through a NodeLookup of that graph: the corridor's
/// geometry if it has two points or more, else its two node positions. Throws ContractError
/// ("corridor 'c' refers to missing node 'n'") if a node is missing and there is no geometry.
std::vector<Vec2> corridor_polyline(const NodeLookup& nodes, const Corridor& corridor);

/// corridor_length(graph, corridor) through a NodeLookup of that graph, metres: the measured
/// length if set, else the polyline's. Throws ContractError like corridor_polyline.
double corridor_length(const NodeLookup& nodes, const Corridor& corridor);

}  // namespace routegraph::model
