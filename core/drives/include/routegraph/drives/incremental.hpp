#pragma once
// Reading a drive line by line as the lines arrive: a live robot's odometry on a pipe (CSV or
// CARMEN lines, as `routegraph localize GRAPH - --stream` reads them). The same parsers as
// read_drive (reader.hpp, which documents the formats), so a whole file fed line by line gives
// the same samples, with two differences that streaming forces on CARMEN logs:
// - Poses come from the laser lines until the first ODOM line, from ODOM lines after it (a
//   file read whole takes them from ODOM lines only, if it has any).
// - An ODOM line's sample is held back until the next laser line (or finish()) shows which
//   laser reading is nearest in time; the no-return range is the one known at that moment.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/drives/reader.hpp"

namespace routegraph::drives {

namespace detail {
class LineParser;
}

class IncrementalReader {
 public:
  /// `source` names the input in errors ("<stdin>"). options.format automatic: the first line
  /// that is neither blank nor a '#' comment decides (the CSV header: CSV, anything else: CARMEN).
  explicit IncrementalReader(std::string source, const ReadOptions& options = {});
  ~IncrementalReader();
  IncrementalReader(const IncrementalReader&) = delete;
  IncrementalReader& operator=(const IncrementalReader&) = delete;

  /// Takes the next line (without its line break) and appends the samples it completes to
  /// `out` (CSV: at once; CARMEN: see above). Throws routegraph::InputError(source, line, ...)
  /// for a malformed line unless options.skip_bad_lines (then counted in statistics()).
  void add_line(std::string_view line, std::vector<Sample>& out);
  /// End of input: appends the samples still held back. Call once, after the last line.
  void finish(std::vector<Sample>& out);

  /// Counters, warnings and the pose source so far (Drive::samples stays empty).
  const Drive& statistics() const;
  /// 1-based number of the last line taken (0 before the first).
  int line_number() const { return line_number_; }

 private:
  std::string source_;
  ReadOptions options_;
  int line_number_ = 0;
  std::vector<std::string> waiting_;  // blank and comment lines before the format is known
  std::unique_ptr<detail::LineParser> parser_;
  Drive empty_;
};

}  // namespace routegraph::drives
