// CrossCheckLocalizer (cross_check.hpp): the corner engine and the path-shape engine side by
// side, localized only where they agree.
#include "routegraph/localization/cross_check.hpp"

#include <algorithm>
#include <cmath>

#include "routegraph/error.hpp"

namespace routegraph::localization {
namespace {

// Which estimate cross_check() reports where the engines disagree: the corner engine's unless the
// shape engine's is more confident (or the corner engine has none).
bool reports_corners(const std::optional<Estimate>& by_corners, const std::optional<Estimate>& by_shape) {
  return by_corners && (!by_shape || by_corners->confidence >= by_shape->confidence);
}

}  // namespace

std::optional<Estimate> cross_check(const std::optional<Estimate>& by_corners, const std::optional<Estimate>& by_shape,
                                    double agree_m) {
  if (!by_corners && !by_shape) return std::nullopt;
  const double corners = by_corners ? by_corners->confidence : 0.0;
  const double shape = by_shape ? by_shape->confidence : 0.0;
  const bool agree = by_corners && by_shape && (by_corners->position - by_shape->position).norm() <= agree_m;
  // Agreeing: the place is the corner engine's, which names the junction it came through (what
  // the route assistant needs); docs/localization.md has how precise each is.
  Estimate best = agree || reports_corners(by_corners, by_shape) ? *by_corners : *by_shape;
  best.confidence = agree ? std::max(corners, shape) : std::min({corners, shape, 1.0 - std::max(corners, shape)});
  return best;
}

CrossCheckLocalizer::CrossCheckLocalizer(const model::Topology& topology, const CrossCheckOptions& options)
    : options_(options), corners_(topology, options.corners), shape_(topology, options.shape, options.corners.generalizer) {
  if (!(options_.agree_m > 0.0) || !std::isfinite(options_.agree_m))
    throw ContractError("cross-check localizer: agree_m must be positive and finite");
  if (!(options_.confident >= 0.0 && options_.confident <= 1.0))
    throw ContractError("cross-check localizer: confident must be in [0, 1]");
}

void CrossCheckLocalizer::add(const drives::Sample& sample) {
  corners_.add(sample);
  shape_.add(sample);
}

std::optional<Estimate> CrossCheckLocalizer::estimate() const {
  return cross_check(corners_.estimate(), shape_.estimate(), options_.agree_m);
}

std::vector<Estimate> CrossCheckLocalizer::alternatives(std::size_t k) const {
  std::vector<Estimate> result;
  if (k == 0) return result;
  const auto best = estimate();
  if (!best) return result;
  result.push_back(*best);
  if (k == 1) return result;
  // Places either engine holds elsewhere: the other engine does not confirm them, so each is
  // bounded as an unconfirmed estimate is (cross_check()).
  std::vector<Estimate> candidates = corners_.alternatives(k);
  const std::vector<Estimate> by_shape = shape_.alternatives(k);
  candidates.insert(candidates.end(), by_shape.begin(), by_shape.end());
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Estimate& a, const Estimate& b) { return a.confidence > b.confidence; });
  for (Estimate candidate : candidates) {
    if (result.size() == k) break;
    const bool elsewhere = std::none_of(result.begin(), result.end(), [&](const Estimate& e) {
      return (e.position - candidate.position).norm() <= options_.agree_m;
    });
    if (!elsewhere) continue;
    candidate.confidence = std::min(candidate.confidence, 1.0 - std::max(best->confidence, candidate.confidence));
    result.push_back(candidate);
  }
  std::stable_sort(result.begin() + 1, result.end(),
                   [](const Estimate& a, const Estimate& b) { return a.confidence > b.confidence; });
  return result;
}

void CrossCheckLocalizer::reset() {
  corners_.reset();
  shape_.reset();
}

}  // namespace routegraph::localization
