// Reads a route graph file (native .rgx or GeoJSON), runs every built-in validation check and
// prints the issues, one per line: severity, check id, element, message.
//
// Usage: example_validate_graph [graph-file]   (default: graphs/office-floor.rgx of the source
//        tree). Exit 0 when the file was read and checked (whatever the issues), 1 when it
//        could not be read.
#include <cstdio>
#include <exception>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/validation/validate.hpp"

#ifndef ROUTEGRAPH_EXAMPLE_GRAPH
#define ROUTEGRAPH_EXAMPLE_GRAPH "graphs/office-floor.rgx"
#endif

using namespace routegraph;

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: example_validate_graph [graph-file]\n");
    return 2;
  }
  const std::string path = argc == 2 ? argv[1] : ROUTEGRAPH_EXAMPLE_GRAPH;
  try {
    const model::Graph graph = io::read_graph(path);
    const validation::Report report = validation::validate(graph);
    for (const validation::Issue& issue : report.issues)
      std::printf("%-7s %-34s %-28s %s\n", std::string(validation::to_string(issue.severity)).c_str(),
                  issue.check_id.c_str(), issue.element_id.empty() ? "-" : issue.element_id.c_str(),
                  issue.message.c_str());
    std::printf("%s: %zu nodes, %zu corridors; %zu checks: %zu errors, %zu warnings, %zu infos\n", path.c_str(),
                graph.nodes.size(), graph.corridors.size(), report.checks_run.size(), report.errors,
                report.warnings, report.infos);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_validate_graph: %s\n", e.what());
    return 1;
  }
}
