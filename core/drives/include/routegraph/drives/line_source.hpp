#pragma once
// Line-by-line reading of plain or gzip-compressed text (CARMEN logs are often .gz), shared by
// the drive readers and by other modules that read logs (evaluation's scan pairing).
#include <filesystem>
#include <string>
#include <vector>

namespace routegraph::drives {

/// Reads a file line by line; gzip is detected by its magic bytes (1f 8b) and decompressed
/// with zlib, plain files are read as they are.
class LineSource {
 public:
  /// Throws InputError naming the file if it is not a readable regular file.
  explicit LineSource(const std::filesystem::path& path);
  ~LineSource();
  LineSource(const LineSource&) = delete;
  LineSource& operator=(const LineSource&) = delete;

  /// Next line without its line break (\n, \r\n); false at the end. Throws InputError naming
  /// the line if the gzip stream is truncated or corrupt, or on a read error.
  bool next(std::string& line);
  /// 1-based number of the line last returned (0 before the first).
  int line_number() const { return line_number_; }
  bool compressed() const { return compressed_; }
  /// The file name, as used in error messages.
  const std::string& name() const { return name_; }

 private:
  void* file_ = nullptr;  // gzFile, kept opaque so that zlib stays out of this header
  std::string name_;
  bool compressed_ = false;
  int line_number_ = 0;
  std::vector<char> buffer_;
};

/// True if the file starts with the gzip magic bytes; false if it does not or cannot be read.
bool is_gzip(const std::filesystem::path& path);

}  // namespace routegraph::drives
