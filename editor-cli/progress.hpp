#pragma once
// Progress of long work on a terminal: a single self-overwriting line on stderr, shown only when
// stderr is a terminal and --quiet is not given (so pipes, logs and tests stay clean).
#include <chrono>
#include <cstddef>
#include <string>

namespace routegraph::cli {

class Progress {
 public:
  /// `what` names the work ("localizing"); `total` units of work (0: unknown).
  Progress(bool quiet, std::string what, std::size_t total);
  ~Progress();
  /// Reports `done` units; redraws at most every 0.2 s.
  void update(std::size_t done);
  /// Clears the line.
  void finish();

 private:
  bool enabled_;
  std::string what_;
  std::size_t total_;
  std::chrono::steady_clock::time_point last_;
  bool drawn_ = false;
};

}  // namespace routegraph::cli
