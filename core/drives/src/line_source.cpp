#include "line_source.hpp"

#include <zlib.h>

#include <charconv>
#include <cstdio>
#include <cmath>
#include <fstream>

#include "routegraph/error.hpp"

namespace routegraph::drives {

bool is_gzip(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

LineSource::LineSource(const std::filesystem::path& path) : name_(path.string()) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(name_, "cannot open: not a readable file");
  compressed_ = is_gzip(path);
  // gzopen reads plain files transparently, so one code path serves both.
  gzFile file = gzopen(name_.c_str(), "rb");
  if (file == nullptr) throw InputError(name_, "cannot open");
  gzbuffer(file, 1 << 16);
  file_ = file;
  buffer_.resize(1 << 16);
}

LineSource::~LineSource() {
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

bool LineSource::next(std::string& line) {
  auto file = static_cast<gzFile>(file_);
  line.clear();
  bool got_any = false;
  for (;;) {
    char* chunk = gzgets(file, buffer_.data(), static_cast<int>(buffer_.size()));
    if (chunk == nullptr) break;
    got_any = true;
    line.append(chunk);
    if (!line.empty() && line.back() == '\n') break;  // else: a line longer than the buffer
  }
  int code = Z_OK;
  const char* message = gzerror(file, &code);
  if (code != Z_OK && code != Z_STREAM_END) {
    throw InputError(name_, line_number_ + 1, "",
                     std::string(compressed_ ? "corrupt or truncated gzip data: "
                                             : "read error: ") +
                         (message != nullptr ? message : "unknown"));
  }
  if (!got_any) return false;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  ++line_number_;
  return true;
}

}  // namespace routegraph::drives

namespace routegraph::drives::detail {

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

bool parse_finite(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

bool parse_count(std::string_view token, std::size_t& value) {
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end && !token.empty();
}

void BadLines::report(const std::string& source, int line, const std::string& message) {
  InputError error(source, line, "", message);
  if (!skip_) throw error;
  ++drive_.skipped_lines;
  if (drive_.warnings.size() < Drive::kMaxWarnings) drive_.warnings.emplace_back(error.what());
}

std::optional<std::string> bad_pose(const char* what, double x, double y, double theta) {
  constexpr double kMaxCoordinate = 1e9, kMaxHeading = 1e4;  // metres (validation refuses beyond 1e7), radians
  if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate)
    return std::string(what) + " pose is beyond 1e9 m from the origin";
  if (std::abs(theta) > kMaxHeading) return std::string(what) + " heading is beyond 1e4 rad";
  return std::nullopt;
}

namespace {
std::string seconds(double value, int digits) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}
}  // namespace

std::optional<std::string> TimeKeeper::take(const char* what, double t, int line, double& out) {
  if (started_ && (t == 0.0 || t < last_)) {
    if (t != 0.0 && last_ - t > tolerance_s_)
      return std::string(what) + " timestamp " + seconds(t, 10) + " goes back " + seconds(last_ - t, 3) +
             " s from line " + std::to_string(last_line_) + " (" + seconds(last_, 10) +
             "); time must not run backwards by more than " + seconds(tolerance_s_, 3) + " s";
    ++drive_.time_repairs;
    out = last_;
    return std::nullopt;
  }
  started_ = true;
  last_ = t;
  last_line_ = line;
  out = t;
  return std::nullopt;
}

}  // namespace routegraph::drives::detail
