// VDA 5050 Layout Interchange Format (LIF 1.0.0): one layout per level, directed edges, the
// corridor width as a VDA 5050 2.1 corridor. Rules and their sources: docs/interop.md, "LIF".
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "common.hpp"

namespace routegraph::interop::detail {
namespace {

using Json = nlohmann::ordered_json;
const std::string kDefaultLevel = "0";

std::string reverse_id(const std::string& id) { return id + "~"; }

/// A degree-1 NURBS through the polyline: the control points are its points and the clamped
/// knot vector (size points + 2) runs in proportion to the length, so the curve is the polyline.
Json trajectory(const std::vector<model::Vec2>& line) {
  std::vector<double> cumulative{0.0};
  for (std::size_t i = 1; i < line.size(); ++i) cumulative.push_back(cumulative.back() + (line[i] - line[i - 1]).norm());
  const double total = cumulative.back() > 0.0 ? cumulative.back() : 1.0;
  Json knots = Json::array({0.0});
  for (const double c : cumulative) knots.push_back(c / total);
  knots.push_back(1.0);
  Json points = Json::array();
  for (const model::Vec2& p : line) points.push_back({{"x", p.x()}, {"y", p.y()}, {"weight", 1.0}});
  return Json{{"degree", 1}, {"knotVector", std::move(knots)}, {"controlPoints", std::move(points)}};
}

}  // namespace

std::vector<LintIssue> lint_lif(const model::Graph& graph, const LifOptions& options) {
  std::vector<LintIssue> issues;
  lint_common(graph, issues);
  if (options.vehicle_type.empty()) issues.push_back({"", "the vehicle type id is empty"});
  // Edge ids are unique across all layouts (LIF 8.3.11): a reverse edge is "<id>~".
  std::set<std::string> ids;
  for (const model::Corridor& corridor : graph.corridors) ids.insert(corridor.id);
  for (const model::Corridor& corridor : graph.corridors)
    if (!corridor.oneway && ids.count(reverse_id(corridor.id)))
      issues.push_back({"corridor '" + corridor.id + "'", "its reverse edge id '" + reverse_id(corridor.id) +
                                                              "' is the id of another corridor"});
  return issues;
}

std::string write_lif(const model::Graph& graph, const LifOptions& options) {
  const Indexed indexed = index_graph(graph);
  const std::vector<std::string> levels = level_order(graph, kDefaultLevel);
  std::map<std::string, std::size_t> layout_of;
  Json layouts = Json::array();
  for (const std::string& level : levels) {
    layout_of[level] = layouts.size();
    Json layout{{"layoutId", "level-" + level},
                {"layoutName", graph.name.empty() ? "level " + level : graph.name + " level " + level},
                {"layoutVersion", "1"},
                {"layoutLevelId", level}};
    const double elevation = elevation_of(graph, level);
    if (std::isfinite(elevation)) layout["layoutDescription"] = "elevation " + number_text(elevation) + " m";
    layout["nodes"] = Json::array();
    layout["edges"] = Json::array();
    layout["stations"] = Json::array();
    layouts.push_back(std::move(layout));
  }
  const Json vehicle{{"vehicleTypeId", options.vehicle_type}};
  for (const model::Node& node : graph.nodes) {
    Json n{{"nodeId", node.id}};
    if (node.name) n["nodeName"] = *node.name;
    n["mapId"] = level_of(node, kDefaultLevel);
    n["nodePosition"] = {{"x", node.position.x()}, {"y", node.position.y()}};
    n["vehicleTypeNodeProperties"] = Json::array({vehicle});
    layouts[layout_of.at(level_of(node, kDefaultLevel))]["nodes"].push_back(std::move(n));
  }
  const auto edge = [&](const model::Corridor& corridor, const std::string& id, const std::string& start,
                        const std::string& end, std::vector<model::Vec2> line) {
    Json property{{"vehicleTypeId", options.vehicle_type}, {"vehicleOrientation", 0.0},
                  {"orientationType", "TANGENTIAL"}, {"rotationAllowed", true}};
    if (corridor.width)
      property["corridor"] = {{"leftWidth", *corridor.width / 2.0}, {"rightWidth", *corridor.width / 2.0},
                              {"corridorRefPoint", "KINEMATICCENTER"}};
    if (line.size() > 2) property["trajectory"] = trajectory(line);
    Json e{{"edgeId", id}};
    if (corridor.name) e["edgeName"] = *corridor.name;
    if (corridor.vertical)
      e["edgeDescription"] = std::string(model::to_string(corridor.vertical->kind)) +
                             (corridor.vertical->shaft.empty() ? "" : " " + corridor.vertical->shaft);
    e["startNodeId"] = start;
    e["endNodeId"] = end;
    e["vehicleTypeEdgeProperties"] = Json::array({std::move(property)});
    // An edge belongs to its start node's layout; its end may be on another (a level change).
    const model::Node& from = graph.nodes[indexed.node_index(start)];
    layouts[layout_of.at(level_of(from, kDefaultLevel))]["edges"].push_back(std::move(e));
  };
  for (std::size_t c = 0; c < graph.corridors.size(); ++c) {
    const model::Corridor& corridor = graph.corridors[c];
    auto line = indexed.polylines[c];
    edge(corridor, corridor.id, corridor.from, corridor.to, line);
    if (!corridor.oneway) {
      std::reverse(line.begin(), line.end());
      edge(corridor, reverse_id(corridor.id), corridor.to, corridor.from, line);
    }
  }
  Json document{{"metaInformation", {{"projectIdentification", graph.name.empty() ? "routegraph" : graph.name},
                                     {"creator", options.creator},
                                     {"exportTimestamp", options.timestamp},
                                     {"lifVersion", "1.0.0"}}},
                {"layouts", std::move(layouts)}};
  return document.dump(2) + "\n";
}

}  // namespace routegraph::interop::detail
