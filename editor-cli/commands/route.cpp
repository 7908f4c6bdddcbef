// routegraph route GRAPH --from NODE|X,Y --to NODE|X,Y [--avoid ID,...] [--min-width M]
//                        [--turn-penalty M] [--json]
// The shortest route over directed corridors, as instructions at decision points.
#include "commands/route.hpp"

#include <iostream>

#include "commands/commands.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::cli {
namespace {

struct RouteCommandOptions {
  std::string graph, from, to;
  RouteArguments route;
  bool json = false;
};

const char* action_name(routing::Action action) {
  switch (action) {
    case routing::Action::depart: return "depart";
    case routing::Action::turn: return "turn";
    case routing::Action::straight: return "straight";
    case routing::Action::vertical: return "vertical";
    case routing::Action::arrive: return "arrive";
  }
  return "?";
}

std::string place_text(const routing::Planner& planner, const routing::Place& place) {
  if (place.is_node()) return planner.topology().node_id(place.node);
  return "corridor " + routing::corridor_name(planner, place.point.corridor) + " at " +
         format_fixed(place.point.offset, 1) + " m";
}

int run_route(const RouteCommandOptions& options, const Context&) {
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  const routing::Planner planner(graph, topology, options.route.options());
  const routing::Place from = parse_place(planner, options.graph, options.from);
  const routing::Place to = parse_place(planner, options.graph, options.to);
  const auto route = planner.plan(from, to);
  if (!route)
    throw Error(options.graph + ": no route from " + place_text(planner, from) + " to " + place_text(planner, to) +
                " (one-way corridors, --avoid and --min-width respected)");
  const auto steps = routing::instructions(planner, *route);
  if (options.json) {
    Json json;
    json["from"] = place_json(planner, from);
    json["to"] = place_json(planner, to);
    const Json fields = route_json(planner, *route, steps);
    for (const auto& [key, value] : fields.items()) json[key] = value;
    print_json(json);
    return kExitOk;
  }
  std::cout << "route from " << place_text(planner, from) << " to " << place_text(planner, to) << ": "
            << format_fixed(route->length_m, 1) << " m, " << counted(route->steps.size(), "corridor") << '\n';
  for (const std::string& line : route_lines(*route, steps)) std::cout << line << '\n';
  return kExitOk;
}

}  // namespace

void RouteArguments::declare(CLI::App& app) {
  app.add_option("--avoid", avoid, "node or corridor ids not to use, comma separated (c~: one direction)")
      ->delimiter(',');
  app.add_option("--min-width", min_width, "metres: leave out corridors narrower than this (default 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--turn-penalty", turn_penalty,
                 "metres of cost per degree turned at a junction (default 0: shortest by length)")
      ->check(CLI::NonNegativeNumber);
}

routing::RouteOptions RouteArguments::options() const {
  routing::RouteOptions options;
  options.avoid = avoid;
  options.min_width_m = min_width;
  options.turn_penalty_m_per_deg = turn_penalty;
  return options;
}

routing::Place parse_place(const routing::Planner& planner, const std::filesystem::path& graph_path, const std::string& text) {
  const model::Topology& topology = planner.topology();
  if (const auto node = topology.find_node(text)) return routing::Place::at_node(*node);
  const std::vector<std::string> parts = split_commas(text);
  if (parts.size() == 2) {
    const model::Vec2 p = parse_xy(text, "place");
    const auto snapped = planner.snap(p);
    if (!snapped) throw InputError(graph_path.string(), std::nullopt, text, "no corridor to snap this point to");
    routing::Place place = routing::Place::on_corridor(snapped->corridor, snapped->offset);
    place.point = *snapped;
    return place;
  }
  throw InputError(graph_path.string(), std::nullopt, text, "no node has this id (give a node id or X,Y in metres)");
}

Json place_json(const routing::Planner& planner, const routing::Place& place) {
  Json json;
  if (place.is_node()) {
    json["node"] = planner.topology().node_id(place.node);
    return json;
  }
  const model::Vec2 p = planner.topology().point_at(place.point.corridor, place.point.offset);
  json["x"] = p.x();
  json["y"] = p.y();
  json["corridor"] = planner.topology().corridor(place.point.corridor).id;
  json["offset_m"] = place.point.offset;
  json["snap_distance_m"] = place.point.distance;
  return json;
}

Json route_json(const routing::Planner& planner, const routing::Route& route,
                const std::vector<routing::Instruction>& instructions) {
  const model::Topology& topology = planner.topology();
  Json json;
  json["length_m"] = route.length_m;
  json["cost"] = route.cost;
  Json nodes = Json::array(), corridors = Json::array(), steps = Json::array();
  if (route.from.is_node()) nodes.push_back(topology.node_id(route.from.node));
  for (std::size_t i = 0; i < route.steps.size(); ++i) {
    const routing::Step& step = route.steps[i];
    const model::DirectedCorridor& c = topology.corridor(step.corridor);
    const bool reaches_end = i + 1 < route.steps.size() || route.to.is_node();
    if (reaches_end) nodes.push_back(topology.node_id(c.to));
    corridors.push_back(Json{{"id", c.id},
                             {"corridor", routing::corridor_name(planner, step.corridor)},
                             {"from", topology.node_id(c.from)},
                             {"to", topology.node_id(c.to)},
                             {"length_m", step.length_m},
                             {"turn_deg", step.turn_deg},
                             {"from_offset_m", step.from_offset},
                             {"to_offset_m", step.to_offset},
                             {"vertical", planner.vertical(step.corridor)}});
  }
  for (const routing::Instruction& instruction : instructions) {
    steps.push_back(Json{{"action", action_name(instruction.action)},
                         {"node", instruction.node == model::kNone ? Json(nullptr) : Json(topology.node_id(instruction.node))},
                         {"after_m", instruction.after_m},
                         {"at_m", instruction.at_m},
                         {"angle_deg", instruction.angle_deg},
                         {"junctions", instruction.junctions},
                         {"text", instruction.text}});
  }
  json["nodes"] = std::move(nodes);
  json["corridors"] = std::move(corridors);
  json["instructions"] = std::move(steps);
  return json;
}

std::vector<std::string> route_lines(const routing::Route& route, const std::vector<routing::Instruction>& instructions) {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < instructions.size(); ++i)
    lines.push_back("  " + std::to_string(i + 1) + ". " + instructions[i].text);
  lines.push_back("total: " + format_fixed(route.length_m, 1) + " m");
  return lines;
}

Registration register_route(CLI::App& app, const Context& context) {
  return register_command<RouteCommandOptions>(
      app, context, "route", "Plan the shortest route between two nodes or points; print instructions at decision points",
      [](CLI::App& sub, RouteCommandOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("--from", o.from, "start: a node id, or X,Y in metres (snapped to the nearest corridor)")->required();
        sub.add_option("--to", o.to, "goal: a node id, or X,Y in metres (snapped to the nearest corridor)")->required();
        o.route.declare(sub);
        sub.add_flag("--json", o.json, "print the route as JSON");
      },
      run_route);
}

}  // namespace routegraph::cli
