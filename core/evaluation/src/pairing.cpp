#include "routegraph/evaluation/pairing.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <unordered_map>

#include "routegraph/error.hpp"
#include "routegraph/drives/line_source.hpp"

namespace routegraph::evaluation {
namespace {

struct Scan {
  std::vector<double> ranges;
  double x = 0.0, y = 0.0, theta = 0.0;           // laser pose fields
  double odom_x = 0.0, odom_y = 0.0, odom_theta = 0.0;
  double t = 0.0;
  int line = 0;
};

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

bool number(std::string_view token, double& value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(value);
}

/// Every FLASER line of a CARMEN log (other lines skipped).
std::vector<Scan> read_scans(const std::filesystem::path& path) {
  drives::LineSource lines(path);
  std::vector<Scan> scans;
  std::string line;
  while (lines.next(line)) {
    const auto tokens = tokens_of(line);
    if (tokens.empty() || tokens.front() != "FLASER") continue;
    const auto bad = [&](const std::string& what) { return InputError(lines.name(), lines.line_number(), "", what); };
    double count = 0.0;
    if (tokens.size() < 2 || !number(tokens[1], count) || count < 0 || count != std::floor(count) || count > 100000)
      throw bad("FLASER reading count is missing or not a count");
    const auto n = static_cast<std::size_t>(count);
    if (tokens.size() < 2 + n + 7) throw bad("FLASER line is too short for its " + std::to_string(n) + " readings");
    Scan scan;
    scan.line = lines.line_number();
    scan.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      if (!number(tokens[2 + i], scan.ranges[i])) throw bad("FLASER range reading is not a finite number");
    double pose[7];
    for (std::size_t i = 0; i < 7; ++i)
      if (!number(tokens[2 + n + i], pose[i])) throw bad("FLASER pose or timestamp is not a finite number");
    scan.x = pose[0], scan.y = pose[1], scan.theta = pose[2];
    scan.odom_x = pose[3], scan.odom_y = pose[4], scan.odom_theta = pose[5];
    scan.t = pose[6];
    scans.push_back(std::move(scan));
  }
  return scans;
}

/// Hash of the readings' bits (equal numbers, equal bits: -0 does not occur in range data, and
/// it would only cost a missed pairing, reported as an error).
struct RangesHash {
  std::size_t operator()(const std::vector<double>& ranges) const {
    std::size_t h = ranges.size();
    for (double r : ranges) {
      std::uint64_t bits;
      std::memcpy(&bits, &r, sizeof bits);
      h ^= std::hash<std::uint64_t>{}(bits) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};

}  // namespace

drives::Drive ScanPairing::truth_drive() const {
  drives::Drive drive;
  drive.source = "scan pairing";
  drive.pose_source = drives::PoseSource::laser_lines;
  for (const ScanPair& p : pairs) drive.samples.push_back({p.t, p.x, p.y, p.theta, std::nullopt, std::nullopt});
  return drive;
}

ScanPairing pair_by_scans(const std::filesystem::path& raw_log, const std::filesystem::path& corrected_log) {
  const std::vector<Scan> raw = read_scans(raw_log);
  const std::vector<Scan> corrected = read_scans(corrected_log);
  std::unordered_map<std::vector<double>, std::vector<std::size_t>, RangesHash> by_ranges;
  for (std::size_t i = 0; i < raw.size(); ++i) by_ranges[raw[i].ranges].push_back(i);

  ScanPairing pairing;
  pairing.raw_scans = raw.size();
  pairing.corrected_scans = corrected.size();
  std::size_t next_raw = 0;  // pairs keep file order
  for (std::size_t c = 0; c < corrected.size(); ++c) {
    const Scan& scan = corrected[c];
    const auto found = by_ranges.find(scan.ranges);
    std::optional<std::size_t> match;
    if (found != by_ranges.end()) {
      for (std::size_t r : found->second)
        if (r >= next_raw) {
          match = r;
          break;
        }
      if (found->second.size() > 1) ++pairing.ambiguous;
    }
    if (!match)
      throw InputError(corrected_log.string(), scan.line, "",
                       "no FLASER line of " + raw_log.string() + " (after the previous pair) has these " +
                           std::to_string(scan.ranges.size()) + " range readings");
    const Scan& r = raw[*match];
    pairing.pairs.push_back({*match, c, r.line, scan.line, r.t, r.odom_x, r.odom_y, r.odom_theta, scan.x, scan.y,
                             scan.theta});
    next_raw = *match + 1;
  }
  return pairing;
}

}  // namespace routegraph::evaluation
