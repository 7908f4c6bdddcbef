// Times Topology construction on a k x k grid (not a Google Benchmark: a tiny program that
// bench/topology-before-after.sh compiles against two versions of core/model/src/topology.cpp).
// Usage: topology_build_driver K REPEATS -> one line per repeat, wall and CPU seconds.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "grid.hpp"
#include "routegraph/model/topology.hpp"

int main(int argc, char** argv) {
  const std::size_t k = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 316;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const auto graph = routegraph::bench::make_grid(k);
  for (int r = 0; r < repeats; ++r) {
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    const routegraph::model::Topology topology(graph);
    const std::clock_t cpu1 = std::clock();
    const auto wall1 = std::chrono::steady_clock::now();
    std::printf("k=%zu nodes=%zu directed=%zu junctions=%zu turn=%zu wall_s=%.3f cpu_s=%.3f\n", k,
                topology.node_count(), topology.corridors().size(), topology.junction_count(),
                topology.turn_junction_count(), std::chrono::duration<double>(wall1 - wall0).count(),
                static_cast<double>(cpu1 - cpu0) / CLOCKS_PER_SEC);
  }
}
