// Open-RMF: the nav graph YAML of the fleet adapter (rmf_fleet_adapter agv/parse_graph.cpp) and
// the cartesian_meters *.building.yaml of rmf_traffic_editor; their shared layout and lint.
// Rules and their sources: docs/interop.md, "Open-RMF".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "common.hpp"

namespace routegraph::interop::detail {
namespace {

constexpr double kLiftAlignment = 0.1;  // metres: parse_graph throws "Bad vertical alignment" beyond
const std::string kDefaultLevel = "0";

/// One vertex of a level: a node or a bend of a corridor.
struct Vertex {
  model::Vec2 position;
  std::string name;         ///< node id; empty for a bend
  std::string lift;         ///< shaft of the lift this node is a stop of
  std::string lift_from;    ///< the vertical corridor from the previous stop of this lift
};

/// A one-way lane of a level, between vertex indices of that level.
struct Lane {
  std::size_t from = 0, to = 0;
  const model::Corridor* corridor = nullptr;
};

struct RmfLevel {
  std::string id;
  double elevation = 0.0;
  std::vector<Vertex> vertices;
  std::vector<Lane> lanes;
  std::vector<std::pair<std::size_t, std::size_t>> two_way;  ///< building map: one edge per corridor segment
  std::vector<const model::Corridor*> two_way_corridor;
  std::vector<bool> two_way_bidirectional;
};

struct RmfLayout {
  std::vector<RmfLevel> levels;
  std::map<std::string, std::vector<std::pair<std::size_t, std::size_t>>> lift_stops;  ///< shaft -> (level, vertex)
};

std::string shaft_of(const model::Corridor& corridor) {
  return corridor.vertical->shaft.empty() ? corridor.id : corridor.vertical->shaft;
}

bool is_lift(const model::Corridor& corridor) {
  return corridor.vertical && corridor.vertical->kind == model::VerticalKind::lift;
}

/// The graph as RMF levels. Assumes lint_rmf passed.
RmfLayout layout_of(const model::Graph& graph) {
  const Indexed indexed = index_graph(graph);
  RmfLayout layout;
  std::map<std::string, std::size_t> level_index;
  for (const std::string& id : level_order(graph, kDefaultLevel)) {
    level_index[id] = layout.levels.size();
    const double elevation = elevation_of(graph, id);
    layout.levels.push_back({id, std::isfinite(elevation) ? elevation : 0.0, {}, {}, {}, {}, {}});
  }
  std::map<std::string, std::string> lift_of_node;
  for (const model::Corridor& corridor : graph.corridors)
    if (is_lift(corridor)) {
      lift_of_node[corridor.from] = shaft_of(corridor);
      lift_of_node[corridor.to] = shaft_of(corridor);
    }
  std::vector<std::pair<std::size_t, std::size_t>> where(graph.nodes.size());  // node -> (level, vertex)
  for (std::size_t n = 0; n < graph.nodes.size(); ++n) {
    const model::Node& node = graph.nodes[n];
    RmfLevel& level = layout.levels[level_index.at(level_of(node, kDefaultLevel))];
    Vertex vertex{node.position, node.id, {}, {}};
    if (const auto lift = lift_of_node.find(node.id); lift != lift_of_node.end()) vertex.lift = lift->second;
    where[n] = {level_index.at(level_of(node, kDefaultLevel)), level.vertices.size()};
    level.vertices.push_back(std::move(vertex));
  }
  // Lift stops in level order: parse_graph joins consecutive stops of a lift in file order.
  for (const RmfLevel& level : layout.levels)
    for (std::size_t v = 0; v < level.vertices.size(); ++v)
      if (!level.vertices[v].lift.empty())
        layout.lift_stops[level.vertices[v].lift].push_back({static_cast<std::size_t>(&level - layout.levels.data()), v});
  // The corridor joining two consecutive stops keeps its id on the upper stop (for reading back).
  for (const model::Corridor& corridor : graph.corridors) {
    if (!is_lift(corridor)) continue;
    const auto& stops = layout.lift_stops[shaft_of(corridor)];
    const auto a = where[indexed.node_index(corridor.from)], b = where[indexed.node_index(corridor.to)];
    for (std::size_t k = 1; k < stops.size(); ++k)
      if ((stops[k - 1] == a && stops[k] == b) || (stops[k - 1] == b && stops[k] == a))
        layout.levels[stops[k].first].vertices[stops[k].second].lift_from = corridor.id;
  }
  for (std::size_t c = 0; c < graph.corridors.size(); ++c) {
    const model::Corridor& corridor = graph.corridors[c];
    if (corridor.vertical) continue;  // lifts: the `lift` parameter; stairs, ramps, escalators: not in RMF
    const auto [level_id, first] = where[indexed.node_index(corridor.from)];
    const std::size_t last = where[indexed.node_index(corridor.to)].second;
    RmfLevel& level = layout.levels[level_id];
    std::vector<std::size_t> chain{first};
    const auto& line = indexed.polylines[c];
    for (std::size_t k = 1; k + 1 < line.size(); ++k) {
      chain.push_back(level.vertices.size());
      level.vertices.push_back({line[k], "", "", ""});
    }
    chain.push_back(last);
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      level.lanes.push_back({chain[k], chain[k + 1], &corridor});
      level.two_way.push_back({chain[k], chain[k + 1]});
      level.two_way_corridor.push_back(&corridor);
      level.two_way_bidirectional.push_back(!corridor.oneway);
    }
    if (!corridor.oneway)
      for (std::size_t k = chain.size() - 1; k > 0; --k) level.lanes.push_back({chain[k], chain[k - 1], &corridor});
  }
  return layout;
}

/// The mean plan position of a lift's stops (parse_graph moves every stop there too).
model::Vec2 lift_centre(const RmfLayout& layout, const std::vector<std::pair<std::size_t, std::size_t>>& stops) {
  model::Vec2 centre{0.0, 0.0};
  for (const auto& [level, vertex] : stops) centre += layout.levels[level].vertices[vertex].position;
  return centre / static_cast<double>(stops.size());
}

/// A YAML double-quoted scalar.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned char>(ch));
      out += buffer;
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

/// A YAML float that yaml-cpp reads as double and Python as float ("4.0", not "4").
std::string real(double value) {
  std::string text = number_text(value);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

std::string building_name(const model::Graph& graph, const RmfOptions& options) {
  if (!options.building_name.empty()) return options.building_name;
  return graph.name.empty() ? "building" : graph.name;
}

}  // namespace

std::vector<LintIssue> lint_rmf(const model::Graph& graph, const RmfOptions& options) {
  std::vector<LintIssue> issues;
  lint_common(graph, issues);
  if (!(options.lift_size_m > 0.0 && std::isfinite(options.lift_size_m)))
    issues.push_back({"", "the lift size must be a positive number of metres"});
  if (!issues.empty()) return issues;
  const Indexed indexed = index_graph(graph);
  const std::vector<std::string> levels = level_order(graph, kDefaultLevel);
  const bool several = levels.size() > 1;
  for (const model::Node& node : graph.nodes)
    if (several && !node.level)
      issues.push_back({"node '" + node.id + "'", "has no level, and the graph has several: every RMF vertex is on one level"});
  std::map<std::string, std::vector<const model::Node*>> stops;  // shaft -> nodes
  std::map<std::string, std::string> shaft_of_node;
  for (const model::Corridor& corridor : graph.corridors) {
    const model::Node& from = graph.nodes[indexed.node_index(corridor.from)];
    const model::Node& to = graph.nodes[indexed.node_index(corridor.to)];
    const std::string where = "corridor '" + corridor.id + "'";
    const std::string from_level = level_of(from, kDefaultLevel), to_level = level_of(to, kDefaultLevel);
    if (corridor.vertical && from_level == to_level)
      issues.push_back({where, "is a vertical link but both ends are on level '" + from_level + "'"});
    if (!corridor.vertical && from_level != to_level)
      issues.push_back({where, "joins levels '" + from_level + "' and '" + to_level +
                                   "' but is not a vertical link: an RMF lane stays on one level"});
    if (!is_lift(corridor)) continue;
    for (const model::Node* node : {&from, &to}) {
      const auto [it, inserted] = shaft_of_node.emplace(node->id, shaft_of(corridor));
      if (!inserted && it->second != shaft_of(corridor))
        issues.push_back({"node '" + node->id + "'", "is a stop of lifts '" + it->second + "' and '" +
                                                         shaft_of(corridor) + "': an RMF vertex is in one lift"});
      else if (inserted) stops[shaft_of(corridor)].push_back(node);
    }
  }
  for (const auto& [shaft, nodes] : stops) {
    std::set<std::string> on_levels;
    for (const model::Node* a : nodes) {
      if (!on_levels.insert(level_of(*a, kDefaultLevel)).second)
        issues.push_back({"lift '" + shaft + "'", "has two stops on level '" + level_of(*a, kDefaultLevel) + "'"});
      for (const model::Node* b : nodes)
        if ((a->position - b->position).norm() > kLiftAlignment && a < b)
          issues.push_back({"lift '" + shaft + "'", "stops '" + a->id + "' and '" + b->id + "' are " +
                                                        number_text(std::round((a->position - b->position).norm() * 1000) / 1000) +
                                                        " m apart in plan; RMF needs them aligned within 0.1 m"});
    }
  }
  for (const model::Corridor& corridor : graph.corridors) {
    if (corridor.vertical) continue;
    const auto a = shaft_of_node.find(corridor.from), b = shaft_of_node.find(corridor.to);
    if (a != shaft_of_node.end() && b != shaft_of_node.end() && a->second != b->second)
      issues.push_back({"corridor '" + corridor.id + "'", "joins stops of two different lifts ('" + a->second + "', '" +
                                                              b->second + "'), which parse_graph refuses"});
  }
  return issues;
}

std::string write_rmf_nav_graph(const model::Graph& graph, const RmfOptions& options) {
  const RmfLayout layout = layout_of(graph);
  std::ostringstream out;
  out << "# Open-RMF nav graph written by RouteGraph (docs/interop.md): every lane is one-way.\n";
  out << "building_name: " << quoted(building_name(graph, options)) << "\n";
  out << "doors: {}\n";
  out << "levels:\n";
  for (const RmfLevel& level : layout.levels) {
    out << "  " << quoted(level.id) << ":\n";
    out << "    elevation: " << real(level.elevation) << "\n";
    out << "    vertices:\n";
    if (level.vertices.empty()) out << "      []\n";
    for (const Vertex& v : level.vertices) {
      out << "      - [" << real(v.position.x()) << ", " << real(v.position.y()) << ", {name: " << quoted(v.name);
      if (!v.lift.empty()) out << ", lift: " << quoted(v.lift);
      if (!v.lift_from.empty()) out << ", routegraph_lift_corridor: " << quoted(v.lift_from);
      out << "}]\n";
    }
    out << "    lanes:\n";
    if (level.lanes.empty()) out << "      []\n";
    for (const Lane& lane : level.lanes) {
      out << "      - [" << lane.from << ", " << lane.to << ", {corridor: " << quoted(lane.corridor->id);
      if (lane.corridor->width) out << ", width: " << real(*lane.corridor->width);
      out << "}]\n";
    }
  }
  if (!layout.lift_stops.empty()) {
    out << "lifts:\n";
    for (const auto& [shaft, stops] : layout.lift_stops) {
      const model::Vec2 centre = lift_centre(layout, stops);
      out << "  " << quoted(shaft) << ": {position: [" << real(centre.x()) << ", " << real(centre.y())
          << ", 0.0], dims: [" << real(options.lift_size_m) << ", " << real(options.lift_size_m) << "]}\n";
    }
  }
  return out.str();
}

std::string write_rmf_building(const model::Graph& graph, const RmfOptions& options) {
  const RmfLayout layout = layout_of(graph);
  std::ostringstream out;
  out << "# rmf_traffic_editor building map written by RouteGraph (docs/interop.md)\n";
  out << "name: " << quoted(building_name(graph, options)) << "\n";
  out << "coordinate_system: cartesian_meters\n";
  if (!layout.levels.empty()) out << "reference_level_name: " << quoted(layout.levels.front().id) << "\n";
  out << "levels:\n";
  for (const RmfLevel& level : layout.levels) {
    double max_x = 10.0, max_y = 10.0;
    for (const Vertex& v : level.vertices) {
      max_x = std::max(max_x, v.position.x() + 5.0);
      max_y = std::max(max_y, v.position.y() + 5.0);
    }
    out << "  " << quoted(level.id) << ":\n";
    out << "    elevation: " << real(level.elevation) << "\n";
    out << "    x_meters: " << real(std::ceil(max_x)) << "\n";
    out << "    y_meters: " << real(std::ceil(max_y)) << "\n";
    out << "    vertices:\n";
    if (level.vertices.empty()) out << "      []\n";
    for (const Vertex& v : level.vertices)
      out << "      - [" << real(v.position.x()) << ", " << real(v.position.y()) << ", 0.0, " << quoted(v.name) << ", {}]\n";
    out << "    lanes:\n";
    if (level.two_way.empty()) out << "      []\n";
    for (std::size_t k = 0; k < level.two_way.size(); ++k)
      out << "      - [" << level.two_way[k].first << ", " << level.two_way[k].second << ", {bidirectional: [4, "
          << (level.two_way_bidirectional[k] ? "true" : "false") << "], graph_idx: [2, 0], orientation: [1, \"\"]}]\n";
  }
  out << "lifts:";
  if (layout.lift_stops.empty()) out << " {}";
  out << "\n";
  for (const auto& [shaft, stops] : layout.lift_stops) {
    const model::Vec2 centre = lift_centre(layout, stops);
    const std::string first = layout.levels[stops.front().first].id, last = layout.levels[stops.back().first].id;
    out << "  " << quoted(shaft) << ":\n";
    out << "    x: " << real(centre.x()) << "\n    y: " << real(centre.y()) << "\n    yaw: 0.0\n";
    out << "    width: " << real(options.lift_size_m) << "\n    depth: " << real(options.lift_size_m) << "\n";
    out << "    reference_floor_name: " << quoted(first) << "\n    initial_floor_name: " << quoted(first) << "\n";
    out << "    lowest_floor: " << quoted(first) << "\n    highest_floor: " << quoted(last) << "\n";
    out << "    plugins: true\n";
    out << "    doors:\n      door1: {door_type: 2, x: 0.0, y: " << real(-options.lift_size_m / 2.0)
        << ", motion_axis_orientation: 0.0, width: " << real(options.lift_size_m * 0.5) << "}\n";
    out << "    level_doors:\n";
    for (const auto& [l, v] : stops) out << "      " << quoted(layout.levels[l].id) << ": [door1]\n";
  }
  return out.str();
}

std::vector<std::string> rmf_losses(const model::Graph& graph) {
  std::size_t dropped = 0;
  for (const model::Corridor& corridor : graph.corridors)
    if (corridor.vertical && !is_lift(corridor)) ++dropped;
  if (dropped == 0) return {};
  return {std::to_string(dropped) + " stairs/ramp/escalator corridor(s) not written: RMF changes levels only by lift"};
}

}  // namespace routegraph::interop::detail
