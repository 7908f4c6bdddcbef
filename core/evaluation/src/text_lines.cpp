#include "text_lines.hpp"

#include <zlib.h>

#include "routegraph/error.hpp"

namespace routegraph::evaluation::detail {

TextLines::TextLines(const std::filesystem::path& path) : name_(path.string()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(name_, "cannot open: not a readable file");
  gzFile file = gzopen(name_.c_str(), "rb");
  if (file == nullptr) throw InputError(name_, "cannot open");
  gzbuffer(file, 1 << 16);
  file_ = file;
}

TextLines::~TextLines() {
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

bool TextLines::next(std::string& line) {
  auto file = static_cast<gzFile>(file_);
  line.clear();
  char buffer[1 << 14];
  bool got_any = false;
  while (gzgets(file, buffer, sizeof buffer) != nullptr) {
    got_any = true;
    line += buffer;
    if (!line.empty() && line.back() == '\n') break;
  }
  int status = Z_OK;
  gzerror(file, &status);
  if (status != Z_OK && status != Z_STREAM_END)
    throw InputError(name_, line_number_ + 1, "", "corrupt or truncated gzip stream");
  if (!got_any) return false;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  ++line_number_;
  return true;
}

}  // namespace routegraph::evaluation::detail
