// Writes the benchmark grid (bench/grid.hpp) as a graph file, for timing whole commands on it
// (`routegraph info`, `validate`, `convert`) with /usr/bin/time (docs/performance.md).
// Usage: grid_driver K FILE   K x K nodes 10 m apart, two-way corridors 2 m wide; the format
//                             follows FILE's extension (.rgx native, .geojson GeoJSON). The grid
//                             is geo-referenced at 48 N, 11 E so that GeoJSON can hold it.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "grid.hpp"
#include "routegraph/io/formats.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: grid_driver K FILE\n");
    return 2;
  }
  const long k = std::strtol(argv[1], nullptr, 10);
  if (k < 1) {
    std::fprintf(stderr, "grid_driver: K must be a positive integer, not '%s'\n", argv[1]);
    return 2;
  }
  try {
    routegraph::model::Graph graph = routegraph::bench::make_grid(static_cast<std::size_t>(k));
    graph.origin = routegraph::model::GeoOrigin{48.0, 11.0, 0.0};
    routegraph::io::write_graph(graph, argv[2]);
    std::printf("%s: %zu nodes, %zu corridors\n", argv[2], graph.nodes.size(), graph.corridors.size());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "grid_driver: %s\n", error.what());
    return 1;
  }
  return 0;
}
