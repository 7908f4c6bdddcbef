// Benchmarks of the localization engines: samples per second on recorded and simulated drives,
// time per corner update against the number of junctions (synthetic grids), and memory per
// junction (Topology + localizer state, from glibc mallinfo2 deltas).
//
// Run: build-bench/bench/bench_localization [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <tuple>

#include "grid.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/engine.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace {

namespace model = routegraph::model;
namespace drives = routegraph::drives;
namespace localization = routegraph::localization;
namespace simulation = routegraph::simulation;
using routegraph::bench::grid_side_for_junctions;
using routegraph::bench::make_grid;
using routegraph::bench::staircase_route;

constexpr double kRobotRateHz = 31.25;  // the paper's 32 ms sampling period

// A graph, its topology and a drive on it, built once per process.
struct Scenario {
  model::Graph graph;
  std::unique_ptr<model::Topology> topology;
  drives::Drive drive;
  std::string skip;  // non-empty: the scenario's data is missing
};

std::filesystem::path campus_path() { return std::filesystem::path(ROUTEGRAPH_SOURCE_DIR) / "graphs" / "campus.rgx"; }

Scenario load_campus() {
  Scenario s;
  if (!std::filesystem::exists(campus_path())) {
    s.skip = "missing " + campus_path().string();
    return s;
  }
  s.graph = routegraph::io::read_graph(campus_path());
  s.topology = std::make_unique<model::Topology>(s.graph);
  return s;
}

// The raw-odometry MIT CSAIL drive, localized on the campus graph (the wrong building: this
// measures speed, not accuracy).
const Scenario& mit_on_campus() {
  static const Scenario scenario = [] {
    Scenario s = load_campus();
    const std::filesystem::path drive = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives" / "mit-csail.clf";
    if (!std::filesystem::exists(drive)) s.skip = "missing " + drive.string();
    if (s.skip.empty()) s.drive = drives::read_drive(drive);
    return s;
  }();
  return scenario;
}

// A simulated 1.5 km random walk on the campus graph (like `routegraph simulate graphs/campus.rgx
// --random-walk 1500 --seed 3`), default odometry error.
const Scenario& simulated_on_campus() {
  static const Scenario scenario = [] {
    Scenario s = load_campus();
    if (!s.skip.empty()) return s;
    const auto legs = simulation::random_walk(*s.topology, 1500.0, 3);
    s.drive = simulation::simulate(*s.topology, legs, simulation::RobotOptions{}, simulation::OdometryError{}, 3).drive;
    return s;
  }();
  return scenario;
}

// A k x k grid (k chosen for about `junctions` ordinary junctions) and a staircase drive of up
// to 24 corridors across it: a corner at every node.
const Scenario& grid_scenario(std::size_t junctions) {
  static std::map<std::size_t, std::unique_ptr<Scenario>> cache;
  auto& slot = cache[junctions];
  if (!slot) {
    slot = std::make_unique<Scenario>();
    const std::size_t k = grid_side_for_junctions(junctions);
    slot->graph = make_grid(k);
    slot->topology = std::make_unique<model::Topology>(slot->graph);
    const auto legs = simulation::route_through(*slot->topology, staircase_route(k, 24));
    slot->drive = simulation::simulate(*slot->topology, legs, simulation::RobotOptions{}, simulation::OdometryError{}, 1).drive;
  }
  return *slot;
}

// CPU seconds of this thread: the machine is shared, wall time would count other people's work.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Streaming localization of a whole drive per iteration; items/s = samples per second.
// with_estimate: also query estimate() after every sample, as `routegraph localize` does.
void localize_drive(benchmark::State& state, const Scenario& scenario, bool with_estimate) {
  if (!scenario.skip.empty()) {
    state.SkipWithError(scenario.skip.c_str());
    return;
  }
  std::size_t corners = 0, localized = 0;
  for (auto _ : state) {
    localization::RouteLocalizer localizer(*scenario.topology);
    localized = 0;
    for (const drives::Sample& sample : scenario.drive.samples) {
      localizer.add(sample);
      if (with_estimate) {
        const std::optional<localization::Estimate> estimate = localizer.estimate();
        if (estimate && estimate->confidence >= localizer.options().confident) ++localized;
        benchmark::DoNotOptimize(estimate);
      }
    }
    corners = localizer.corners_used();
  }
  const auto samples = static_cast<double>(scenario.drive.samples.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(scenario.drive.samples.size()));
  state.counters["samples"] = samples;
  state.counters["corners"] = static_cast<double>(corners);
  state.counters["junctions"] = static_cast<double>(scenario.topology->junctions().size());
  if (with_estimate) state.counters["localized_samples"] = static_cast<double>(localized);
  // Real-time factor against the robot's 31.25 Hz: (samples / s) / 31.25.
  state.counters["x_realtime"] =
      benchmark::Counter(samples * static_cast<double>(state.iterations()) / kRobotRateHz, benchmark::Counter::kIsRate);
}

