#include "routegraph/model/graph.hpp"

#include <algorithm>
#include <string_view>
#include <unordered_map>

#include "routegraph/error.hpp"

namespace routegraph::model {
namespace {
template <typename Vec, typename T = typename Vec::value_type>
auto* find_by_id(Vec& items, const std::string& id) {
  auto it = std::find_if(items.begin(), items.end(), [&](const auto& item) { return item.id == id; });
  return it == items.end() ? nullptr : &*it;
}
}  // namespace

const Node* Graph::find_node(const std::string& id) const { return find_by_id(nodes, id); }
Node* Graph::find_node(const std::string& id) { return find_by_id(nodes, id); }
const Corridor* Graph::find_corridor(const std::string& id) const { return find_by_id(corridors, id); }
Corridor* Graph::find_corridor(const std::string& id) { return find_by_id(corridors, id); }
const Level* Graph::find_level(const std::string& id) const { return find_by_id(levels, id); }

const char* to_string(VerticalKind kind) {
  switch (kind) {
    case VerticalKind::lift: return "lift";
    case VerticalKind::stairs: return "stairs";
    case VerticalKind::ramp: return "ramp";
    case VerticalKind::escalator: return "escalator";
  }
  return "lift";
}

std::optional<VerticalKind> parse_vertical_kind(const std::string& text) {
  for (VerticalKind kind : {VerticalKind::lift, VerticalKind::stairs, VerticalKind::ramp, VerticalKind::escalator})
    if (text == to_string(kind)) return kind;
  return std::nullopt;
}

double polyline_length(const std::vector<Vec2>& polyline) {
  double length = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) length += (polyline[i] - polyline[i - 1]).norm();
  return length;
}

std::vector<Vec2> corridor_polyline(const Graph& graph, const Corridor& corridor) {
  if (corridor.geometry.size() >= 2) return corridor.geometry;
  const Node* from = graph.find_node(corridor.from);
  const Node* to = graph.find_node(corridor.to);
  if (!from || !to)
    throw ContractError("corridor '" + corridor.id + "' refers to missing node '" +
                        (from ? corridor.to : corridor.from) + "'");
  return {from->position, to->position};
}

double corridor_length(const Graph& graph, const Corridor& corridor) {
  if (corridor.measured_length) return *corridor.measured_length;
  return polyline_length(corridor_polyline(graph, corridor));
}

double total_length(const Graph& graph) {
  std::unordered_map<std::string_view, const Node*> nodes;
  nodes.reserve(graph.nodes.size());
  for (const Node& node : graph.nodes) nodes.emplace(node.id, &node);  // the first of duplicates
  double total = 0.0;
  for (const Corridor& corridor : graph.corridors) {
    if (corridor.measured_length) {
      total += *corridor.measured_length;
    } else if (corridor.geometry.size() >= 2) {
      total += polyline_length(corridor.geometry);
    } else {
      const auto from = nodes.find(corridor.from), to = nodes.find(corridor.to);
      if (from == nodes.end() || to == nodes.end())
        throw ContractError("corridor '" + corridor.id + "' refers to missing node '" +
                            (from == nodes.end() ? corridor.from : corridor.to) + "'");
      total += (to->second->position - from->second->position).norm();
    }
  }
  return total;
}

}  // namespace routegraph::model
