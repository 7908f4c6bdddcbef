#pragma once
// Realistic odometry for real trajectories: degrade() takes a ground-truth (SLAM-corrected)
// drive and replaces its poses by what a robot's odometry would have recorded along it, with
// the same error model as simulate(). Side ranges and times are kept, so a corrected log
// becomes a test drive whose truth is known sample by sample (docs/evaluation.md).
//
// Frames: the truth is in its own map frame (metres, radians); the degraded odometry starts at
// the truth's first pose (same frame, so that end errors can be read off directly) and drifts
// from it.
#include <cstdint>

#include "routegraph/drives/drive.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace routegraph::simulation {

/// Odometry error of the size seen on real robots, for degrade(): the RouteLoc paper's
/// wheelchair log ended 290 m from its start after a 2,176 m loop (13 %). Distances as in
/// OdometryError{}; heading drift 0.2 deg/m, heading noise 1 deg per sqrt(m), turn scale 5 %,
/// turn noise 1.5 deg per sqrt(deg). Measured on the corrected Radish logs, the median end
/// error over seeds is 8 % (csail, 415 m), 12.7 % (aces, 351 m) and 6 % (intel, 562 m, one
/// loop driven repeatedly) of the distance driven (docs/evaluation.md has the table).
OdometryError paper_sized_error();

/// The motion between consecutive poses of `truth` (distance, turn, and its direction relative
/// to the heading) is integrated with `error`, exactly as simulate() integrates the motion of a
/// simulated route. Returns a copy of `truth` with the odometry poses; t, left and right are
/// unchanged, `source` gets " (degraded, seed S)" appended. Deterministic for a given seed:
/// the same truth, error and seed give the same drive, bit for bit.
/// Headings of `truth` may be wrapped or not (turns are taken modulo 2 pi, so a single step
/// must turn less than 180 degrees). Throws ContractError for a truth without samples.
drives::Drive degrade(const drives::Drive& truth, const OdometryError& error, std::uint64_t seed);

/// Metres between the last odometry pose of `degraded` and the last pose of `truth` (both from
/// the same start, as degrade() makes them); 0 for empty drives.
double end_error_m(const drives::Drive& truth, const drives::Drive& degraded);

}  // namespace routegraph::simulation
