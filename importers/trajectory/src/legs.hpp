#pragma once
// Step 1 of the trajectory importer: the driven path as straight legs between corners.
#include <cstddef>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/importers/trajectory/trajectory.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::importers::detail {

using model::Vec2;

/// A pose kept by resampling, with the index of its sample in Drive::samples.
struct PathPoint {
  Vec2 position;
  std::size_t sample = 0;
};

/// A straight piece of the path between two corners (indices into the resampled path).
struct Leg {
  std::size_t first = 0, last = 0;  ///< PathPoint indices, first < last
};

/// Poses at least options.step_m apart (the last pose always kept if it moved).
/// Throws InputError(drive.source, ...) for a non-finite position.
std::vector<PathPoint> resample(const drives::Drive& drive, double step_m);

/// The legs of the resampled path: Douglas-Peucker, then small turns removed while the merged
/// leg stays within max_leg_deviation_m. Empty for fewer than 2 points.
std::vector<Leg> straight_legs(const std::vector<PathPoint>& path, const TrajectoryOptions& options);

/// The legs between the corners that the localizer's own route generalizer finds on the drive
/// (options.generalizer), each corner moved to the first resampled pose at or after it.
/// Empty for fewer than 2 points.
std::vector<Leg> generalized_legs(const drives::Drive& drive, const std::vector<PathPoint>& path,
                                  const TrajectoryOptions& options);

}  // namespace routegraph::importers::detail
