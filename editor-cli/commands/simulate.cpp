// routegraph simulate GRAPH (--route N1,N2,... [--detour NODE] | --random-walk METRES) [--seed S] -o DRIVE
//                     --truth TRUTH.csv
// A simulated robot drive on a graph: odometry with error, side ranges, and the ground truth.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "commands/commands.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/simulation/detour.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace routegraph::cli {
namespace {

struct SimulateOptions {
  std::string graph, output, truth, detour;
  std::vector<std::string> route;
  double random_walk_m = 0.0;
  std::uint64_t seed = 1;
  bool csv = false, exact = false;
  simulation::RobotOptions robot;
  double period_ms = 32.0;
  int beams = 37;  // 5 degree steps: side beams at -90/+90, small files
};

std::string truth_csv(const model::Topology& topology, const simulation::SimulatedDrive& sim) {
  std::string out = "t,x,y,theta,corridor_from,corridor_to,offset\n";
  char line[256];
  for (const auto& s : sim.truth) {
    const auto& c = topology.corridor(s.corridor);
    std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%.6f,", s.t, s.x, s.y, s.theta);
    out += line;
    out += topology.node_id(c.from) + "," + topology.node_id(c.to) + ",";
    std::snprintf(line, sizeof line, "%.4f\n", s.offset);
    out += line;
  }
  return out;
}

int run_simulate(const SimulateOptions& options, const Context& context) {
  if (options.route.empty() == (options.random_walk_m <= 0.0))
    throw UsageError("give exactly one of --route N1,N2,... and --random-walk METRES");
  const model::Graph graph = load_graph(options.graph);
  const model::Topology topology(graph);
  if (!options.detour.empty() && options.route.empty()) throw UsageError("--detour needs --route N1,N2,...");
  const auto legs = !options.detour.empty()
                        ? simulation::detour_route(graph, topology, options.route, options.detour).legs
                    : options.route.empty() ? simulation::random_walk(topology, options.random_walk_m, options.seed)
                                            : simulation::route_through(topology, options.route);
  simulation::RobotOptions robot = options.robot;
  robot.sample_period_s = options.period_ms / 1000.0;
  const auto error = options.exact ? simulation::OdometryError::exact() : simulation::OdometryError{};
  auto sim = simulation::simulate(topology, legs, robot, error, options.seed);
  sim.drive.source = options.graph;

  std::ostringstream drive;
  const bool csv = options.csv || std::filesystem::path(options.output).extension() == ".csv";
  if (csv) drives::write_csv(sim.drive, drive);
  else drives::write_carmen(sim.drive, drive, options.beams);
  io::OutputSet outputs;  // the drive and its truth, together or not at all
  outputs.stage(options.output, drive.str());
  outputs.stage(options.truth, truth_csv(topology, sim));
  outputs.commit();
  note(context, "simulated " + std::to_string(sim.drive.samples.size()) + " samples over " +
                    format_fixed(drives::path_length(sim.drive.samples), 1) + " m (" + std::to_string(legs.size()) +
                    " corridor legs); wrote " + options.output + " and " + options.truth);
  return kExitOk;
}

}  // namespace

Registration register_simulate(CLI::App& app, const Context& context) {
  return register_command<SimulateOptions>(
      app, context, "simulate", "Simulate a robot drive on a graph: odometry with error, side ranges, truth",
      [](CLI::App& sub, SimulateOptions& o) {
        add_graph_argument(sub, o.graph);
        sub.add_option("--route", o.route, "node ids to drive through, comma separated")->delimiter(',');
        sub.add_option("--detour", o.detour,
                       "take a wrong turn at this node of the --route, then the shortest way to its last node");
        sub.add_option("--random-walk", o.random_walk_m, "drive a random walk of about METRES")
            ->check(CLI::PositiveNumber);
        sub.add_option("--seed", o.seed, "random seed: same seed, same bytes (default 1)");
        sub.add_option("-o,--output", o.output, "drive to write: CARMEN log, or CSV with --csv or a .csv name")
            ->required();
        sub.add_option("--truth", o.truth, "ground truth CSV to write (t,x,y,theta,corridor_from,corridor_to,offset)")
            ->required();
        sub.add_flag("--csv", o.csv, "write the drive in the CSV drive format");
        sub.add_flag("--exact", o.exact, "odometry without error");
        sub.add_option("--beams", o.beams, "laser beams per CARMEN FLASER line, odd, -90..+90 deg (default 37)")
            ->check(CLI::Range(3, 1441))
            ->check(CLI::Validator([](std::string& v) { return std::stoi(v) % 2 == 1 ? "" : "must be odd"; }, "ODD"));
        sub.add_option("--speed", o.robot.speed_mps, "m/s (default 0.8)")->check(CLI::PositiveNumber);
        sub.add_option("--period-ms", o.period_ms, "sampling period in ms (default 32, as in the paper)")
            ->check(CLI::PositiveNumber);
      },
      run_simulate);
}

}  // namespace routegraph::cli
