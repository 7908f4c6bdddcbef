// Benchmark of place integration (core/integration) on the longest recorded drive: the
// Freiburg campus corrected log (1,849 m), degraded like the acceptance drives
// (`routegraph degrade LOG --seed 1 --turn-noise 0.5`). items/s = samples per second;
// x_realtime = seconds of drive integrated per second of computing.
//
// Run: build/bench/bench_integration [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "routegraph/drives/reader.hpp"
#include "routegraph/integration/integrator.hpp"
#include "routegraph/simulation/degrade.hpp"

namespace {

namespace drives = routegraph::drives;
namespace simulation = routegraph::simulation;

struct Scenario {
  drives::Drive drive;
  std::string skip;
};

const Scenario& freiburg_campus() {
  static const Scenario scenario = [] {
    Scenario s;
    const auto log = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives" / "freiburg-campus-corrected.log.gz";
    if (!std::filesystem::exists(log)) {
      s.skip = "missing " + log.string();
      return s;
    }
    simulation::OdometryError error = simulation::paper_sized_error();
    error.turn_noise_sd_deg_per_sqrt_deg = 0.5;
    s.drive = simulation::degrade(drives::read_drive(log), error, 1);
    return s;
  }();
  return scenario;
}

void BM_IntegrateFreiburgCampus(benchmark::State& state) {
  const Scenario& scenario = freiburg_campus();
  if (!scenario.skip.empty()) {
    state.SkipWithError(scenario.skip.c_str());
    return;
  }
  std::size_t places = 0, corners = 0;
  for (auto _ : state) {
    routegraph::integration::Integrator integrator;
    for (const drives::Sample& sample : scenario.drive.samples) integrator.add(sample);
    integrator.finish();
    places = integrator.graph().nodes.size();
    corners = integrator.corners();
  }
  const auto& samples = scenario.drive.samples;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples.size()));
  state.counters["samples"] = static_cast<double>(samples.size());
  state.counters["corners"] = static_cast<double>(corners);
  state.counters["places"] = static_cast<double>(places);
  state.counters["drive_s"] = samples.back().t - samples.front().t;
  state.counters["x_realtime"] = benchmark::Counter((samples.back().t - samples.front().t) * state.iterations(),
                                                    benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IntegrateFreiburgCampus)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
