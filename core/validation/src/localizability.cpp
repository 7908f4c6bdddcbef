#include "routegraph/validation/localizability.hpp"

#include <algorithm>

namespace routegraph::validation {

Localizability assess_localizability(const model::Topology& topology, const AmbiguityOptions& options) {
  Localizability result;
  result.ambiguity = analyse_ambiguity(topology, options);
  const std::vector<int>& needed = result.ambiguity.corners_needed;

  std::size_t unique = 0;
  double corners = 0.0;
  for (const int k : needed) {
    if (k == 0) {
      ++result.never_unique;
    } else {
      ++unique;
      corners += k;
    }
  }
  if (!needed.empty()) result.never_unique_share = static_cast<double>(result.never_unique) / needed.size();
  if (unique > 0) result.mean_corners_needed = corners / static_cast<double>(unique);

  const auto corridors = topology.corridors();
  result.corridor_corners_needed.assign(corridors.size(), -1);
  for (model::JunctionIndex j = 0; j < needed.size(); ++j) {  // ordinary junctions come first
    int& best = result.corridor_corners_needed[topology.junction(j).out];
    const int k = needed[j];
    if (best == -1) best = k;
    else if (k != 0 && (best == 0 || k < best)) best = k;
  }
  double entered = 0.0, never = 0.0;
  for (model::DirectedIndex c = 0; c < corridors.size(); ++c) {
    const int k = result.corridor_corners_needed[c];
    if (k < 0) continue;
    entered += corridors[c].length;
    if (k == 0) never += corridors[c].length;
  }
  if (entered > 0.0) result.never_unique_length_share = never / entered;
  return result;
}

}  // namespace routegraph::validation
