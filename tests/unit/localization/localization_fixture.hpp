#pragma once
// Shared helpers for localizer tests: run a localizer over a simulated drive and score it
// against the simulation's truth.
#include <string>
#include <vector>

#include "routegraph/io/formats.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace routegraph::testing {

inline model::Graph reference_graph(const std::string& name) {
  return io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/" + name);
}

struct Score {
  std::size_t samples = 0;
  std::ptrdiff_t first_localized = -1;  ///< first sample from which the estimate stays mostly right
  double right_after = 0.0;             ///< share of samples right after first_localized
  double median_error_m = 0.0;          ///< position error after first_localized
  double driven_at_localized_m = 0.0;   ///< metres of truth path before first_localized
  double driven_m = 0.0;
  std::size_t max_active = 0;           ///< hypotheses, after localization
};

/// Right: the estimate is on the true directed corridor, or within `near_m` of the true position.
Score score_run(const model::Topology& topology, const simulation::SimulatedDrive& sim,
                const localization::LocalizerOptions& options = {}, double near_m = 5.0,
                std::size_t from_sample = 0);

}  // namespace routegraph::testing
