#pragma once
// Corridor width estimate from side range readings: a histogram of the most recent
// left+right distances (Röfer's histogram approach for the acceptance areas, RouteLoc paper
// section III). The median of a histogram is robust against the long readings seen where a
// side corridor, a door or an open hall is passing by.
#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

namespace routegraph::corners {

class CorridorWidthEstimator {
 public:
  /// window: how many recent widths count (>= 1); bin_m: histogram bin width in metres (> 0);
  /// max_width_m: widths above it are ignored (not a corridor). Throws ContractError otherwise.
  CorridorWidthEstimator(std::size_t window, double bin_m, double max_width_m);

  /// Adds one width in metres (left + right). Values <= 0, non-finite or above max_width_m
  /// are ignored; returns whether the value was taken.
  bool add(double width_m);
  /// Metres: the median of the recent widths, as the centre of its histogram bin;
  /// nullopt if no width has been taken yet.
  std::optional<double> median() const;
  std::size_t size() const { return recent_.size(); }
  void clear();

 private:
  std::size_t window_;
  double bin_m_, max_width_m_;
  std::deque<std::size_t> recent_;   // bin index of each recent width, oldest first
  std::vector<std::size_t> counts_;  // histogram over bins
};

}  // namespace routegraph::corners
