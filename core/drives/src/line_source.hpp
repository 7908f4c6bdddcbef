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

/// Keeps Sample::t non-decreasing: 0 or backwards timestamps take the previous time.
class TimeKeeper {
 public:
  explicit TimeKeeper(Drive& drive) : drive_(drive) {}
  double repair(double t);

 private:
  Drive& drive_;
  bool started_ = false;
  double last_ = 0.0;
};

}  // namespace routegraph::drives::detail
