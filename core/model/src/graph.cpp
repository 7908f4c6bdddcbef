#include "routegraph/model/graph.hpp"

#include <algorithm>
#include <string_view>
#include <unordered_map>

#include "routegraph/error.hpp"
#include "routegraph/model/node_lookup.hpp"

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

namespace {
/// Throws the error of a corridor whose end node is missing (from or to nullptr).
void require_ends(const Node* from, const Node* to, const Corridor& corridor) {
  if (!from || !to)
    throw ContractError("corridor '" + corridor.id + "' refers to missing node '" +
                        (from ? corridor.to : corridor.from) + "'");
}

/// The corridor's polyline given its end nodes as found by either look-up (nullptr: missing).
std::vector<Vec2> polyline_between(const Node* from, const Node* to, const Corridor& corridor) {
  require_ends(from, to, corridor);
  return {from->position, to->position};
}
}  // namespace

std::vector<Vec2> corridor_polyline(const Graph& graph, const Corridor& corridor) {
  if (corridor.geometry.size() >= 2) return corridor.geometry;
  return polyline_between(graph.find_node(corridor.from), graph.find_node(corridor.to), corridor);
}

double corridor_length(const Graph& graph, const Corridor& corridor) {
  if (corridor.measured_length) return *corridor.measured_length;
  return polyline_length(corridor_polyline(graph, corridor));
}

NodeLookup::NodeLookup(const Graph& graph) : graph_(&graph) {
  nodes_.reserve(graph.nodes.size());
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) nodes_.emplace(graph.nodes[i].id, i);  // the first of duplicates
}

std::optional<std::size_t> NodeLookup::index_of(std::string_view id) const {
  const auto it = nodes_.find(id);
  if (it == nodes_.end()) return std::nullopt;
  return it->second;
}

const Node* NodeLookup::find(std::string_view id) const {
  const auto index = index_of(id);
  return index ? &graph_->nodes[*index] : nullptr;
}

std::vector<Vec2> corridor_polyline(const NodeLookup& nodes, const Corridor& corridor) {
  if (corridor.geometry.size() >= 2) return corridor.geometry;
  return polyline_between(nodes.find(corridor.from), nodes.find(corridor.to), corridor);
}

double corridor_length(const NodeLookup& nodes, const Corridor& corridor) {
  if (corridor.measured_length) return *corridor.measured_length;
  if (corridor.geometry.size() >= 2) return polyline_length(corridor.geometry);
  const Node* from = nodes.find(corridor.from);
  const Node* to = nodes.find(corridor.to);
  require_ends(from, to, corridor);
  return (to->position - from->position).norm();  // polyline_length of the two points, no copy
}

double total_length(const Graph& graph) {
  const NodeLookup nodes(graph);
  double total = 0.0;
  for (const Corridor& corridor : graph.corridors) total += corridor_length(nodes, corridor);
  return total;
}

}  // namespace routegraph::model
