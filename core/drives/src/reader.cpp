#include <algorithm>
#include <cctype>

#include "readers.hpp"
#include "routegraph/error.hpp"

namespace routegraph::drives {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// True if the first non-blank, non-comment line is the CSV header.
bool starts_with_csv_header(const std::filesystem::path& path) {
  detail::LineSource lines(path);
  std::string line;
  while (lines.next(line)) {
    std::string_view text = detail::trim(line);
    if (text.empty() || text.front() == '#') continue;
    return detail::looks_like_csv_header(text);
  }
  return false;
}

DriveFormat choose_format(const std::filesystem::path& path) {
  std::filesystem::path name = path.filename();
  if (lower(name.extension().string()) == ".gz") name = name.stem();
  const std::string extension = lower(name.extension().string());
  if (extension == ".csv") return DriveFormat::csv;
  if (extension == ".log" || extension == ".clf") return DriveFormat::carmen;
  return starts_with_csv_header(path) ? DriveFormat::csv : DriveFormat::carmen;
}

}  // namespace

bool detail::looks_like_csv_header(std::string_view text) { return text.substr(0, 2) == "t," || text.substr(0, 2) == "t "; }

Drive read_drive(const std::filesystem::path& path, const ReadOptions& options) {
  detail::LineSource lines(path);  // opens first so that a missing file is reported as such
  DriveFormat format = options.format;
  if (format == DriveFormat::automatic) format = choose_format(path);
  auto parser = format == DriveFormat::csv ? detail::make_csv_parser(lines.name(), options)
                                          : detail::make_carmen_parser(lines.name(), options, false);
  std::vector<Sample> samples;
  std::string line;
  while (lines.next(line)) parser->add_line(line, lines.line_number(), samples);
  parser->finish(samples);
  Drive drive = std::move(parser->drive());
  drive.samples = std::move(samples);
  if (drive.samples.empty()) {
    throw InputError(lines.name(), lines.line_number() == 0
                                       ? "empty file: holds no samples"
                                       : format == DriveFormat::csv
                                             ? "holds no samples"
                                             : "holds no samples (no ODOM, FLASER or "
                                               "ROBOTLASER1 lines)");
  }
  return drive;
}

}  // namespace routegraph::drives
