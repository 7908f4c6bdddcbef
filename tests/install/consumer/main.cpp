// Uses the installed RouteGraph: reads a graph, derives its junctions, validates it.
#include <iostream>

#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const auto graph = routegraph::io::read_graph(argv[1]);
  const routegraph::model::Topology topology(graph);
  const auto report = routegraph::validation::validate(graph);
  std::cout << topology.node_count() << " nodes, " << topology.junction_count() << " junctions, "
            << report.errors << " errors\n";
  return topology.junction_count() > 0 && !report.has_errors() ? 0 : 1;
}
