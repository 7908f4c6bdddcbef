#pragma once
// Route graphs from a driven trajectory: "the corners of the true path become nodes, the
// straight legs between them corridors". Meant for ground-truth (SLAM-corrected) poses, such
// as the Radish logs' corrected ODOM lines, so that the localizer can be evaluated on the
// geometry of real buildings.
//
// Algorithm (importers/trajectory/README.md has the details):
// 1. Resample the poses every `step_m` and find the corners: by default those of the
//    localizer's route generalizer run over the drive (`corners = generalizer`), otherwise by
//    Douglas-Peucker (`simplify_tolerance_m`) and dropping vertices that turn by less than
//    `min_corner_deg` as long as the merged leg stays within `max_leg_deviation_m` of the path
//    (`corners = simplify`). The pieces between corners are the legs.
// 2. Build a planar graph leg by leg: a leg end within `merge_radius_m` of a node joins that
//    node (the robot passes the same junction many times), else one within the radius of a
//    corridor splits that corridor there (a T-junction), else it starts a new node; a leg is
//    routed through the nodes it passes within the radius and splits the corridors it
//    crosses; a leg joining two already joined nodes adds nothing (driven several times, in
//    either direction: one two-way corridor).
// 3. Clean up: merge nodes closer than the radius, route corridors through nodes they pass,
//    put a node on every remaining crossing, remove corridors shorter than `min_length_m`
//    (dead-end stubs are dropped, others contracted), keep the largest connected component,
//    and turn degree-2 nodes that bend by less than `min_corner_deg` into corridor geometry.
// 4. Widths: median of left + right side ranges of the samples driven along each corridor
//    (parallel to it, within the radius, away from its ends); `default_width_m` without any.
//    Provenance: each corridor lists "<log>:samples:<first>-<last>" for every run of samples
//    (0-based indices into Drive::samples, inclusive) driven along it.
//
// Frame: the result's positions are the drive's (x, y) in metres, in the frame of the log
// (for corrected logs the SLAM map frame); the graph is not geo-referenced.
#include <cstddef>
#include <optional>
#include <string>

#include "routegraph/drives/drive.hpp"
#include "routegraph/corners/generalizer.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// How the corners of the path are found.
enum class TrajectoryCorners {
  /// The localizer's own incremental route generalizer (corners::RouteGeneralizer with
  /// TrajectoryOptions::generalizer): the graph's junctions are the corners a robot driving
  /// this path detects, so the graph is the one the localization engine can match against.
  generalizer,
  /// Douglas-Peucker on the resampled poses, then gentle bends removed (simplify_tolerance_m,
  /// max_leg_deviation_m, min_corner_deg): the path's geometric shape.
  simplify,
};

/// Tuning of import_trajectory. Lengths in metres, angles in degrees.
struct TrajectoryOptions {
  /// Corner finder (step 1 of the algorithm).
  TrajectoryCorners corners = TrajectoryCorners::generalizer;
  /// Options of the route generalizer when corners == generalizer (defaults: the localizer's).
  corners::GeneralizerOptions generalizer;
  /// Poses closer than this to the last kept one are skipped (standing still, jitter).
  double step_m = 0.1;
  /// Douglas-Peucker tolerance: about the robot's weaving inside a corridor.
  double simplify_tolerance_m = 0.5;
  /// A vertex that turns by less than min_corner_deg is removed only if the merged leg stays
  /// this close to every pose it replaces (gently curved corridors keep their bends).
  double max_leg_deviation_m = 1.25;
  /// Corners turn by more than this; smaller bends are corridor geometry, not nodes.
  double min_corner_deg = 30.0;
  /// Points closer than this are one node, and a point this close to a corridor lies on it.
  /// Unset: 1.5 m with generalizer corners (about a corridor's half width: the generalizer puts
  /// one corner within a few tenths of a metre of where it put it on the last pass, and a larger
  /// radius joins distinct corners of a cluttered floor into one node whose junction angles no
  /// longer match either), 2.5 m with simplify corners (about a corridor width).
  std::optional<double> merge_radius_m;
  /// Corridors shorter than this are removed (dead-end stubs) or contracted into one node.
  double min_length_m = 3.0;
  /// Width of corridors without usable side readings.
  double default_width_m = 2.0;
  /// A left + right sum above this is no corridor (a hall, an open door) and is not used.
  double max_side_sum_m = 8.0;
  /// Samples count for a corridor's width and provenance only if their direction of motion
  /// is within this angle of the corridor's (either way).
  double max_parallel_deg = 35.0;
  /// Provenance label of the log; empty: the file name of Drive::source.
  std::string source_label;
  /// Graph::name of the result; empty: the file name of Drive::source.
  std::string graph_name;
};

/// What import_trajectory did, for reports.
struct TrajectoryReport {
  std::size_t samples = 0;        ///< samples in the drive
  std::size_t resampled = 0;      ///< poses kept after resampling
  std::size_t legs = 0;           ///< straight legs of the simplified path
  std::size_t corners = 0;        ///< corners between legs (legs - 1, or 0)
  std::size_t nodes = 0;          ///< nodes of the result
  std::size_t corridors = 0;      ///< corridors of the result
  std::size_t dropped_nodes = 0;  ///< nodes removed with smaller connected components
  std::size_t measured_widths = 0;///< corridors whose width came from side readings
  double total_length_m = 0.0;    ///< sum of corridor lengths of the result
};

/// Builds a route graph from a drive's (x, y) poses (theta is not used: the direction of
/// motion is). Nodes are "n1", "n2", ... and corridors "<from>-<to>", all two-way, with a
/// width, straight or with bend geometry; with the report of what was done.
/// Node positions are points of the path (where the node was first seen), so a junction lies
/// within merge_radius_m of the true crossing.
/// Throws ContractError if an option is out of range (lengths and widths finite and > 0,
/// min_corner_deg in (0, 180), max_parallel_deg in (0, 90)), and
/// InputError(Drive::source, ...) if the drive holds non-finite positions or does not move
/// far enough to give a single corridor of min_length_m.
/// The merge radius in effect: options.merge_radius_m, else the corner finder's default.
double merge_radius(const TrajectoryOptions& options);

/// What import_trajectory made.
struct TrajectoryImport {
  model::Graph graph;
  TrajectoryReport report;
};

TrajectoryImport import_trajectory(const drives::Drive& truth, const TrajectoryOptions& options = {});

}  // namespace routegraph::importers
