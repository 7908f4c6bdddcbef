#pragma once
// Reading drives from CARMEN logs and from the CSV drive format.
//
// Format choice (ReadOptions::format == automatic): the file is gzip-compressed if it starts
// with the gzip magic bytes 1f 8b (whatever its name); then the name without a trailing ".gz"
// decides: ".csv" = CSV, ".log"/".clf" = CARMEN; any other name is CSV if its first line is
// the CSV header, else CARMEN.
//
// CARMEN (whitespace separated; lines of other types, '#' comments and blank lines ignored):
//   ODOM x y theta tv rv accel timestamp [hostname logger_timestamp]
//   FLASER n r_1..r_n x y theta odom_x odom_y odom_theta timestamp [hostname logger_timestamp]
//   ROBOTLASER1 laser_type start_angle fov angular_resolution maximum_range accuracy
//     remission_mode n r_1..r_n num_remissions rem_1..rem_m laser_x laser_y laser_theta
//     robot_x robot_y robot_theta tv rv forward_safety_dist side_safety_dist turn_axis
//     timestamp [hostname logger_timestamp]   (the CARMEN 0.7 layout, remission count included)
//   PARAM robot_front_laser_max <metres> ...  (used for the no-return rule)
// - Poses: from ODOM lines if the log has any; else from the laser lines' odometry fields
//   (FLASER odom_x odom_y odom_theta, ROBOTLASER1 robot_x robot_y robot_theta).
// - Side ranges: FLASER scans are taken to span 180 deg from -90 deg (CARMEN's front laser):
//   beam 0 = right side, beam n-1 = left side. ROBOTLASER1 beams are at start_angle + i *
//   angular_resolution; the side reading is the beam nearest to -90 / +90 deg, if one lies within
//   one resolution step of it, else nullopt. Scans with fewer than 2 beams give no sides.
// - With ODOM lines, each ODOM sample takes the ranges of the laser line nearest in time; ties
//   (logs with rounded or equal timestamps) go to the laser line nearest in file order.
//   ReadOptions::max_pairing_gap_s limits the time difference.
// - No return: a range of 0, or one >= the no-return range. That range is, in order of precedence:
//   ReadOptions::no_return_range if > 0; the line's own maximum_range (ROBOTLASER1); the log's
//   PARAM robot_front_laser_max; else 50 m. (The SICK LMS writes 81.91 for "nothing seen",
//   the Radish logs use 50 or 81.91 with robot_front_laser_max 50; side walls of a corridor
//   are never 50 m away.)
// - Refused (a malformed line, see skip_bad_lines): a negative range; a pose (ODOM, FLASER laser
//   and odometry, ROBOTLASER1 laser and robot) more than 1e9 m from the origin or with |theta|
//   above 1e4 rad; a reading count above 100,000 ("FLASER declares N readings, above the limit
//   of 100000"). Numbers must be finite everywhere.
// - Time (seconds; a line's first timestamp, the ipc one; the logger's after the hostname is
//   not read): a timestamp of 0 means "no time" and takes the previous line's time. An ODOM
//   line directly after a laser line that repeats the scan's pose (laser or odometry pose,
//   within 1 mm and 1 mrad) is that scan's pose and takes the scan's time, whatever its own
//   timestamp: the corrected Radish logs write such a line after every scan, stamped 0 or with
//   uninitialised memory (6.1e-62, -1290.56, 25.23). A timestamp before the previous line's by
//   at most ReadOptions::max_time_step_back_s (clock jitter between the logger's message
//   sources) takes the previous line's time. Each of these is counted in Drive::time_repairs.
//   A timestamp further back is refused (a malformed line, see skip_bad_lines): "ODOM
//   timestamp 3.52 goes back 21.7 s from line 10031 (25.23); time must not run backwards by
//   more than 1 s".
//
// CSV: see write_csv in drive.hpp. Header `t,x,y,theta,left,right` required (spaces around
// fields allowed); blank lines and lines starting with '#' ignored; left/right may be empty
// (no return); t must not decrease; all numbers finite and ranges > 0; poses within 1e9 m of the
// origin and |theta| <= 1e4 rad.
#include <filesystem>
#include <limits>
#include <string>

#include "routegraph/drives/drive.hpp"

namespace routegraph::drives {

enum class DriveFormat { automatic, carmen, csv };

struct ReadOptions {
  DriveFormat format = DriveFormat::automatic;
  /// false: the first malformed line throws routegraph::InputError(file, line, "", what).
  /// true: malformed lines are skipped, counted in Drive::skipped_lines and the first
  /// Drive::kMaxWarnings messages kept in Drive::warnings.
  bool skip_bad_lines = false;
  /// Metres; > 0 overrides the no-return range of CARMEN logs (see above).
  double no_return_range = 0.0;
  /// Seconds; an ODOM sample gets no ranges if the nearest laser line is further away in time.
  /// Default: unlimited (the corrected Radish logs have one scan every ~3 s).
  double max_pairing_gap_s = std::numeric_limits<double>::infinity();
  /// Seconds, >= 0; CARMEN only: a timestamp at most this much before the previous line's is
  /// clock jitter and takes the previous time, one further back is a malformed line. (The
  /// Intel Research Lab log steps back by up to 0.90 s between its odometry messages.)
  double max_time_step_back_s = 1.0;
};

/// Reads a drive (see the format notes above).
/// Throws routegraph::InputError for a missing/unreadable file, a truncated or corrupt gzip
/// stream, a malformed line (unless skip_bad_lines), or a file without any pose
/// ("holds no samples").
Drive read_drive(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace routegraph::drives
