#pragma once
// Internal: the small parsing helpers shared by the CARMEN and CSV readers (line reading is
// public: routegraph/drives/line_source.hpp).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/drives/line_source.hpp"
#include "routegraph/text.hpp"

namespace routegraph::drives::detail {

using drives::is_gzip;
using drives::LineSource;

/// Whitespace-separated tokens of a line.
std::vector<std::string_view> split_whitespace(std::string_view line);
using text::split_trimmed;
using text::trim;

/// Parses the whole token as a number; false if it is not one (or not finite).
bool parse_finite(std::string_view token, double& value);
/// Parses the whole token as a non-negative integer.
bool parse_count(std::string_view token, std::size_t& value);

/// What is wrong with a pose read from a line (x, y in metres, theta in radians), if anything:
/// |x| or |y| beyond 1e9 m (validation refuses graphs beyond 1e7 m), or |theta| beyond 1e4 rad (finite, but no drive). `what` names
/// the message type, e.g. "ODOM".
std::optional<std::string> bad_pose(const char* what, double x, double y, double theta);

/// Applies ReadOptions::skip_bad_lines: either throws the error or records it in the drive.
class BadLines {
 public:
  BadLines(Drive& drive, bool skip) : drive_(drive), skip_(skip) {}
  /// Throws InputError(source, line, "", message) unless skipping; then counts it.
  void report(const std::string& source, int line, const std::string& message);

 private:
  Drive& drive_;
  bool skip_;
};

/// Keeps Sample::t non-decreasing (reader.hpp, "Time"). A timestamp of 0 (no time) or one at
/// most `tolerance_s` seconds before the previous line's takes the previous time (counted in
/// Drive::time_repairs); one further back is refused.
class TimeKeeper {
 public:
  TimeKeeper(Drive& drive, double tolerance_s) : drive_(drive), tolerance_s_(tolerance_s) {}
  /// The time (seconds) of line `line` stamped `t`, in `out`; or, when `t` goes back by more
  /// than the tolerance, the problem in words, starting with `what` (the message type); the
  /// keeper is then unchanged (the line is not taken).
  std::optional<std::string> take(const char* what, double t, int line, double& out);
  /// Records that a line's own timestamp was not used (Drive::time_repairs).
  void count_repair() { ++drive_.time_repairs; }

 private:
  Drive& drive_;
  double tolerance_s_;
  bool started_ = false;
  double last_ = 0.0;
  int last_line_ = 0;
};

}  // namespace routegraph::drives::detail
