#pragma once
// A recorded (or simulated) drive: the robot's odometry poses over time plus the two side
// range readings that the route generalizer uses to estimate corridor widths (RouteLoc
// paper, section III: the wheelchair's left and right sonars; here: the laser beams at
// +90 and -90 degrees).
//
// Frames and units: x, y in metres and theta in radians in the odometry frame of the log
// (x forward at the start of the log, y to the left, theta counter-clockwise from +x);
// t in seconds as written by the source (CARMEN logs: the IPC timestamp, usually Unix time).
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace routegraph::drives {

/// One odometry pose with the side ranges seen at (about) that time.
struct Sample {
  double t = 0.0;       ///< seconds; non-decreasing along a Drive
  double x = 0.0;       ///< metres, odometry frame
  double y = 0.0;       ///< metres, odometry frame
  double theta = 0.0;   ///< radians, odometry frame, counter-clockwise from +x (not wrapped)
  std::optional<double> left;   ///< metres to the nearest obstacle at +90 deg; nullopt = no return
  std::optional<double> right;  ///< metres to the nearest obstacle at -90 deg; nullopt = no return
};

/// Where a Drive's poses came from.
enum class PoseSource {
  odom_lines,   ///< CARMEN ODOM lines (ranges paired from the laser lines nearest in time)
  laser_lines,  ///< odometry fields of CARMEN FLASER / ROBOTLASER1 lines (no ODOM lines)
  csv,          ///< the CSV drive format (see write_csv)
};

/// A drive read from a file, with statistics about the reading.
struct Drive {
  std::string source;            ///< file name (or other label) the drive came from
  std::vector<Sample> samples;   ///< in file order, t non-decreasing
  PoseSource pose_source = PoseSource::csv;

  std::size_t odom_lines = 0;        ///< CARMEN ODOM lines read
  std::size_t laser_lines = 0;       ///< CARMEN FLASER + ROBOTLASER1 lines read
  std::size_t ignored_lines = 0;     ///< comments, PARAM, SYNC, NEFF and other message types
  std::size_t skipped_lines = 0;     ///< malformed lines skipped (ReadOptions::skip_bad_lines)
  std::vector<std::string> warnings; ///< first messages about skipped lines (at most kMaxWarnings)
  std::size_t time_repairs = 0;      ///< CARMEN timestamps not used as written: 0, a scan's repeated pose, jitter (reader.hpp)
  /// Metres; CARMEN only: a range at or above this value counted as "no return". 0 for CSV.
  double no_return_range = 0.0;

  static constexpr std::size_t kMaxWarnings = 10;

  /// Metres driven: sum of the straight distances between consecutive samples' (x, y).
  double driven_distance() const;
  /// Samples that have both side ranges.
  std::size_t samples_with_both_ranges() const;
};

/// Metres: sum of the straight distances between consecutive samples' (x, y); 0 for < 2 samples.
double path_length(std::span<const Sample> samples);

/// Writes the CSV drive format:
///   header line `t,x,y,theta,left,right` (required when reading), then one line per sample;
///   numbers in shortest round-trip form, a missing range is an empty field
///   (e.g. `12.5,3,4,1.5707963267948966,,0.75`).
/// Throws routegraph::Error if the stream or file cannot be written.
void write_csv(const Drive& drive, std::ostream& out);
void write_csv(const Drive& drive, const std::filesystem::path& path);

/// Writes a CARMEN log that read_drive reads back to the same poses and side ranges:
/// a `PARAM robot_front_laser_max` line, then per sample one `FLASER` line with `beams` beams
/// spanning -90..+90 degrees (beam 0 = right side, the last = left side; beams in between see
/// the side walls, max_range_m where there is no return) whose laser and odometry poses are the
/// sample's pose. Host name "routegraph". beams >= 3 and odd; throws ContractError otherwise.
void write_carmen(const Drive& drive, std::ostream& out, int beams = 181, double max_range_m = 50.0);

}  // namespace routegraph::drives
