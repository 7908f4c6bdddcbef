// CSV drive format reader (format notes in reader.hpp, writer in drive.cpp).
#include <cstdio>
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

class CsvParser final : public LineParser {
 public:
  CsvParser(std::string source, const ReadOptions& options) : bad_(drive_, options.skip_bad_lines) {
    drive_.source = std::move(source);
    drive_.pose_source = PoseSource::csv;
  }

  void add_line(std::string_view line, int number, std::vector<Sample>& out) override {
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#') {
      ++drive_.ignored_lines;
      return;
    }
    if (!header_seen_) {
      // A missing header is never skipped: without it the columns are unknown.
      if (!is_header(text))
        throw InputError(drive_.source, number, "", "expected the CSV drive header t,x,y,theta,left,right");
      header_seen_ = true;
      return;
    }
    const auto fields = split_trimmed(text, ',');
    if (fields.size() != std::size(kColumns)) {
      bad_.report(drive_.source, number, "expected 6 fields t,x,y,theta,left,right, has " + std::to_string(fields.size()));
      return;
    }
    Sample s;
    if (!parse_finite(fields[0], s.t) || !parse_finite(fields[1], s.x) || !parse_finite(fields[2], s.y) ||
        !parse_finite(fields[3], s.theta)) {
      bad_.report(drive_.source, number, "t, x, y and theta must be finite numbers");
      return;
    }
    if (auto problem = bad_pose("sample", s.x, s.y, s.theta)) {
      bad_.report(drive_.source, number, *problem);
      return;
    }
    if (!parse_range(fields[4], s.left) || !parse_range(fields[5], s.right)) {
      bad_.report(drive_.source, number, "left and right must be empty (no return) or positive numbers of metres");
      return;
    }
    if (any_ && s.t < last_t_) {
      char back[32];
      std::snprintf(back, sizeof back, "%.3g", last_t_ - s.t);
      bad_.report(drive_.source, number,
                  "time goes backwards by " + std::string(back) + " s (t " + std::string(fields[0]) +
                      " is before the previous sample's, line " + std::to_string(last_line_) + ")");
      return;
    }
    any_ = true;
    last_t_ = s.t;
    last_line_ = number;
    out.push_back(s);
  }

  void finish(std::vector<Sample>&) override {}
  Drive& drive() override { return drive_; }

 private:
  Drive drive_;
  BadLines bad_;
  bool header_seen_ = false, any_ = false;
  double last_t_ = 0.0;
  int last_line_ = 0;
};

}  // namespace

std::unique_ptr<LineParser> make_csv_parser(std::string source, const ReadOptions& options) {
  return std::make_unique<CsvParser>(std::move(source), options);
}

}  // namespace routegraph::drives::detail
