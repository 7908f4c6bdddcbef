#pragma once
// How well a localization run did, measured against the ground truth: how long until the
// estimate is right and stays right, how often it is right afterwards, how far off it is along
// and across the corridor, and how often it is confident but wrong. Every metric is defined in
// docs/evaluation.md.
//
// Frames: the truth must be in the graph's local frame (metres, x east, y north; radians
// counter-clockwise from +x). A graph imported from a corrected log's trajectory is in that
// log's frame, so its corrected poses are the truth as they are.
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/localization/trace.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::evaluation {

/// A true pose: seconds, metres and radians in the graph's frame.
struct TruthPose {
  double t = 0.0;
  double x = 0.0, y = 0.0;
  double theta = 0.0;
};

struct EvaluationOptions {
  /// Metres: an estimate this close to the true position is right whatever its corridor
  /// (junction areas, where the true corridor is ambiguous).
  double position_tolerance_m = 3.0;
  /// Degrees: a directed corridor is the truth's only if its direction at the projected point
  /// agrees with the true heading this well.
  double heading_tolerance_deg = 60.0;
  /// Metres beyond a corridor's half width (2 m wide if unknown) that the truth may be and still
  /// project onto it.
  double corridor_margin_m = 1.5;
  /// Metres of true travel: the estimate has converged at the first right row after which it is
  /// right for at least this far (or to the end of the drive).
  double hold_m = 20.0;
  /// Seconds: trace rows this far outside the truth's time span take the truth's end pose;
  /// rows further out are not scored.
  double time_slack_s = 0.5;
};

/// One trace row scored against the truth.
struct RowScore {
  std::size_t row = 0;          ///< index into Trace::rows
  double t = 0.0;               ///< seconds
  TruthPose truth;              ///< true pose at t
  double true_distance_m = 0.0; ///< metres of true travel since the first scored row
  model::DirectedIndex truth_corridor = model::kNone;  ///< kNone: truth projects onto no corridor
  double truth_offset = 0.0;    ///< metres along truth_corridor
  bool has_estimate = false;
  bool localized = false;       ///< the trace row counts as localized (confidence threshold)
  bool right = false;           ///< localized and (truth_corridor or within the position tolerance)
  /// The estimate, whatever its confidence, is on truth_corridor or within the position
  /// tolerance (the "right" of the calibration table; false without an estimate).
  bool estimate_right = false;
  double confidence = 0.0;      ///< [0, 1], the estimate's confidence (0 without an estimate)
  /// Metres, estimate minus truth, along / across (positive = left) the truth corridor's
  /// direction (else the estimate corridor's); NaN without an estimate.
  double along = std::numeric_limits<double>::quiet_NaN();
  double across = std::numeric_limits<double>::quiet_NaN();
};

/// Median, 95th percentile (linear between ranks) and maximum of absolute errors, metres.
struct ErrorStats {
  std::size_t count = 0;
  double median = std::numeric_limits<double>::quiet_NaN();
  double p95 = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

struct Evaluation {
  std::vector<RowScore> rows;      ///< the scored rows, in trace order
  std::size_t unscored_rows = 0;   ///< trace rows outside the truth's time span
  std::optional<std::size_t> converged;       ///< index into `rows`; nullopt: never
  /// More than half of the rows share the previous row's timestamp (the corrected Radish logs
  /// carry rounded ones): times mean nothing, time_to_converge_s stays NaN.
  bool timestamps_rounded = false;
  double time_to_converge_s = std::numeric_limits<double>::quiet_NaN();      ///< from the first scored row
  double distance_to_converge_m = std::numeric_limits<double>::quiet_NaN();  ///< true metres, same
  double share_right_after = std::numeric_limits<double>::quiet_NaN();  ///< [0, 1], rows from `converged` on
  double share_right = 0.0;             ///< [0, 1], all scored rows
  double share_confident_wrong = 0.0;   ///< [0, 1], all scored rows: localized but not right
  ErrorStats along, across;             ///< localized rows from `converged` on
};

/// One confidence bin of a reliability table: the scored rows whose estimate's confidence lies
/// in [lower, upper) (the last bin includes 1), and how many of them were right.
struct CalibrationBin {
  double lower = 0.0, upper = 0.0;  ///< [0, 1]
  std::size_t samples = 0;          ///< scored rows with an estimate in the bin
  std::size_t right = 0;            ///< of them, RowScore::estimate_right
  double share_right = std::numeric_limits<double>::quiet_NaN();  ///< right / samples; NaN if empty
  bool judged = false;   ///< samples >= CalibrationOptions::min_samples
  bool failing = false;  ///< judged and share_right below lower
};

struct CalibrationOptions {
  std::size_t bins = 10;         ///< equal bins over [0, 1]; at least 1
  /// Bins with fewer rows than this are reported but not judged (too few to say anything).
  std::size_t min_samples = 30;
};

/// Whether confidence can be trusted: per bin the share of right estimates. Calibrated when in
/// every bin with at least min_samples rows the share right is at least the bin's lower bound
/// (a robot that says 0.7 is right at least 70 % of the time).
struct Calibration {
  std::vector<CalibrationBin> bins;
  std::size_t min_samples = 0;
  bool calibrated = true;
  /// Lower bounds of the judged bins that fail; empty when calibrated.
  std::vector<double> failing_bins;
};

/// The reliability table of an evaluation's rows (those with an estimate). Throws ContractError
/// if options.bins is 0.
Calibration calibration(const Evaluation& evaluation, const CalibrationOptions& options = {});

/// Scores `trace` against a truth drive (poses in the graph's frame) paired by time: the truth
/// is interpolated linearly at each row's t (heading along the shorter arc). Throws
/// ContractError if the truth has fewer than 2 samples or spans no time (rounded timestamps:
/// use the per-sample overload), or if no trace row falls within its time span (the message
/// gives both spans).
Evaluation evaluate(const model::Topology& topology, const localization::Trace& trace, const drives::Drive& truth,
                    const EvaluationOptions& options = {});

/// Scores `trace` against one true pose per drive sample: truth[TraceRow::sample]. Use it for
/// drives made from the truth sample by sample (simulation::degrade). Throws ContractError if
/// truth.size() != trace.samples.
Evaluation evaluate(const model::Topology& topology, const localization::Trace& trace,
                    std::span<const TruthPose> truth_per_sample, const EvaluationOptions& options = {});

/// The poses of a drive as truth (t, x, y, theta of every sample).
std::vector<TruthPose> truth_poses(const drives::Drive& drive);

/// The truth at time t, interpolated linearly between the samples around it (for equal times,
/// the last of them). Throws ContractError if t is outside the drive's time span or the drive
/// is empty.
TruthPose truth_at(const drives::Drive& truth, double t);

/// The directed corridor the truth is on: nearest to (x, y) among those within their half width
/// plus options.corridor_margin_m whose direction there agrees with theta within
/// options.heading_tolerance_deg. nullopt if none. Linear in the corridors' segments.
std::optional<model::CorridorPoint> truth_corridor(const model::Topology& topology, const TruthPose& pose,
                                                   const EvaluationOptions& options = {});

/// Median, p95, max of |values| (NaN entries skipped).
ErrorStats error_stats(std::span<const double> values);

}  // namespace routegraph::evaluation
