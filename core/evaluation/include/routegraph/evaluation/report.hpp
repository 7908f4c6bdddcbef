#pragma once
// Pieces of a localization check (`routegraph check`) beyond evaluate(): reading the truth,
// the generalizer's corners against the turns actually driven, and the deviation-over-time
// picture (like the RouteLoc paper's Fig. 6).
#include <filesystem>
#include <string>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/evaluation/evaluate.hpp"

namespace routegraph::evaluation {

/// Reads ground truth: a CSV whose header starts with `t,x,y,theta` (further columns are
/// ignored; seconds, metres, radians in the graph's frame) or a (corrected) CARMEN log read with
/// drives::read_drive. Throws InputError naming the file and line for malformed CSV rows.
drives::Drive read_truth(const std::filesystem::path& path);

struct CornerAccuracyOptions {
  /// Degrees: turns of the truth at junctions (or turning around) at least this sharp count as
  /// corners a generalizer should find (its own threshold is 30 degrees).
  double min_turn_deg = 45.0;
  /// Metres: a corner matches a turn if the true position at the corner's time is this close
  /// to where the truth turned.
  double match_radius_m = 6.0;
};

struct CornerAccuracy {
  std::size_t corners = 0;           ///< corners the generalizer confirmed (after C_1), scored
  std::size_t turns = 0;             ///< turns the truth made at junctions (or U-turns)
  std::size_t matched = 0;           ///< one-to-one matches
  double precision = 0.0;            ///< matched / corners (1 if no corners)
  double recall = 0.0;               ///< matched / turns (1 if no turns)
};

/// The generalizer's corners (their times) against the truth's turns, both taken from the
/// scored rows of an Evaluation: a turn is where the true corridor changes to one that leaves the
/// previous one's end node at an angle of at least min_turn_deg, or to its own reverse. Greedy
/// one-to-one matching in time order.
CornerAccuracy corner_accuracy(const model::Topology& topology, const Evaluation& evaluation,
                               const std::vector<double>& corner_times, const CornerAccuracyOptions& options = {});

/// SVG plot of the position error (metres) over time (seconds since the first scored row), or
/// over true metres driven if Evaluation::timestamps_rounded: grey while not localized, green when right, red when confident but
/// wrong; a dashed line at `mark_t` (seconds, e.g. a kidnap; at the first row at or after it
/// on a distance axis), if finite. On the right, the reliability diagram of calibration(evaluation):
/// per confidence bin the share of right estimates against the bin's lower bound.
std::string deviation_svg(const Evaluation& evaluation, const std::string& title, double mark_t);

/// Every scored row as CSV, for looking at where a run went wrong (`routegraph check --rows`).
/// Header `t,true_x,true_y,true_corridor_from,true_corridor_to,x,y,corridor_from,corridor_to,
/// offset,confidence,localized,right,error_m,along_m,across_m,true_distance_m`: seconds; metres
/// in the graph's local frame; corridors as their end nodes' ids (true corridor empty where the
/// truth projects onto none; estimate columns empty while there is no estimate, the estimate's
/// corridor given whatever its confidence); confidence in [0, 1]; localized and right 0 or 1
/// (RowScore); error_m the plane distance from the estimate to the truth; along/across as
/// RowScore; true metres driven since the first scored row. `trace` is the one `evaluation`
/// scored.
std::string rows_csv(const model::Topology& topology, const localization::Trace& trace, const Evaluation& evaluation);

}  // namespace routegraph::evaluation