void BM_LocalizeMitCsailOnCampus(benchmark::State& state) { localize_drive(state, mit_on_campus(), state.range(0) != 0); }
BENCHMARK(BM_LocalizeMitCsailOnCampus)->ArgName("estimate")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_LocalizeSimulatedCampus(benchmark::State& state) {
  localize_drive(state, simulated_on_campus(), state.range(0) != 0);
}
BENCHMARK(BM_LocalizeSimulatedCampus)->ArgName("estimate")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The three engines (`--engine`) on recorded drives of the buildings themselves, estimate()
// after every sample as `localize` and `check` do, on graphs drawn by hand (not made from these
// drives): the MIT CSAIL raw b21 log on graphs/csail-authored.rgx and the Freiburg campus
// corrected log (exact odometry) on graphs/freiburg-campus-authored.rgx. x_realtime: seconds of drive per second of CPU (drive_s:
// the drive's duration).
const Scenario& recorded(const std::string& graph, const std::string& drive) {
  static std::map<std::string, std::unique_ptr<Scenario>> cache;
  auto& slot = cache[graph + drive];
  if (!slot) {
    slot = std::make_unique<Scenario>();
    const auto graph_path = std::filesystem::path(ROUTEGRAPH_SOURCE_DIR) / "graphs" / graph;
    const auto drive_path = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives" / drive;
    for (const auto& path : {graph_path, drive_path})
      if (!std::filesystem::exists(path)) slot->skip = "missing " + path.string();
    if (slot->skip.empty()) {
      slot->graph = routegraph::io::read_graph(graph_path);
      slot->topology = std::make_unique<model::Topology>(slot->graph);
      slot->drive = drives::read_drive(drive_path);
    }
  }
  return *slot;
}

