// CARMEN log reader: ODOM, FLASER and ROBOTLASER1 lines (format notes in reader.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "readers.hpp"

namespace routegraph::drives::detail {
namespace {

constexpr double kDefaultNoReturnRange = 50.0;  // metres, see reader.hpp
constexpr std::size_t kMaxBeams = 100000;       // readings (and remissions) per laser line

/// What is wrong with range readings (metres), if anything: they are never negative.
std::optional<std::string> bad_ranges(const char* what, const std::vector<double>& ranges) {
  for (std::size_t i = 0; i < ranges.size(); ++i)
    if (ranges[i] < 0.0) return std::string(what) + " range reading " + std::to_string(i + 1) + " is negative";
  return std::nullopt;
}

/// The message for a reading count token that is not a count within kMaxBeams.
std::string bad_count(const char* what, std::string_view token) {
  std::size_t n = 0;
  if (parse_count(token, n))
    return std::string(what) + " declares " + std::to_string(n) + " readings, above the limit of " +
           std::to_string(kMaxBeams);
  return std::string(what) + " reading count is missing or not a count";
}

struct Pose {
  double t = 0.0, x = 0.0, y = 0.0, theta = 0.0;
  std::size_t order = 0;  // position among the pose-bearing lines, for file-order tie breaks
};

/// A laser line: its odometry pose and the raw side beams (NaN = no such beam).
struct LaserLine {
  Pose pose;
  double right_raw = NAN, left_raw = NAN;
  double line_max = 0.0;  // ROBOTLASER1 maximum_range, 0 if none
};

/// Parses tokens[first .. first+count) as numbers; false if one is not a number.
bool parse_numbers(const std::vector<std::string_view>& tokens, std::size_t first,
                   std::size_t count, double* out) {
  for (std::size_t i = 0; i < count; ++i)
    if (!parse_finite(tokens[first + i], out[i])) return false;
  return true;
}

bool is_message_type(std::string_view token) {
  if (token.empty() || token.front() < 'A' || token.front() > 'Z') return false;
  for (char c : token)
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

/// Index of the beam nearest `target` (radians) if it lies within one step, else nullopt.
std::optional<std::size_t> side_beam(double start, double step, std::size_t beams, double target) {
  if (beams < 2 || !(step > 0.0)) return std::nullopt;
  const double index = std::round((target - start) / step);
  if (index < 0.0 || index >= static_cast<double>(beams)) return std::nullopt;
  if (std::abs(start + index * step - target) > step * (1.0 + 1e-9)) return std::nullopt;
  return static_cast<std::size_t>(index);
}

// Batch: every line first, then the samples (poses from ODOM lines if the log has any).
// Streaming: samples as soon as they are final (see IncrementalReader in incremental.hpp).
class CarmenParser final : public LineParser {
 public:
  CarmenParser(std::string source, const ReadOptions& options, bool streaming)
      : options_(options),
        streaming_(streaming),
        bad_(drive_, options.skip_bad_lines),
        clock_(drive_, options.max_time_step_back_s) {
    drive_.source = std::move(source);
  }

  void add_line(std::string_view line, int number, std::vector<Sample>& out) override {
    number_ = number;
    parse_line(line);
    if (streaming_) drain(out, false);
  }

  void finish(std::vector<Sample>& out) override {
    drive_.no_return_range =
        options_.no_return_range > 0.0 ? options_.no_return_range
                                       : (param_max_ > 0.0 ? param_max_ : kDefaultNoReturnRange);
    if (streaming_) drain(out, true);
    else build_samples(out);
  }

  Drive& drive() override { return drive_; }

 private:
  void drain(std::vector<Sample>& out, bool final) {
    if (drive_.odom_lines == 0) {  // no ODOM line yet: the laser lines carry the poses
      drive_.pose_source = PoseSource::laser_lines;
      for (std::size_t i = emitted_lasers_; i < lasers_.size(); ++i) out.push_back(sample_from(lasers_[i].pose, &lasers_[i]));
      if (lasers_.size() > 1) lasers_.erase(lasers_.begin(), lasers_.end() - 1);  // the last pairs the first ODOM
      emitted_lasers_ = lasers_.size();
      return;
    }
    drive_.pose_source = PoseSource::odom_lines;
    std::size_t done = 0;
    for (; done < odoms_.size(); ++done) {  // an ODOM sample is final once a later laser line is known
      const Pose& pose = odoms_[done];
      if (!final && (lasers_.empty() || lasers_.back().pose.order < pose.order)) break;
      out.push_back(sample_from(pose, nearest_laser(pose, cursor_)));
    }
    odoms_.erase(odoms_.begin(), odoms_.begin() + static_cast<std::ptrdiff_t>(done));
    if (cursor_ > 1) {  // keep the laser line before the cursor: it may be the nearest of the next pose
      lasers_.erase(lasers_.begin(), lasers_.begin() + static_cast<std::ptrdiff_t>(cursor_ - 1));
      cursor_ = 1;
    }
  }

  void parse_line(std::string_view line) {
    const auto tokens = split_whitespace(line);
    if (tokens.empty() || tokens.front().front() == '#') {
      ++drive_.ignored_lines;
      return;
    }
    const std::string_view type = tokens.front();
    scan_before_ = scanned_;
    scanned_ = false;
    std::optional<std::string> problem;
    if (type == "ODOM") problem = parse_odom(tokens);
    else if (type == "FLASER") problem = parse_flaser(tokens);
    else if (type == "ROBOTLASER1") problem = parse_robotlaser(tokens);
    else if (type == "PARAM") problem = parse_param(tokens);
    else if (is_message_type(type)) ++drive_.ignored_lines;
    else problem = "not a CARMEN message (expected a message type such as ODOM or FLASER)";
    if (problem) bad_.report(drive_.source, number_, *problem);
  }

  /// The pose of the current line, stamped `t` (seconds); or the problem with its time.
  std::optional<std::string> make_pose(const char* what, double t, double x, double y, double theta, Pose& pose) {
    double time = 0.0;
    if (auto problem = clock_.take(what, t, number_, time)) return problem;
    pose = Pose{time, x, y, theta, next_order_++};
    return std::nullopt;
  }

  /// Remembers the poses of the laser line just read (laser and odometry / robot pose), for
  /// is_scan_pose.
  void remember_scan(const double* poses) {
    std::copy(poses, poses + 6, scan_poses_);
    scanned_ = true;
  }

  /// Whether an ODOM pose directly follows a laser line and repeats one of its poses (within
  /// 1 mm and 1 mrad): the pose of that scan, as the corrected Radish logs write it after
  /// every scan (with a timestamp of 0 or of uninitialised memory).
  bool is_scan_pose(double x, double y, double theta) const {
    if (!scan_before_) return false;
    for (int k = 0; k < 2; ++k) {
      const double* p = scan_poses_ + 3 * k;
      if (std::abs(x - p[0]) <= 1e-3 && std::abs(y - p[1]) <= 1e-3 && std::abs(theta - p[2]) <= 1e-3) return true;
    }
    return false;
  }

  std::optional<std::string> parse_odom(const std::vector<std::string_view>& tokens) {
    // ODOM x y theta tv rv accel timestamp [hostname logger_timestamp]
    if (tokens.size() != 8 && tokens.size() != 10)
      return "ODOM needs 7 or 9 fields (x y theta tv rv accel timestamp [host logger_time]), has " +
             std::to_string(tokens.size() - 1);
    double v[7];
    if (!parse_numbers(tokens, 1, 7, v)) return std::string("ODOM field is not a finite number");
    if (auto problem = bad_pose("ODOM", v[0], v[1], v[2])) return problem;
    Pose pose;
    if (is_scan_pose(v[0], v[1], v[2])) {  // the scan's time, whatever this line says
      pose = Pose{lasers_.back().pose.t, v[0], v[1], v[2], next_order_++};
      if (v[6] != pose.t) clock_.count_repair();
    } else if (auto problem = make_pose("ODOM", v[6], v[0], v[1], v[2], pose)) {
      return problem;
    }
    odoms_.push_back(pose);
    ++drive_.odom_lines;
    return std::nullopt;
  }

  std::optional<std::string> parse_flaser(const std::vector<std::string_view>& tokens) {
    // FLASER n r_1..r_n x y theta odom_x odom_y odom_theta timestamp [hostname logger_timestamp]
    std::size_t n = 0;
    if (tokens.size() < 2) return bad_count("FLASER", "");
    if (!parse_count(tokens[1], n) || n > kMaxBeams) return bad_count("FLASER", tokens[1]);
    const std::size_t expected = 2 + n + 7;
    if (tokens.size() != expected && tokens.size() != expected + 2)
      return "FLASER declares " + std::to_string(n) + " readings, so it needs " +
             std::to_string(n + 7) + " or " + std::to_string(n + 9) + " fields after the count, has " +
             std::to_string(tokens.size() - 2);
    std::vector<double> ranges(n);
    if (!parse_numbers(tokens, 2, n, ranges.data()))
      return std::string("FLASER range reading is not a finite number");
    if (auto problem = bad_ranges("FLASER", ranges)) return problem;
    double v[7];  // x y theta odom_x odom_y odom_theta timestamp
    if (!parse_numbers(tokens, 2 + n, 7, v))
      return std::string("FLASER pose or timestamp is not a finite number");
    if (auto problem = bad_pose("FLASER", v[0], v[1], v[2])) return problem;
    if (auto problem = bad_pose("FLASER odometry", v[3], v[4], v[5])) return problem;
    LaserLine laser;
    if (auto problem = make_pose("FLASER", v[6], v[3], v[4], v[5], laser.pose)) return problem;
    remember_scan(v);
    // Scans span 180 deg from -90 deg: beam 0 = right, beam n-1 = left.
    if (n >= 2) {
      laser.right_raw = ranges.front();
      laser.left_raw = ranges.back();
    }
    lasers_.push_back(laser);
    ++drive_.laser_lines;
    return std::nullopt;
  }

  std::optional<std::string> parse_robotlaser(const std::vector<std::string_view>& tokens) {
    // ROBOTLASER1 type start fov res max_range accuracy remission_mode n r.. m rem.. laser_x
    //   laser_y laser_theta robot_x robot_y robot_theta tv rv fwd_safety side_safety turn_axis
    //   timestamp [hostname logger_timestamp]
    double head[6];  // start_angle fov angular_resolution maximum_range accuracy remission_mode
    std::size_t n = 0, m = 0;
    if (tokens.size() < 9 || !parse_numbers(tokens, 2, 6, head) || !parse_count(tokens[8], n) ||
        n > kMaxBeams)
      return std::string("ROBOTLASER1 header (type, angles, range, count) is malformed");
    if (tokens.size() < 10 + n || !parse_count(tokens[9 + n], m) || m > kMaxBeams)
      return "ROBOTLASER1 declares " + std::to_string(n) +
             " readings but the remission count after them is missing or not a count";
    const std::size_t tail = 10 + n + m;  // first field after the remissions
    if (tokens.size() != tail + 12 && tokens.size() != tail + 14)
      return "ROBOTLASER1 declares " + std::to_string(n) + " readings and " + std::to_string(m) +
             " remissions, so it needs 12 or 14 fields after them, has " +
             std::to_string(tokens.size() < tail ? 0 : tokens.size() - tail);
    std::vector<double> ranges(n);
    if (!parse_numbers(tokens, 9, n, ranges.data()))
      return std::string("ROBOTLASER1 range reading is not a finite number");
    if (auto problem = bad_ranges("ROBOTLASER1", ranges)) return problem;
    double v[12];  // laser pose (3), robot pose (3), tv rv fwd side turn_axis, timestamp
    if (!parse_numbers(tokens, tail, 12, v))
      return std::string("ROBOTLASER1 pose or timestamp is not a finite number");
    if (auto problem = bad_pose("ROBOTLASER1 laser", v[0], v[1], v[2])) return problem;
    if (auto problem = bad_pose("ROBOTLASER1 robot", v[3], v[4], v[5])) return problem;
    LaserLine laser;
    if (auto problem = make_pose("ROBOTLASER1", v[11], v[3], v[4], v[5], laser.pose)) return problem;
    remember_scan(v);
    laser.line_max = head[3];
    const double start = head[0], step = head[2];
    if (auto right = side_beam(start, step, n, -std::numbers::pi / 2)) laser.right_raw = ranges[*right];
    if (auto left = side_beam(start, step, n, std::numbers::pi / 2)) laser.left_raw = ranges[*left];
    lasers_.push_back(laser);
    ++drive_.laser_lines;
    return std::nullopt;
  }

  std::optional<std::string> parse_param(const std::vector<std::string_view>& tokens) {
    ++drive_.ignored_lines;
    if (tokens.size() >= 3 && tokens[1] == "robot_front_laser_max") {
      double value = 0.0;
      if (!parse_finite(tokens[2], value) || value <= 0.0)
        return std::string("PARAM robot_front_laser_max is not a positive number");
      param_max_ = value;
    }
    return std::nullopt;
  }

  double no_return_range(const LaserLine& laser) const {
    if (options_.no_return_range > 0.0) return options_.no_return_range;
    if (laser.line_max > 0.0) return laser.line_max;
    if (param_max_ > 0.0) return param_max_;
    return kDefaultNoReturnRange;
  }

  static std::optional<double> side(double raw, double limit) {
    if (std::isnan(raw) || raw <= 0.0 || raw >= limit) return std::nullopt;
    return raw;
  }

  Sample sample_from(const Pose& pose, const LaserLine* laser) const {
    Sample s{pose.t, pose.x, pose.y, pose.theta, std::nullopt, std::nullopt};
    if (laser != nullptr) {
      const double limit = no_return_range(*laser);
      s.left = side(laser->left_raw, limit);
      s.right = side(laser->right_raw, limit);
    }
    return s;
  }

  /// The laser line nearest in time to `pose`; ties go to the nearest in file order.
  const LaserLine* nearest_laser(const Pose& pose, std::size_t& cursor) const {
    while (cursor < lasers_.size() && lasers_[cursor].pose.order < pose.order) ++cursor;
    const LaserLine* before = cursor > 0 ? &lasers_[cursor - 1] : nullptr;
    const LaserLine* after = cursor < lasers_.size() ? &lasers_[cursor] : nullptr;
    const LaserLine* best = before;
    if (before == nullptr) {
      best = after;
    } else if (after != nullptr) {
      const double dt_before = pose.t - before->pose.t, dt_after = after->pose.t - pose.t;
      if (dt_after < dt_before ||
          (dt_after == dt_before && after->pose.order - pose.order < pose.order - before->pose.order))
        best = after;
    }
    if (best != nullptr && std::abs(best->pose.t - pose.t) > options_.max_pairing_gap_s)
      return nullptr;
    return best;
  }

  void build_samples(std::vector<Sample>& out) {
    if (!odoms_.empty()) {
      drive_.pose_source = PoseSource::odom_lines;
      out.reserve(out.size() + odoms_.size());
      std::size_t cursor = 0;
      for (const Pose& pose : odoms_) out.push_back(sample_from(pose, nearest_laser(pose, cursor)));
    } else {
      drive_.pose_source = PoseSource::laser_lines;
      out.reserve(out.size() + lasers_.size());
      for (const LaserLine& laser : lasers_) out.push_back(sample_from(laser.pose, &laser));
    }
  }

  const ReadOptions options_;
  const bool streaming_;
  int number_ = 0;
  std::size_t emitted_lasers_ = 0, cursor_ = 0;
  Drive drive_;
  BadLines bad_;
  TimeKeeper clock_;
  std::vector<Pose> odoms_;
  std::vector<LaserLine> lasers_;
  std::size_t next_order_ = 0;
  double param_max_ = 0.0;
  double scan_poses_[6] = {};              // the last laser line's two poses (x y theta each)
  bool scanned_ = false, scan_before_ = false;  // this / the previous message line was a laser line
};

}  // namespace

std::unique_ptr<LineParser> make_carmen_parser(std::string source, const ReadOptions& options, bool streaming) {
  return std::make_unique<CarmenParser>(std::move(source), options, streaming);
}

}  // namespace routegraph::drives::detail
