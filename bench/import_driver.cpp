// Times one whole import through importers/registry (not a Google Benchmark: the point is the
// wall time and peak memory of one run, measured with /usr/bin/time -v), without the CLI's
// validation and writing.
// Usage: import_driver KIND INPUT   prints the graph's counts and the wall seconds of the import.
#include <chrono>
#include <cstdio>
#include <exception>

#include "routegraph/importers/registry/registry.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: import_driver KIND INPUT (kinds: %s)\n", routegraph::importers::importer_names().c_str());
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const auto result = routegraph::importers::import_file(argv[1], argv[2]);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s %s: %zu nodes, %zu corridors, %.3f s\n", argv[1], argv[2], result.graph.nodes.size(),
                result.graph.corridors.size(), seconds);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "import_driver: %s\n", e.what());
    return 1;
  }
}
