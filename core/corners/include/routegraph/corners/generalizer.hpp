#pragma once
// Incremental route generalization after Röfer (RouteLoc paper, section III and Fig. 2):
// the odometry track is turned, while the robot drives, into a sequence of corners
// C_i = (angle, length of the outgoing straight segment), the situation model that the
// localization matches against a route graph's junctions (section IV-A).
//
// Algorithm (a sample is processed once it is GeneralizerOptions::min_step_m from the last):
// - The current segment has an anchor a (its start). It accepts the robot while every point
//   since a lies within distance w of the straight line piece from a to the current point q:
//   the rectangle of half-width w around a->q, extended by w beyond both ends with rounded
//   caps (so that it is defined even while q is still next to a, and catches turning around).
// - When a point falls outside, the track since a is split at the best split point P: the
//   one for which the pieces a->P and P->q are straightest (smallest largest distance of a
//   point to its piece; the vertex of a sharp corner, the middle of a rounded one). P becomes
//   the new anchor; the check repeats until all remaining points fit.
// - A split becomes a new corner only if it is a real turn: the path driven from the current
//   corner to P is at least min_segment_length_m and the turn at P (chord current-corner->P
//   against chord P->q) is at least min_corner_angle_deg. Otherwise only the anchor moves:
//   gentle bends from heading drift and a corner that was split twice stay one segment.
// - Creating a corner at P confirms the previous one: its outgoing segment ends at P.
// - w = clamp(width_fraction * median corridor width, min, max) from the side readings
//   (left + right), or fallback_half_width_m while no readings exist.
//
// Conventions: positions in metres in the odometry frame of the samples; angle_deg is the
// signed turn angle in (-180, 180], positive = left (counter-clockwise), 180 = turning
// around, the same convention as model::Junction::angle_deg.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/corners/corridor_width.hpp"

namespace routegraph::corners {

struct GeneralizerOptions {
  /// Metres. Acceptance half-width while no side readings exist: a robot in a 1.6 m office
  /// corridor (wheelchair corridors are 1.5-2.5 m) stays within +-0.8 m of its centre line.
  double fallback_half_width_m = 0.8;
  /// Half-width = this fraction of the median corridor width: the acceptance area is the
  /// corridor itself (paper: "as long as the robot remains within such a region, it is
  /// assumed that the robot is still located in the same corridor").
  double width_fraction = 0.5;
  /// Metres. Clamp of the half-width: below 0.4 m normal weaving around people splits
  /// segments; above 2.5 m (halls, no side returns) turns into side corridors are missed.
  double min_half_width_m = 0.4;
  double max_half_width_m = 2.5;
  /// Metres. A left+right sum above this is not a corridor (open doors, halls, junctions).
  double max_corridor_width_m = 8.0;
  /// Recent width readings in the histogram (one per processed point: ~10 m of travel), so
  /// that the width follows the corridor the robot is in.
  std::size_t width_window = 100;
  /// Metres, histogram bin width.
  double width_bin_m = 0.1;
  /// Metres of motion between processed points: ignores jitter while standing and bounds
  /// the work per metre; corners lie on processed points, so they are exact to this step.
  double min_step_m = 0.05;
  /// Metres driven between two corners at least: two splits closer than this are one turn
  /// (rounded corners, a turn inside a junction area). Shorter than any corridor.
  double min_segment_length_m = 1.0;
  /// Degrees. Smaller bends are not corners: heading drift and swerving around obstacles
  /// bend the track by 5-20 deg, corridor junctions turn by 45 deg and more.
  double min_corner_angle_deg = 30.0;
};

/// A corner of the generalized route: where a straight segment starts.
struct Corner {
  double angle_deg = 0.0;    ///< signed turn at this corner, (-180, 180], + = left; 0 if first
  double length_m = 0.0;     ///< metres, straight length of the outgoing segment (so far)
  double driven_m = 0.0;     ///< metres driven along the outgoing segment (so far)
  double t = 0.0;            ///< seconds, time of the sample at the corner
  double x = 0.0, y = 0.0;   ///< metres, corner position in the odometry frame
  double heading_rad = 0.0;  ///< direction of the outgoing segment, (-pi, pi], odometry frame
  double odometer_m = 0.0;   ///< metres driven from the first sample to the corner
  bool first = false;        ///< C_1, the start of the drive: its angle is "don't care"
};

class RouteGeneralizer {
 public:
  /// Throws ContractError if an option is out of range (widths and lengths must be positive,
  /// min <= max half-width, angle in [0, 180), window >= 1).
  explicit RouteGeneralizer(const GeneralizerOptions& options = {});

  /// Feeds the next sample (t non-decreasing; only x, y, left, right are used besides t).
  /// Returns how many corners this sample confirmed: usually 0, 1 when a new corner was
  /// found (the previous current() then is corners().back()), more only for samples that
  /// jump across several turns at once. Non-finite positions throw ContractError.
  std::size_t add(const drives::Sample& sample);

  /// Confirmed corners C_1..C_{n-1}, oldest first; they no longer change.
  const std::vector<Corner>& corners() const { return corners_; }
  /// The volatile last corner C_n: its angle and length follow the robot until the next
  /// corner is found. nullopt before the first sample.
  std::optional<Corner> current() const;
  /// Metres driven since the current corner (0 before the first sample).
  double distance_since_corner() const;
  /// Metres driven since the first sample.
  double odometer() const { return odometer_; }
  /// Metres, the acceptance half-width w in use now.
  double half_width() const;
  /// Metres, the median corridor width from the side readings, if any were seen.
  std::optional<double> corridor_width() const { return widths_.median(); }
  const GeneralizerOptions& options() const { return options_; }

 private:
  struct Point {
    double x, y, t, odometer;
  };
  void start(const drives::Sample& sample);
  std::size_t split_until_fits();
  std::size_t best_split(double farthest) const;
  bool make_corner(const Point& split, const Point& q);

  GeneralizerOptions options_;
  CorridorWidthEstimator widths_;
  std::vector<Corner> corners_;
  Corner open_;                 // the current corner (its length fields are filled on demand)
  double open_in_heading_ = 0;  // radians, heading of the segment that ends at open_
  std::vector<Point> window_;   // processed points since the anchor; window_.front() = anchor
  // Metres: at least the largest distance of a window point to the chord anchor -> last point.
  // The distance to a segment moves by at most as much as its end point does, so after a scan
  // that found f it is f plus the steps since; while it stays within the acceptance half-width
  // no point can have left the area and the scan is skipped (add() is then constant time).
  double fit_bound_ = 0.0;
  bool started_ = false;
  double odometer_ = 0.0;
  double last_x_ = 0.0, last_y_ = 0.0;  // last sample, also between processed points
};

/// Generalizes a whole drive: the confirmed corners followed by the current one.
std::vector<Corner> generalize(std::span<const drives::Sample> samples,
                               const GeneralizerOptions& options = {});

}  // namespace routegraph::corners
