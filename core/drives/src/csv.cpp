// CSV drive format reader (format notes in reader.hpp, writer in drive.cpp).
#include <optional>

#include "readers.hpp"
#include "routegraph/error.hpp"

namespace routegraph::drives::detail {
namespace {

constexpr std::string_view kColumns[] = {"t", "x", "y", "theta", "left", "right"};

bool is_header(std::string_view line) {
  const auto fields = split_trimmed(line, ',');
  if (fields.size() != std::size(kColumns)) return false;
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i] != kColumns[i]) return false;
  return true;
}

/// Parses an optional range field; false if it is neither empty nor a positive number.
bool parse_range(std::string_view field, std::optional<double>& range) {
  if (field.empty()) {
    range.reset();
    return true;
  }
  double value = 0.0;
  if (!parse_finite(field, value) || value <= 0.0) return false;
  range = value;
  return true;
}

}  // namespace

Drive read_csv(LineSource& lines, const ReadOptions& options) {
  Drive drive;
  drive.source = lines.name();
  drive.pose_source = PoseSource::csv;
  BadLines bad(drive, options.skip_bad_lines);
  bool header_seen = false;
  std::string line;
  while (lines.next(line)) {
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') {
      ++drive.ignored_lines;
      continue;
    }
    if (!header_seen) {
      // A missing header is never skipped: without it the columns are unknown.
      if (!is_header(text))
        throw InputError(lines.name(), lines.line_number(), "",
                         "expected the CSV drive header t,x,y,theta,left,right");
      header_seen = true;
      continue;
    }
    const auto fields = split_trimmed(text, ',');
    if (fields.size() != std::size(kColumns)) {
      bad.report(lines.name(), lines.line_number(),
                 "expected 6 fields t,x,y,theta,left,right, has " + std::to_string(fields.size()));
      continue;
    }
    Sample s;
    if (!parse_finite(fields[0], s.t) || !parse_finite(fields[1], s.x) ||
        !parse_finite(fields[2], s.y) || !parse_finite(fields[3], s.theta)) {
      bad.report(lines.name(), lines.line_number(), "t, x, y and theta must be finite numbers");
      continue;
    }
    if (!parse_range(fields[4], s.left) || !parse_range(fields[5], s.right)) {
      bad.report(lines.name(), lines.line_number(),
                 "left and right must be empty (no return) or positive numbers of metres");
      continue;
    }
    if (!drive.samples.empty() && s.t < drive.samples.back().t) {
      bad.report(lines.name(), lines.line_number(),
                 "time goes backwards (t " + std::string(fields[0]) + " is before the previous sample)");
      continue;
    }
    drive.samples.push_back(s);
  }
  return drive;
}

}  // namespace routegraph::drives::detail
