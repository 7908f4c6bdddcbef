// Small whole-program drivers for instruction counts of the graph readers, writer and the
// ambiguity analysis (scripts/count-instructions.sh; docs/performance.md, issue 18). Public API
// only, so the same file builds against older commits for before/after figures.
// Usage: io_driver read FILE         reads a graph (native or GeoJSON by extension)
//        io_driver write FILE N      reads it, then writes it as native XML N times
//        io_driver ambiguity FILE    reads it, builds the Topology, runs analyse_ambiguity
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/ambiguity.hpp"

int main(int argc, char** argv) {
  namespace rg = routegraph;
  if (argc < 3) {
    std::fprintf(stderr, "usage: io_driver read|write|ambiguity FILE [N]\n");
    return 2;
  }
  try {
    const rg::model::Graph graph = rg::io::read_graph(argv[2]);
    std::printf("%zu nodes, %zu corridors\n", graph.nodes.size(), graph.corridors.size());
    if (std::strcmp(argv[1], "write") == 0) {
      std::size_t bytes = 0;
      for (long i = 0, n = argc > 3 ? std::strtol(argv[3], nullptr, 10) : 1; i < n; ++i)
        bytes += rg::io::write_native(graph).size();
      std::printf("%zu bytes written\n", bytes);
    } else if (std::strcmp(argv[1], "ambiguity") == 0) {
      const rg::model::Topology topology(graph);
      const auto result = rg::validation::analyse_ambiguity(topology, rg::validation::AmbiguityOptions{});
      std::printf("%zu junctions, %zu groups, %zu crowded\n", result.junctions, result.groups.size(), result.crowded);
    } else if (std::strcmp(argv[1], "read") != 0) {
      std::fprintf(stderr, "io_driver: unknown mode '%s'\n", argv[1]);
      return 2;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "io_driver: %s\n", error.what());
    return 1;
  }
  return 0;
}
