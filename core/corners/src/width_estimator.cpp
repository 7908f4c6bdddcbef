#include <algorithm>
#include <cmath>

#include "routegraph/error.hpp"
#include "routegraph/corners/corridor_width.hpp"

namespace routegraph::corners {

CorridorWidthEstimator::CorridorWidthEstimator(std::size_t window, double bin_m, double max_width_m)
    : window_(window), bin_m_(bin_m), max_width_m_(max_width_m) {
  if (window == 0 || !(bin_m > 0.0) || !(max_width_m > bin_m) || !std::isfinite(max_width_m))
    throw ContractError("CorridorWidthEstimator: need window >= 1, bin > 0 and max width > bin");
  counts_.assign(static_cast<std::size_t>(std::ceil(max_width_m / bin_m)) + 1, 0);
}

bool CorridorWidthEstimator::add(double width_m) {
  if (!std::isfinite(width_m) || width_m <= 0.0 || width_m > max_width_m_) return false;
  const auto bin = std::min(counts_.size() - 1, static_cast<std::size_t>(width_m / bin_m_));
  recent_.push_back(bin);
  ++counts_[bin];
  if (recent_.size() > window_) {
    --counts_[recent_.front()];
    recent_.pop_front();
  }
  return true;
}

std::optional<double> CorridorWidthEstimator::median() const {
  if (recent_.empty()) return std::nullopt;
  const std::size_t half = (recent_.size() + 1) / 2;  // the lower median for even counts
  std::size_t seen = 0;
  for (std::size_t bin = 0; bin < counts_.size(); ++bin) {
    seen += counts_[bin];
    if (seen >= half) return (static_cast<double>(bin) + 0.5) * bin_m_;
  }
  return std::nullopt;  // unreachable: counts_ sums to recent_.size()
}

void CorridorWidthEstimator::clear() {
  recent_.clear();
  counts_.assign(counts_.size(), 0);
}

}  // namespace routegraph::corners
