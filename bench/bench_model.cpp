// Benchmarks of the graph core: Topology construction on grids, validation of the reference
// graphs and of a big grid, native XML and GeoJSON read and write of a big grid.
//
// Run: build-bench/bench/bench_model [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "grid.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

namespace {

using routegraph::bench::grid_side_for_junctions;
using routegraph::bench::make_grid;
namespace model = routegraph::model;
namespace io = routegraph::io;

// Grids are built once per size and kept: building the Graph is not what is measured.
const model::Graph& grid(std::size_t k) {
  static std::map<std::size_t, model::Graph> cache;
  auto it = cache.find(k);
  if (it == cache.end()) it = cache.emplace(k, make_grid(k)).first;
  return it->second;
}

struct TopologySize {
  std::size_t nodes = 0, directed = 0, junctions = 0, turn_junctions = 0;
  explicit TopologySize(const model::Topology& topology)
      : nodes(topology.node_count()), directed(topology.corridors().size()),
        junctions(topology.junction_count()), turn_junctions(topology.turn_junction_count()) {}
  TopologySize() = default;
  void report(benchmark::State& state) const {
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["directed"] = static_cast<double>(directed);
    state.counters["junctions"] = static_cast<double>(junctions);
    state.counters["turn_junctions"] = static_cast<double>(turn_junctions);
  }
};

// Builds the Topology of `graph` once per iteration; reports and returns its size.
TopologySize build_topologies(benchmark::State& state, const model::Graph& graph) {
  TopologySize size;
  for (auto _ : state) {
    model::Topology topology(graph);
    benchmark::DoNotOptimize(topology.junctions().data());
    size = TopologySize(topology);
  }
  size.report(state);
  return size;
}

// Argument: wanted number of ordinary junctions; the grid side is chosen to come nearest.
// items/s: junctions (ordinary and turn) built per second.
void BM_TopologyBuild(benchmark::State& state) {
  const TopologySize size = build_topologies(state, grid(grid_side_for_junctions(static_cast<std::size_t>(state.range(0)))));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(size.junctions + size.turn_junctions));
}
BENCHMARK(BM_TopologyBuild)->Arg(1'000)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TopologyBuild)->Arg(1'000'000)->Iterations(3)->Unit(benchmark::kMillisecond);

// The other engineer's case: a 1e5-node grid (316 x 316, about 1.2e6 junctions).
void BM_TopologyBuildGridSide(benchmark::State& state) {
  build_topologies(state, grid(static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(BM_TopologyBuildGridSide)->Arg(316)->Iterations(3)->Unit(benchmark::kMillisecond);

std::filesystem::path reference_graph(const std::string& name) {
  return std::filesystem::path(ROUTEGRAPH_SOURCE_DIR) / "graphs" / name;
}

// Every built-in check on `graph`, counting issues, nodes and corridors.
void run_validation(benchmark::State& state, const model::Graph& graph) {
  const routegraph::validation::Registry registry = routegraph::validation::builtin_registry();
  std::size_t issues = 0;
  for (auto _ : state) {
    const auto report = routegraph::validation::validate(graph, registry);
    issues = report.issues.size();
    benchmark::DoNotOptimize(issues);
  }
  state.counters["issues"] = static_cast<double>(issues);
  state.counters["nodes"] = static_cast<double>(graph.nodes.size());
  state.counters["corridors"] = static_cast<double>(graph.corridors.size());
}

// Every built-in check on one reference graph (graph read once, outside the timing).
void BM_ValidateReference(benchmark::State& state, const std::string& name) {
  const std::filesystem::path path = reference_graph(name);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("missing " + path.string()).c_str());
    return;
  }
  run_validation(state, io::read_graph(path));
}
BENCHMARK_CAPTURE(BM_ValidateReference, campus, std::string("campus.rgx"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ValidateReference, office_floor, std::string("office-floor.rgx"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ValidateReference, symmetric_wing, std::string("symmetric-wing.rgx"))
    ->Unit(benchmark::kMicrosecond);

// Every built-in check on a k x k grid (argument: k).
void BM_ValidateGrid(benchmark::State& state) {
  run_validation(state, grid(static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(BM_ValidateGrid)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateGrid)->Arg(100)->Iterations(3)->Unit(benchmark::kMillisecond);

// Native XML of a k x k grid: serialise, and parse the text back (argument: k).
void BM_NativeWrite(benchmark::State& state) {
  const model::Graph& graph = grid(static_cast<std::size_t>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = io::write_native(graph);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
  state.counters["nodes"] = static_cast<double>(graph.nodes.size());
}
BENCHMARK(BM_NativeWrite)->Arg(316)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_NativeRead(benchmark::State& state) {
  const std::string text = io::write_native(grid(static_cast<std::size_t>(state.range(0))));
  std::size_t nodes = 0;
  for (auto _ : state) {
    const model::Graph graph = io::parse_native(text, "grid.rgx");
    nodes = graph.nodes.size();
    benchmark::DoNotOptimize(nodes);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_NativeRead)->Arg(316)->Iterations(3)->Unit(benchmark::kMillisecond);

// GeoJSON of the same grid, geo-referenced at 48 N, 11 E (GeoJSON needs an origin).
std::string grid_geojson(std::size_t k) {
  model::Graph graph = grid(k);
  graph.origin = model::GeoOrigin{48.0, 11.0, 0.0};
  return io::write_geojson(graph);
}

void BM_GeojsonWrite(benchmark::State& state) {
  model::Graph graph = grid(static_cast<std::size_t>(state.range(0)));
  graph.origin = model::GeoOrigin{48.0, 11.0, 0.0};
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = io::write_geojson(graph);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_GeojsonWrite)->Arg(316)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_GeojsonRead(benchmark::State& state) {
  const std::string text = grid_geojson(static_cast<std::size_t>(state.range(0)));
  std::size_t nodes = 0;
  for (auto _ : state) {
    const model::Graph graph = io::parse_geojson(text, "grid.geojson");
    nodes = graph.nodes.size();
    benchmark::DoNotOptimize(nodes);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_GeojsonRead)->Arg(316)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
