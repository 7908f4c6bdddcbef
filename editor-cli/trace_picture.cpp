#include "trace_picture.hpp"

#include <cmath>
#include <limits>

namespace routegraph::cli {

io::SvgOverlay estimate_overlay() { return {"estimate", "localized estimate", {}, "#d62728", 2.5}; }

void add_estimate(io::SvgOverlay& overlay, const localization::TraceRow& row) {
  constexpr double kJumpM = 10.0;
  const model::Vec2 gap(std::numeric_limits<double>::quiet_NaN(), 0.0);
  if (!row.localized) {
    overlay.points.push_back(gap);
    return;
  }
  const model::Vec2& p = row.estimate->position;
  const bool after_point = !overlay.points.empty() && std::isfinite(overlay.points.back().x());
  if (after_point && (p - overlay.points.back()).norm() > kJumpM) overlay.points.push_back(gap);
  overlay.points.push_back(p);
}

}  // namespace routegraph::cli
