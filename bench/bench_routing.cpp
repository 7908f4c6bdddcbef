// Route queries on a synthetic grid of about 10^6 junctions (issue 15: well under Nav2's 44 ms
// per query on a 1M-node graph), and what streaming adds per sample to the localizer.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>

#include "grid.hpp"
#include "routegraph/drives/incremental.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/model/corridor_index.hpp"
#include "routegraph/routing/planner.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace rg = routegraph;

namespace {

struct Grid {
  rg::model::Graph graph;
  rg::model::Topology topology;
  explicit Grid(std::size_t k) : graph(rg::bench::make_grid(k)), topology(graph) {}
};

const Grid& million_junctions() {
  static const Grid grid(rg::bench::grid_side_for_junctions(1'000'000));
  return grid;
}

// Random node pairs, the same for every run. Arg 1: A*, 0: Dijkstra.
void BM_RouteQueryGrid(benchmark::State& state) {
  const Grid& grid = million_junctions();
  rg::routing::RouteOptions options;
  options.use_heuristic = state.range(0) != 0;
  options.turn_penalty_m_per_deg = state.range(1) / 100.0;
  const rg::routing::Planner planner(grid.graph, grid.topology, options);
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<rg::model::NodeIndex> node(0, static_cast<rg::model::NodeIndex>(grid.topology.node_count() - 1));
  std::size_t settled = 0, queries = 0;
  for (auto _ : state) {
    const auto route = planner.plan(rg::routing::Place::at_node(node(rng)), rg::routing::Place::at_node(node(rng)));
    benchmark::DoNotOptimize(route);
    settled += route ? route->settled : 0;
    ++queries;
  }
  state.counters["junctions"] = static_cast<double>(grid.topology.junction_count());
  state.counters["settled/query"] = static_cast<double>(settled) / static_cast<double>(queries);
}
BENCHMARK(BM_RouteQueryGrid)->ArgNames({"astar", "penalty_cm_per_deg"})->Args({1, 0})->Args({0, 0})->Args({1, 5})
    ->Unit(benchmark::kMillisecond);

void BM_SnapGrid(benchmark::State& state) {
  const Grid& grid = million_junctions();
  const rg::model::CorridorIndex index(grid.topology);
  std::mt19937_64 rng(7);
  const double side = 10.0 * static_cast<double>(rg::bench::grid_side_for_junctions(1'000'000) - 1);
  std::uniform_real_distribution<double> coord(0.0, side);
  for (auto _ : state) benchmark::DoNotOptimize(index.nearest({coord(rng), coord(rng)}));
}
BENCHMARK(BM_SnapGrid)->Unit(benchmark::kMicrosecond);

// A simulated campus drive as CSV lines.
struct CampusDrive {
  rg::model::Graph graph = rg::io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/campus.rgx");
  rg::model::Topology topology{graph};
  std::vector<std::string> lines;
  CampusDrive() {
    const auto legs = rg::simulation::random_walk(topology, 1500.0, 7);
    const auto sim = rg::simulation::simulate(topology, legs, {}, {}, 3);
    std::ostringstream csv;
    rg::drives::write_csv(sim.drive, csv);
    std::istringstream in(csv.str());
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
};

const CampusDrive& campus() {
  static const CampusDrive drive;
  return drive;
}

// Per sample, Arg 0: the localizer alone (samples parsed beforehand); Arg 1: what
// `localize --stream` does, i.e. parse the line, add, estimate, 3 alternatives, format a line.
void BM_StreamSample(benchmark::State& state) {
  const CampusDrive& drive = campus();
  const bool stream = state.range(0) != 0;
  std::vector<rg::drives::Sample> parsed;
  {
    rg::drives::IncrementalReader reader("<bench>");
    for (const auto& line : drive.lines) reader.add_line(line, parsed);
  }
  std::size_t samples = 0;
  double slowest = 0.0;  // seconds, the slowest single line (stream) or sample
  char buffer[512];
  for (auto _ : state) {
    rg::localization::RouteLocalizer localizer(drive.topology);
    rg::drives::IncrementalReader reader("<bench>");
    std::vector<rg::drives::Sample> out;
    const auto start = std::chrono::steady_clock::now();
    if (stream) {
      for (const auto& line : drive.lines) {
        const auto line_start = std::chrono::steady_clock::now();
        out.clear();
        reader.add_line(line, out);
        for (const auto& sample : out) {
          localizer.add(sample);
          const auto estimate = localizer.estimate();
          if (!estimate) continue;
          const auto others = localizer.alternatives(3);
          int n = std::snprintf(buffer, sizeof buffer, "{\"t\":%.3f,\"offset_m\":%.3f,\"confidence\":%.4f", sample.t,
                                estimate->offset, estimate->confidence);
          for (const auto& e : others)
            n += std::snprintf(buffer + n, sizeof buffer - static_cast<std::size_t>(n), ",{%.3f}", e.confidence);
          benchmark::DoNotOptimize(n);
        }
        slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - line_start).count());
      }
    } else {
      for (const auto& sample : parsed) {
        const auto sample_start = std::chrono::steady_clock::now();
        localizer.add(sample);
        slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - sample_start).count());
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(seconds / static_cast<double>(parsed.size()));
    samples += parsed.size();
  }
  state.counters["samples"] = static_cast<double>(parsed.size());
  state.counters["slowest_us"] = slowest * 1e6;
}
BENCHMARK(BM_StreamSample)->ArgName("stream")->Arg(0)->Arg(1)->UseManualTime()->Iterations(3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
