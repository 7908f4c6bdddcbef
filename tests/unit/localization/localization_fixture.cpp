#include "localization_fixture.hpp"

#include <algorithm>

namespace routegraph::testing {

Score score_run(const model::Topology& topology, const simulation::SimulatedDrive& sim,
                const localization::LocalizerOptions& options, double near_m, std::size_t from_sample) {
  localization::RouteLocalizer localizer(topology, options);
  const std::size_t n = sim.drive.samples.size();
  std::vector<char> right(n, 0);
  std::vector<double> error(n, 1e9);
  std::vector<std::size_t> active(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    localizer.add(sim.drive.samples[i]);
    active[i] = localizer.active_hypotheses();
    const auto e = localizer.estimate();
    if (!e || e->confidence < options.confident) continue;
    const auto& truth = sim.truth[i];
    error[i] = (e->position - model::Vec2(truth.x, truth.y)).norm();
    right[i] = e->corridor == truth.corridor || error[i] <= near_m;
  }
  Score score;
  score.samples = n;
  std::vector<double> along(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    along[i] = along[i - 1] + std::hypot(sim.truth[i].x - sim.truth[i - 1].x, sim.truth[i].y - sim.truth[i - 1].y);
  score.driven_m = n ? along.back() : 0.0;
  // Localized from the first sample after which at least 90 % of the rest is right... the
  // earliest sample i (>= from_sample) that is right and from which the remaining share is best.
  std::vector<std::size_t> right_suffix(n + 1, 0);
  for (std::size_t i = n; i-- > 0;) right_suffix[i] = right_suffix[i + 1] + right[i];
  for (std::size_t i = from_sample; i < n; ++i) {
    if (!right[i]) continue;
    const double share = static_cast<double>(right_suffix[i]) / static_cast<double>(n - i);
    if (share >= 0.9) {
      score.first_localized = static_cast<std::ptrdiff_t>(i);
      score.right_after = share;
      score.driven_at_localized_m = along[i];
      break;
    }
  }
  if (score.first_localized >= 0) {
    std::vector<double> errors;
    for (std::size_t i = score.first_localized; i < n; ++i) {
      if (error[i] < 1e8) errors.push_back(error[i]);
      score.max_active = std::max(score.max_active, active[i]);
    }
    if (!errors.empty()) {
      std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
      score.median_error_m = errors[errors.size() / 2];
    }
  }
  return score;
}

}  // namespace routegraph::testing
