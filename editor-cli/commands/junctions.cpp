// routegraph junctions GRAPH [--json] [--turns]: the junctions (corner signatures) of a graph.
#include <iostream>

#include "commands/commands.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::cli {
namespace {

struct JunctionsOptions {
  std::string graph;
  bool json = false;
  bool turns = false;  // include turn-junctions
};

// One table row; columns: junction, node, in, out, angle_deg, out_length_m, turn.
using Row = std::vector<std::string>;

// Aligned columns, numbers (angle, length) right-aligned, the last column not padded.
void print_table(const std::vector<Row>& rows) {
  const Row header{"junction", "node", "in", "out", "angle_deg", "out_length_m", "turn"};
  std::vector<std::size_t> widths(header.size(), 0);
  const auto widen = [&](const Row& row) {
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  };
  widen(header);
  for (const Row& row : rows) widen(row);
  const auto print_row = [&](const Row& row) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      std::string cell = row[i];
      const bool numeric = (i == 4 || i == 5);
      if (numeric) cell.insert(0, widths[i] - cell.size(), ' ');
      else if (i + 1 < row.size()) cell.resize(widths[i], ' ');
      line += cell + (i + 1 < row.size() ? "  " : "");
    }
    std::cout << line << '\n';
  };
  print_row(header);
  for (const Row& row : rows) print_row(row);
}

int run_junctions(const JunctionsOptions& options, const Context&) {
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  Json list = Json::array();
  std::vector<Row> rows;
  for (model::JunctionIndex j = 0; j < topology.junctions().size(); ++j) {
    const model::Junction& junction = topology.junction(j);
    if (junction.turn && !options.turns) continue;
    const std::string label = topology.junction_label(j);
    const std::string& node = topology.node_id(junction.node);
    const std::string& in = topology.corridor(junction.in).id;
    const std::string& out = topology.corridor(junction.out).id;
    if (options.json) {
      list.push_back({{"label", label}, {"node", node}, {"in", in}, {"out", out},
                      {"angle_deg", junction.angle_deg}, {"out_length_m", junction.out_length},
                      {"turn", junction.turn}});
    } else {
      rows.push_back({label, node, in, out, format_fixed(junction.angle_deg, 1),
                      format_fixed(junction.out_length, 2), junction.turn ? "turn" : "-"});
    }
  }
  if (options.json) {
    print_json(Json{{"junctions", list},
                    {"count", list.size()},
                    {"ordinary", topology.junction_count()},
                    {"turn_junctions", topology.turn_junction_count()}});
  } else {
    print_table(rows);
  }
  return kExitOk;
}

}  // namespace

Registration register_junctions(CLI::App& app, const Context& context) {
  return register_command<JunctionsOptions>(
      app, context, "junctions",
      "List junctions (in corridor, node, out corridor) with turn angle and outgoing length",
      [](CLI::App& sub, JunctionsOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_flag("--json", o.json, "print a JSON object instead of a table");
        sub.add_flag("--turns", o.turns, "include turn-junctions (U-turns into the reverse corridor)");
      },
      run_junctions);
}

}  // namespace routegraph::cli
