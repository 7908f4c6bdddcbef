#pragma once
// Drive simulation on a route graph: a robot drives a route of directed corridors, with side
// range readings derived from the corridor widths and odometry with realistic error, and the
// ground truth kept beside it. Used by tests, benchmarks, and `routegraph simulate`.
//
// Frames: the truth is in the graph's local frame (metres, x east, y north); the odometry of
// the produced Drive starts at (0, 0, heading 0) like a real robot's and drifts from the truth.
#include <cstdint>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::simulation {

/// A stretch driven along one directed corridor, between two offsets (metres from its start,
/// from <= to). A route is a sequence of legs; consecutive legs either continue at a junction
/// (to == corridor length, next from == 0) or turn around in the corridor (next corridor is
/// the reverse, next from == length - to).
struct Leg {
  model::DirectedIndex corridor = 0;
  double from = 0.0;
  double to = 0.0;
};

struct RobotOptions {
  double speed_mps = 0.8;          ///< m/s cruising speed (the paper's wheelchair: 0.84 m/s max)
  double sample_period_s = 0.032;  ///< seconds between samples (the paper's 32 ms)
  double lateral_offset_m = 0.0;   ///< metres right of the centre line (positive = right)
  double range_noise_m = 0.03;     ///< metres, standard deviation of the side readings
  double max_range_m = 8.0;        ///< metres; beyond this (and in openings) no return
};

/// Odometry error model: distances are measured well, headings drift badly (RouteLoc paper:
/// 290 m end error after a 2,176 m loop). All standard deviations; zero = exact odometry.
struct OdometryError {
  double distance_scale_sd = 0.01;        ///< relative, one draw per drive (wheel radius error)
  double distance_noise_sd = 0.005;       ///< metres per sqrt(metre) driven
  double heading_drift_sd_deg_per_m = 0.05;  ///< degrees per metre, one draw per drive (wheel base)
  double heading_noise_sd_deg = 0.5;      ///< degrees per sqrt(metre) driven (random walk)
  double turn_scale_sd = 0.03;            ///< relative error of every rotation, one draw per drive
  /// Degrees per sqrt(degree) turned (random walk on rotation: every turn is off by its own
  /// error). 0 here, so that simulate() drives stay as they were; degrade's paper_sized_error()
  /// sets it. Drawn only when non-zero.
  double turn_noise_sd_deg_per_sqrt_deg = 0.0;
  static OdometryError exact() { return {0, 0, 0, 0, 0, 0}; }
};

struct TruthSample {
  double t = 0.0;
  double x = 0.0, y = 0.0, theta = 0.0;  ///< metres / radians, graph frame
  model::DirectedIndex corridor = 0;
  double offset = 0.0;  ///< metres along `corridor`
};

struct SimulatedDrive {
  drives::Drive drive;               ///< odometry + side ranges, as a robot would log them
  std::vector<TruthSample> truth;    ///< one per drive sample
};

/// Drives `legs`. Throws ContractError for an empty route, unknown corridors or offsets
/// outside [0, length]. Deterministic for a given seed.
SimulatedDrive simulate(const model::Topology& topology, const std::vector<Leg>& legs, const RobotOptions& robot,
                        const OdometryError& error, std::uint64_t seed);

/// Legs for a route through nodes n0, n1, ..., each consecutive pair joined by a corridor,
/// from offset `start_offset` on the first corridor to `end_offset` metres before the end of
/// the last. Throws ContractError naming the pair if two nodes are not adjacent.
std::vector<Leg> route_through(const model::Topology& topology, const std::vector<std::string>& node_ids,
                               double start_offset = 0.0, double end_offset = 0.0);

/// Legs for a random walk of about `metres` (never turning back at junctions unless at a dead
/// end, where it turns around), starting at a random corridor and offset.
std::vector<Leg> random_walk(const model::Topology& topology, double metres, std::uint64_t seed);

}  // namespace routegraph::simulation
