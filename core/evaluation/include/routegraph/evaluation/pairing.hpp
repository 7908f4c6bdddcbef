#pragma once
// Ground truth for a raw log: pairing the scans of a raw CARMEN log (uncorrected wheel
// odometry, real timestamps) with those of its SLAM-corrected log (true poses, rounded
// timestamps) by their range readings, which the two files share (printed differently:
// `1.40` vs `1.4`, so they are compared as numbers).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "routegraph/drives/drive.hpp"

namespace routegraph::evaluation {

/// One corrected scan and the raw scan with the same readings.
struct ScanPair {
  std::size_t raw_scan = 0;        ///< index among the raw log's FLASER lines
  std::size_t corrected_scan = 0;  ///< index among the corrected log's FLASER lines
  int raw_line = 0, corrected_line = 0;  ///< 1-based line numbers
  double t = 0.0;                  ///< seconds, the raw scan's timestamp
  double raw_x = 0.0, raw_y = 0.0, raw_theta = 0.0;  ///< raw odometry pose (metres, radians)
  double x = 0.0, y = 0.0, theta = 0.0;              ///< corrected (true) pose, corrected log's frame
};

struct ScanPairing {
  std::vector<ScanPair> pairs;      ///< one per corrected scan, in file order (raw_scan increasing)
  std::size_t raw_scans = 0;        ///< FLASER lines in the raw log
  std::size_t corrected_scans = 0;  ///< FLASER lines in the corrected log
  /// Corrected scans whose readings occur in more than one raw scan (paired with the first one
  /// after the previous pair).
  std::size_t ambiguous = 0;

  /// The pairs as a truth drive: t = raw time, pose = corrected pose, no side ranges. Feed it to
  /// evaluate() with a trace of the raw log (paired by time).
  drives::Drive truth_drive() const;
};

/// Pairs every FLASER line of `corrected_log` with the first FLASER line of `raw_log`, after the
/// previous pair's, whose readings are equal as numbers (same count, each equal). Both files may
/// be gzip-compressed. Throws InputError for an unreadable file, a malformed FLASER line (naming
/// file and line), or a corrected scan that has no such raw scan (naming its line).
ScanPairing pair_by_scans(const std::filesystem::path& raw_log, const std::filesystem::path& corrected_log);

}  // namespace routegraph::evaluation
