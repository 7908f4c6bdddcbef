// Shared pieces of core/interop (common.hpp) and the target names.
#include "common.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <set>

namespace routegraph::interop {

const char* to_string(Target target) {
  switch (target) {
    case Target::nav2: return "nav2";
    case Target::rmf: return "rmf";
    case Target::rmf_building: return "rmf-building";
    case Target::graphml: return "graphml";
    case Target::node_link: return "node-link";
    case Target::lif: return "lif";
  }
  return "?";
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all{Target::nav2, Target::rmf, Target::rmf_building,
                                       Target::graphml, Target::node_link, Target::lif};
  return all;
}

Target parse_target(std::string_view name) {
  for (Target target : targets())
    if (name == to_string(target)) return target;
  throw ContractError("unknown export target '" + std::string(name) + "'");
}

namespace detail {

std::size_t Indexed::node_index(const std::string& id) const {
  const auto index = nodes.index_of(id);
  if (!index) throw ContractError("interop: no node '" + id + "'");
  return *index;
}

Indexed index_graph(const model::Graph& graph) {
  Indexed indexed(graph);
  indexed.polylines.reserve(graph.corridors.size());
  for (const model::Corridor& corridor : graph.corridors) {
    const model::Node* from = indexed.nodes.find(corridor.from);
    const model::Node* to = indexed.nodes.find(corridor.to);
    if (!from || !to) {
      indexed.polylines.emplace_back();
      continue;
    }
    std::vector<model::Vec2> line = corridor.geometry;
    if (line.size() < 2) line = {from->position, to->position};
    // The polyline's ends are the nodes: a geometry that ends elsewhere is drawn to the node.
    line.front() = from->position;
    line.back() = to->position;
    indexed.polylines.push_back(std::move(line));
  }
  return indexed;
}

void lint_common(const model::Graph& graph, std::vector<LintIssue>& issues) {
  std::set<std::string> node_ids, corridor_ids;
  for (const model::Node& node : graph.nodes) {
    if (!node_ids.insert(node.id).second) issues.push_back({"node '" + node.id + "'", "duplicate node id"});
    if (!std::isfinite(node.position.x()) || !std::isfinite(node.position.y()))
      issues.push_back({"node '" + node.id + "'", "position is not a finite number"});
  }
  for (const model::Corridor& corridor : graph.corridors) {
    const std::string where = "corridor '" + corridor.id + "'";
    if (!corridor_ids.insert(corridor.id).second) issues.push_back({where, "duplicate corridor id"});
    if (!node_ids.count(corridor.from)) issues.push_back({where, "starts at missing node '" + corridor.from + "'"});
    if (!node_ids.count(corridor.to)) issues.push_back({where, "ends at missing node '" + corridor.to + "'"});
    if (corridor.width && !(std::isfinite(*corridor.width) && *corridor.width > 0.0))
      issues.push_back({where, "width is not a positive finite number"});
    for (const model::Vec2& p : corridor.geometry)
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
        issues.push_back({where, "geometry has a non-finite point"});
        break;
      }
  }
}

std::string level_of(const model::Node& node, const std::string& fallback) {
  return node.level ? *node.level : fallback;
}

std::vector<std::string> level_order(const model::Graph& graph, const std::string& fallback) {
  std::vector<std::string> order;
  std::set<std::string> seen;
  for (const model::Level& level : graph.levels)
    if (seen.insert(level.id).second) order.push_back(level.id);
  bool unleveled = false;
  for (const model::Node& node : graph.nodes) {
    if (!node.level) unleveled = true;
    else if (seen.insert(*node.level).second) order.push_back(*node.level);
  }
  if (unleveled && seen.insert(fallback).second) order.push_back(fallback);
  return order;
}

double elevation_of(const model::Graph& graph, const std::string& level) {
  const model::Level* found = graph.find_level(level);
  return found && found->elevation ? *found->elevation : std::numeric_limits<double>::quiet_NaN();
}

std::string number_text(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

void throw_if_issues(Target target, const std::vector<LintIssue>& issues) {
  if (issues.empty()) return;
  const LintIssue& first = issues.front();
  std::string message = std::string(to_string(target)) + ": " + (first.element.empty() ? "" : first.element + ": ") +
                        first.message;
  if (issues.size() > 1) message += " (and " + std::to_string(issues.size() - 1) + " more)";
  throw LintError(message);
}

}  // namespace detail
}  // namespace routegraph::interop
