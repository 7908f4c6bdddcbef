// Localizes a robot on a route graph from odometry alone, sample by sample, with the engine
// `routegraph localize` runs by default (both engines checking each other): a random walk of
// 300 m is simulated on the graph with odometry error (simulation::simulate), its samples are
// fed to localization::EngineLocalizer one at a time, and the program prints when the estimate
// first became confident and how far it was then, and at the end, from the simulated truth.
// A drive simulated on the very graph it is localized on shows the API, not how well the engine
// does on a real building (docs/evaluation.md, "Independent graphs", has that).
//
// Usage: example_localize_drive [graph-file [engine]]   (default: graphs/office-floor.rgx of the
//        source tree; engine crosscheck, routeloc or shape). Exit 0 when the drive was
//        localized (confident at the end and within 3 m of the truth), 1 when it was not or the
//        graph could not be read, 2 for a usage error.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "routegraph/io/formats.hpp"
#include "routegraph/localization/engine.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/simulation/simulate.hpp"

#ifndef ROUTEGRAPH_EXAMPLE_GRAPH
#define ROUTEGRAPH_EXAMPLE_GRAPH "graphs/office-floor.rgx"
#endif

using namespace routegraph;

int main(int argc, char** argv) {
  if (argc > 3) {
    std::fprintf(stderr, "usage: example_localize_drive [graph-file [engine]]\n");
    return 2;
  }
  const std::string path = argc >= 2 ? argv[1] : ROUTEGRAPH_EXAMPLE_GRAPH;
  const auto engine = localization::parse_engine(argc == 3 ? argv[2] : "crosscheck");
  if (!engine) {
    std::fprintf(stderr, "example_localize_drive: engine must be crosscheck, routeloc or shape\n");
    return 2;
  }
  try {
    const model::Graph graph = io::read_graph(path);
    const model::Topology topology(graph);  // junctions and turn-junctions of the graph
    // Default robot (0.8 m/s, 31.25 Hz) and odometry error of a few per cent, seed 4.
    const auto legs = simulation::random_walk(topology, 300.0, 4);
    const auto sim = simulation::simulate(topology, legs, {}, {}, 4);

    localization::EngineLocalizer localizer(*engine, topology);  // confident from 0.5
    bool reported = false;
    double error_m = 0.0;
    for (std::size_t i = 0; i < sim.drive.samples.size(); ++i) {
      localizer.add(sim.drive.samples[i]);
      const auto estimate = localizer.estimate();
      if (!estimate) continue;
      error_m = std::hypot(estimate->position.x() - sim.truth[i].x, estimate->position.y() - sim.truth[i].y);
      if (!reported && estimate->confidence >= localizer.confident()) {
        const auto& corridor = topology.corridor(estimate->corridor);
        std::printf("confident after %.0f s: corridor %s -> %s, %.1f m along, confidence %.2f, %.1f m from the truth\n",
                    sim.drive.samples[i].t - sim.drive.samples.front().t, topology.node_id(corridor.from).c_str(),
                    topology.node_id(corridor.to).c_str(), estimate->offset, estimate->confidence, error_m);
        reported = true;
      }
    }
    const auto last = localizer.estimate();
    const bool localized = last && last->confidence >= localizer.confident() && error_m <= 3.0;
    std::printf("%s, engine %s: %zu samples, at the end %s (%.1f m from the truth)\n", path.c_str(),
                localization::engine_name(*engine), sim.drive.samples.size(),
                localized ? "localized" : "not localized", error_m);
    return localized ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_localize_drive: %s\n", e.what());
    return 1;
  }
}