void engine_on_drive(benchmark::State& state, const Scenario& scenario) {
  if (!scenario.skip.empty()) {
    state.SkipWithError(scenario.skip.c_str());
    return;
  }
  const auto engine = static_cast<localization::Engine>(state.range(0));
  std::size_t localized = 0;
  for (auto _ : state) {
    localization::EngineLocalizer localizer(engine, *scenario.topology);
    localized = 0;
    for (const drives::Sample& sample : scenario.drive.samples) {
      localizer.add(sample);
      const auto estimate = localizer.estimate();
      if (estimate && estimate->confidence >= localizer.confident()) ++localized;
      benchmark::DoNotOptimize(estimate);
    }
  }
  const auto& samples = scenario.drive.samples;
  state.SetLabel(localization::engine_name(engine));
  state.counters["samples"] = static_cast<double>(samples.size());
  state.counters["localized_samples"] = static_cast<double>(localized);
  // The corrected logs' timestamps may all be 0 (the Freiburg campus): then the drive counts as
  // sampled at the paper's 31.25 Hz, as the other benchmarks here do.
  const double recorded = samples.back().t - samples.front().t;
  const double seconds = recorded > 0.0 ? recorded : static_cast<double>(samples.size()) / kRobotRateHz;
  state.counters["drive_s"] = seconds;
  state.counters["x_realtime"] =
      benchmark::Counter(seconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_EngineMitCsail(benchmark::State& state) {
  engine_on_drive(state, recorded("csail-authored.rgx", "mit-csail.clf"));
}
BENCHMARK(BM_EngineMitCsail)->ArgName("engine")->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_EngineFreiburgCampusAuthored(benchmark::State& state) {
  engine_on_drive(state, recorded("freiburg-campus-authored.rgx", "freiburg-campus-corrected.log.gz"));
}
BENCHMARK(BM_EngineFreiburgCampusAuthored)->ArgName("engine")->DenseRange(0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);

// One iteration = one corner update: the add() whose sample makes the generalizer confirm a
// corner and the localizer propagate its belief over the junctions. Only that call is timed
// (manual time, as thread CPU time); feeding the samples between corners is not. At the end of the drive the
// localizer starts over from the uniform belief. The confirmation of C_1 is not counted (it
// does not propagate: the first corner's angle is "don't care").
void BM_CornerUpdate(benchmark::State& state) {
  const Scenario& scenario = grid_scenario(static_cast<std::size_t>(state.range(0)));
  const auto& samples = scenario.drive.samples;
  localization::RouteLocalizer localizer(*scenario.topology);
  std::size_t next = 0;
  double active = 0.0;
  for (auto _ : state) {
    for (;;) {
      if (next == samples.size()) {
        localizer.reset();
        next = 0;
      }
      const std::size_t before = localizer.corners_used();
      const double start = thread_cpu_seconds();
      localizer.add(samples[next++]);
      const double stop = thread_cpu_seconds();
      if (localizer.corners_used() > before && localizer.corners_used() >= 2) {
        state.SetIterationTime(stop - start);
        active += static_cast<double>(localizer.active_hypotheses());
        break;
      }
    }
  }
  const auto junctions = static_cast<double>(scenario.topology->junctions().size());
  state.counters["junctions"] = junctions;
  state.counters["ordinary_junctions"] = static_cast<double>(scenario.topology->junction_count());
  state.counters["active_hyp"] = active / static_cast<double>(state.iterations());
  // Nanoseconds per junction and corner: constant if the update is linear in the junctions.
  state.counters["ns_per_junction"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * junctions * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_CornerUpdate)->Arg(100)->Arg(10'000)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerUpdate)->Arg(1'000'000)->Iterations(6)->UseManualTime()->Unit(benchmark::kMillisecond);

// A k x k grid whose nodes are moved by up to jitter_m in x and y (0: the regular grid, where
// every place looks like every other one and the belief cannot converge), and a simulated
// random walk of `metres` on it (default odometry error).
const Scenario& walk_scenario(std::size_t k, double jitter_m, double metres) {
  static std::map<std::tuple<std::size_t, double, double>, std::unique_ptr<Scenario>> cache;
  auto& slot = cache[{k, jitter_m, metres}];
  if (!slot) {
    slot = std::make_unique<Scenario>();
    slot->graph = make_grid(k);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> shift(-jitter_m, jitter_m);
    if (jitter_m > 0.0)
      for (model::Node& node : slot->graph.nodes) node.position += model::Vec2(shift(rng), shift(rng));
    slot->topology = std::make_unique<model::Topology>(slot->graph);
    const auto legs = simulation::random_walk(*slot->topology, metres, 5);
    slot->drive = simulation::simulate(*slot->topology, legs, simulation::RobotOptions{}, simulation::OdometryError{}, 5).drive;
  }
  return *slot;
}

// The whole drive from a uniform start, estimate() after every sample as `routegraph localize`
// does, timed per window of 10 s of driving (thread CPU time). Counters: the real-time factor of
// the whole drive, of its slowest window ("faster than real time throughout" when above 1) and
// of the windows after the estimate was first confident ("once converged"; 0 if never).
// Arguments: grid side, jitter in decimetres, metres driven.
void BM_LocalizeGridWalk(benchmark::State& state) {
  const Scenario& scenario = walk_scenario(static_cast<std::size_t>(state.range(0)),
                                           static_cast<double>(state.range(1)) / 10.0, static_cast<double>(state.range(2)));
  const auto& samples = scenario.drive.samples;
  constexpr std::size_t kWindow = 312;  // 10 s at 31.25 Hz
  double total = 0.0, worst = std::numeric_limits<double>::infinity(), converged_cpu = 0.0;
  std::size_t converged_samples = 0, confident = 0, most_active = 0, converged_windows = 0;
  double converged_active = 0.0;
  for (auto _ : state) {
    localization::RouteLocalizer localizer(*scenario.topology);
    bool converged = false;
    total = 0.0;
    for (std::size_t start = 0; start < samples.size(); start += kWindow) {
      const std::size_t end = std::min(samples.size(), start + kWindow);
      bool confident_in_window = false;
      const double begin = thread_cpu_seconds();
      for (std::size_t i = start; i < end; ++i) {
        localizer.add(samples[i]);
        const auto estimate = localizer.estimate();
        if (estimate && estimate->confidence >= localizer.options().confident) {
          ++confident;
          confident_in_window = true;
        }
      }
      const double cpu = thread_cpu_seconds() - begin;
      total += cpu;
      const double window_s = static_cast<double>(end - start) / kRobotRateHz;
      if (end - start == kWindow) worst = std::min(worst, window_s / cpu);
      if (converged) {
        converged_cpu += cpu;
        converged_samples += end - start;
        converged_active += static_cast<double>(localizer.active_hypotheses());
        ++converged_windows;
      }
      converged = converged || confident_in_window;
      most_active = std::max(most_active, localizer.active_hypotheses());
    }
    state.SetIterationTime(total);
  }
  const double driven_s = static_cast<double>(samples.size()) / kRobotRateHz;
  state.counters["junctions"] = static_cast<double>(scenario.topology->junctions().size());
  state.counters["samples"] = static_cast<double>(samples.size());
  state.counters["confident_samples"] = static_cast<double>(confident);
  state.counters["most_active_hyp"] = static_cast<double>(most_active);
  state.counters["x_realtime"] = driven_s / total;
  state.counters["worst_10s_x_realtime"] = worst;
  state.counters["converged_x_realtime"] =
      converged_cpu > 0.0 ? static_cast<double>(converged_samples) / kRobotRateHz / converged_cpu : 0.0;
  // Hypotheses at the end of the windows once converged (mean): what the per-sample work scales with.
  state.counters["converged_active_hyp"] =
      converged_windows > 0 ? converged_active / static_cast<double>(converged_windows) : 0.0;
}
BENCHMARK(BM_LocalizeGridWalk)
    ->ArgNames({"side", "jitter_dm", "metres"})
    ->Args({30, 0, 2000})
    ->Args({30, 30, 2000})
    ->Args({100, 30, 600})
    ->Args({300, 30, 600})
    ->Args({300, 0, 300})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

// Bytes of heap in use (glibc: small-chunk arena bytes plus mmapped large blocks).
std::size_t heap_in_use() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

// Memory per junction (junctions() incl. turn-junctions) on a grid: the Topology, and the
// localizer's retained state after kMemoryCorners corners of the staircase drive (generalizer,
// beliefs, scratch; the active hypotheses have reached their steady number by then).
// Not a timing benchmark: one iteration, the counters are the result.
constexpr std::size_t kMemoryCorners = 6;

void BM_MemoryPerJunction(benchmark::State& state) {
  const Scenario& scenario = grid_scenario(static_cast<std::size_t>(state.range(0)));
  double topology_bytes = 0.0, localizer_bytes = 0.0, junctions = 0.0, active = 0.0;
  for (auto _ : state) {
    const std::size_t start = heap_in_use();
    auto topology = std::make_unique<model::Topology>(scenario.graph);
    const std::size_t built = heap_in_use();
    auto localizer = std::make_unique<localization::RouteLocalizer>(*topology);
    for (const drives::Sample& sample : scenario.drive.samples) {
      localizer->add(sample);
      if (localizer->corners_used() >= kMemoryCorners) break;
    }
    benchmark::DoNotOptimize(localizer->estimate());
    const std::size_t driven = heap_in_use();
    topology_bytes = static_cast<double>(built - start);
    localizer_bytes = static_cast<double>(driven - built);
    junctions = static_cast<double>(topology->junctions().size());
    active = static_cast<double>(localizer->active_hypotheses());
  }
  state.counters["junctions"] = junctions;
  state.counters["active_hyp"] = active;
  state.counters["topology_B_per_junction"] = topology_bytes / junctions;
  state.counters["localizer_B_per_junction"] = localizer_bytes / junctions;
  state.counters["total_B_per_junction"] = (topology_bytes + localizer_bytes) / junctions;
}
BENCHMARK(BM_MemoryPerJunction)->Arg(100)->Arg(10'000)->Arg(1'000'000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
