#pragma once
// Internal: the per-format line parsers behind read_drive() and IncrementalReader.
#include <memory>
#include <string_view>
#include <vector>

#include "line_source.hpp"
#include "routegraph/drives/reader.hpp"

namespace routegraph::drives::detail {

/// Parses a drive one line at a time. The Drive holds the source name and the counters and
/// warnings; samples go to the caller's vector.
class LineParser {
 public:
  virtual ~LineParser() = default;
  /// Takes line `number` (1-based, without its line break); appends the samples it makes final.
  /// Throws InputError naming the source and line for a malformed line (unless skipping).
  virtual void add_line(std::string_view line, int number, std::vector<Sample>& out) = 0;
  /// End of input: appends the samples still held back.
  virtual void finish(std::vector<Sample>& out) = 0;
  virtual Drive& drive() = 0;
};

/// CARMEN (format notes in reader.hpp). streaming = false: samples only at finish(), poses from
/// ODOM lines if the log has any; true: as soon as they are final (incremental.hpp).
std::unique_ptr<LineParser> make_carmen_parser(std::string source, const ReadOptions& options, bool streaming);
/// The CSV drive format (notes in reader.hpp): a sample per data line, at once.
std::unique_ptr<LineParser> make_csv_parser(std::string source, const ReadOptions& options);
/// True if a (trimmed, non-comment) first line starts like the CSV header ("t," or "t ").
bool looks_like_csv_header(std::string_view text);

}  // namespace routegraph::drives::detail
