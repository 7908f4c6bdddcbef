// routegraph info GRAPH [--json]: a summary of a graph (sizes, length, connectivity, frame,
// and per level for multi-storey graphs).
#include <algorithm>
#include <iostream>
#include <map>
#include <numeric>

#include "commands/commands.hpp"
#include "routegraph/model/disjoint_sets.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::cli {
namespace {

struct InfoOptions {
  std::string graph;
  bool json = false;
};

// Weakly connected components of the topology (isolated nodes count as one each).
std::size_t weak_components(const model::Topology& topology) {
  model::DisjointSets sets(topology.node_count());
  std::size_t components = topology.node_count();
  for (const model::DirectedCorridor& c : topology.corridors()) components -= sets.unite(c.from, c.to) ? 1 : 0;
  return components;
}

struct Summary {
  std::size_t nodes = 0, physical = 0, directed = 0, oneway = 0, junctions = 0, turns = 0, components = 0;
  double total_length_m = 0.0;  // over physical corridors that the topology could place
};

Summary summarise(const model::Graph& graph) {
  const model::Topology topology(graph);
  Summary s;
  s.nodes = graph.nodes.size();
  s.physical = graph.corridors.size();
  s.directed = topology.corridors().size();
  for (const auto& c : graph.corridors) s.oneway += c.oneway ? 1 : 0;
  s.junctions = topology.junction_count();
  s.turns = topology.turn_junction_count();
  s.components = weak_components(topology);
  for (const model::DirectedCorridor& c : topology.corridors())
    if (c.forward) s.total_length_m += c.length;
  return s;
}

// One level: its nodes, the corridors with both ends on it and their length.
struct LevelSummary {
  std::string id;
  std::optional<double> elevation;
  std::optional<std::string> name;
  std::size_t nodes = 0, corridors = 0;
  double length_m = 0.0;
};

struct LevelsSummary {
  std::vector<LevelSummary> levels;  // declared first, then those only nodes name
  std::size_t vertical = 0;          // corridors between levels (or declared vertical)
  std::map<std::string, std::size_t> vertical_by_kind;
  double vertical_length_m = 0.0;
};

LevelsSummary summarise_levels(const model::Graph& graph) {
  LevelsSummary out;
  std::map<std::string, std::size_t> index;
  auto level = [&](const std::string& id) -> LevelSummary& {
    auto [it, fresh] = index.try_emplace(id, out.levels.size());
    if (fresh) out.levels.push_back({id, std::nullopt, std::nullopt});
    return out.levels[it->second];
  };
  for (const model::Level& l : graph.levels) {
    LevelSummary& entry = level(l.id);
    entry.elevation = l.elevation;
    entry.name = l.name;
  }
  for (const model::Node& n : graph.nodes)
    if (n.level) ++level(*n.level).nodes;
  // Multi-storey graphs only (levels declared, or nodes on two or more): a one-floor graph
  // whose nodes carry its floor's label prints what it always printed.
  if (graph.levels.empty() && out.levels.size() < 2) out.levels.clear();
  if (out.levels.empty()) return out;
  const model::Topology topology(graph);
  for (const model::DirectedCorridor& d : topology.corridors()) {
    if (!d.forward) continue;
    const model::Corridor& c = graph.corridors[d.corridor];
    const auto& a = graph.nodes[d.from].level;
    const auto& b = graph.nodes[d.to].level;
    if (c.vertical || (a && b && *a != *b)) {
      ++out.vertical;
      ++out.vertical_by_kind[c.vertical ? model::to_string(c.vertical->kind) : "other"];
      out.vertical_length_m += d.length;
    } else if (a && a == b) {
      LevelSummary& entry = level(*a);
      ++entry.corridors;
      entry.length_m += d.length;
    }
  }
  return out;
}

Json levels_json(const LevelsSummary& levels) {
  Json list = Json::array();
  for (const LevelSummary& l : levels.levels) {
    Json entry{{"id", l.id}};
    entry["elevation_m"] = l.elevation ? Json(*l.elevation) : Json(nullptr);
    entry["name"] = l.name ? Json(*l.name) : Json(nullptr);
    entry["nodes"] = l.nodes;
    entry["corridors"] = l.corridors;
    entry["length_m"] = l.length_m;
    list.push_back(std::move(entry));
  }
  return list;
}

Json origin_json(const model::Graph& graph) {
  if (!graph.origin) return nullptr;
  return Json{{"lat", graph.origin->lat}, {"lon", graph.origin->lon}, {"alt", graph.origin->alt}};
}

int run_info(const InfoOptions& options, const Context&) {
  const model::Graph graph = load_graph(options.graph);
  const Summary s = summarise(graph);
  const LevelsSummary levels = summarise_levels(graph);
  if (options.json) {
    Json json;
    json["name"] = graph.name;
    json["nodes"] = s.nodes;
    json["corridors"] = s.directed;
    json["physical_corridors"] = s.physical;
    json["oneway_corridors"] = s.oneway;
    json["junctions"] = s.junctions;
    json["turn_junctions"] = s.turns;
    json["total_length_m"] = s.total_length_m;
    json["components"] = s.components;
    json["georeferenced"] = graph.origin.has_value();
    json["origin"] = origin_json(graph);
    if (!levels.levels.empty()) {  // multi-storey graphs only: other outputs stay as they were
      json["levels"] = levels_json(levels);
      json["vertical_links"] = {{"corridors", levels.vertical}, {"by_kind", levels.vertical_by_kind},
                                {"length_m", levels.vertical_length_m}};
    }
    print_json(json);
    return kExitOk;
  }
  std::cout << "graph:          " << (graph.name.empty() ? "(unnamed)" : graph.name) << '\n'
            << "nodes:          " << s.nodes << '\n'
            << "corridors:      " << s.physical << " physical (" << s.oneway << " one-way), " << s.directed
            << " directed\n"
            << "junctions:      " << s.junctions << " (+ " << s.turns << " turn-junctions)\n"
            << "total length:   " << format_fixed(s.total_length_m, 2) << " m\n"
            << "components:     " << s.components << " (weakly connected)\n"
            << "origin:         ";
  if (graph.origin)
    std::cout << "lat " << format_fixed(graph.origin->lat, 7) << ", lon " << format_fixed(graph.origin->lon, 7)
              << ", alt " << format_fixed(graph.origin->alt, 2) << " m\n";
  else
    std::cout << "none (local frame only)\n";
  if (!levels.levels.empty()) {
    std::cout << "levels:         " << levels.levels.size() << '\n';
    for (const LevelSummary& l : levels.levels)
      std::cout << "  level " << l.id << (l.elevation ? " (" + format_fixed(*l.elevation, 2) + " m)" : std::string()) << ": "
                << l.nodes << " nodes, " << l.corridors << " corridors, " << format_fixed(l.length_m, 2) << " m\n";
    std::cout << "vertical links: " << levels.vertical;
    std::string sep = " (";
    for (const auto& [kind, count] : levels.vertical_by_kind) std::cout << sep << count << " " << kind, sep = ", ";
    std::cout << (levels.vertical_by_kind.empty() ? "" : ")") << ", " << format_fixed(levels.vertical_length_m, 2) << " m\n";
  }
  return kExitOk;
}

}  // namespace

Registration register_info(CLI::App& app, const Context& context) {
  return register_command<InfoOptions>(
      app, context, "info", "Print a summary of a graph: sizes, total length, connectivity, origin",
      [](CLI::App& sub, InfoOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_flag("--json", o.json, "print a JSON object instead of text");
      },
      run_info);
}

}  // namespace routegraph::cli
