#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace routegraph::cli {

Progress::Progress(bool quiet, std::string what, std::size_t total)
    : enabled_(!quiet && ::isatty(STDERR_FILENO) == 1), what_(std::move(what)), total_(total),
      last_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  drawn_ = true;
  if (total_ > 0)
    std::fprintf(stderr, "\r%s: %zu / %zu (%.0f %%)", what_.c_str(), done, total_, 100.0 * done / total_);
  else
    std::fprintf(stderr, "\r%s: %zu", what_.c_str(), done);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || !drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace routegraph::cli
