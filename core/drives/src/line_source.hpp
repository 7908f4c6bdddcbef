#pragma once
// Internal: line-by-line reading of plain or gzip-compressed text through zlib, and the
// small parsing helpers shared by the CARMEN and CSV readers.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/drives/drive.hpp"

namespace routegraph::drives::detail {

/// Reads a file line by line; gzip is detected by its magic bytes (1f 8b).
class LineSource {
 public:
  /// Throws InputError if the file cannot be opened.
  explicit LineSource(const std::filesystem::path& path);
  ~LineSource();
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  /// Next line without its line break; false at the end. Throws InputError (naming the line)
  /// if the gzip stream is truncated or corrupt.
  bool next(std::string& line);
  int line_number() const { return line_number_; }
  bool compressed() const { return compressed_; }
  const std::string& name() const { return name_; }

 private:
  void* file_ = nullptr;  // gzFile, kept opaque so that zlib stays out of the other sources
  std::string name_;
  bool compressed_ = false;
  int line_number_ = 0;
  std::vector<char> buffer_;
};

/// True if the file starts with the gzip magic bytes.
bool is_gzip(const std::filesystem::path& path);

/// Whitespace-separated tokens of a line.
std::vector<std::string_view> split_whitespace(std::string_view line);
/// The text between separators (empty fields kept), each trimmed of spaces and tabs.
std::vector<std::string_view> split_fields(std::string_view line, char separator);
std::string_view trim(std::string_view text);

/// Parses the whole token as a number; false if it is not one (or not finite).
bool parse_finite(std::string_view token, double& value);
/// Parses the whole token as a non-negative integer.
bool parse_count(std::string_view token, std::size_t& value);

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
