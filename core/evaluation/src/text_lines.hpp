#pragma once
// Internal: line-by-line reading of plain or gzip-compressed text (zlib reads both). The drives
// module's reader is private to it, and pairing needs the raw range vectors it does not keep.
#include <filesystem>
#include <string>

namespace routegraph::evaluation::detail {

class TextLines {
 public:
  /// Throws InputError if the file cannot be opened.
  explicit TextLines(const std::filesystem::path& path);
  ~TextLines();
  TextLines(const TextLines&) = delete;
  TextLines& operator=(const TextLines&) = delete;

  /// Next line without its line break; false at the end. Throws InputError naming the line if
  /// the gzip stream is corrupt or truncated.
  bool next(std::string& line);
  int line_number() const { return line_number_; }
  const std::string& name() const { return name_; }

 private:
  void* file_ = nullptr;  // gzFile, opaque so that zlib stays in the .cpp
  std::string name_;
  int line_number_ = 0;
};

}  // namespace routegraph::evaluation::detail
