// routegraph info GRAPH [--json]: a summary of a graph (sizes, length, connectivity, frame).
#include <iostream>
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

Json origin_json(const model::Graph& graph) {
  if (!graph.origin) return nullptr;
  return Json{{"lat", graph.origin->lat}, {"lon", graph.origin->lon}, {"alt", graph.origin->alt}};
}

int run_info(const InfoOptions& options, const Context&) {
  const model::Graph graph = load_graph(options.graph);
  const Summary s = summarise(graph);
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
