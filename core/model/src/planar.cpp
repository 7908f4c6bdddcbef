#include "routegraph/model/planar.hpp"

namespace routegraph::model {

double wrap_angle(double radians) {
  constexpr double kFullTurn = 2.0 * std::numbers::pi;
  double a;
  if (std::abs(radians) <= kFullTurn) {
    // The same value as std::remainder(radians, kFullTurn), several times faster (junction
    // angles and the localizer's angle fits call this millions of times): the quotient rounds
    // to 0 or +-1 (ties to even: 0), and radians -+ kFullTurn is exact (Sterbenz lemma).
    if (radians > 0.5 * kFullTurn) a = radians - kFullTurn;
    else if (radians < -0.5 * kFullTurn) a = radians + kFullTurn;
    else a = radians;
    if (a == 0.0) a = std::copysign(0.0, radians);  // IEEE remainder: a zero takes the sign of x
  } else {
    a = std::remainder(radians, kFullTurn);  // [-pi, pi]; NaN for NaN and infinities
  }
  if (a <= -std::numbers::pi) a += kFullTurn;
  return a;
}

PolylinePoint nearest_on_polyline(const Vec2& p, const std::vector<Vec2>& line) {
  PolylinePoint best;
  double walked = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double length = (line[i + 1] - line[i]).norm();
    const SegmentPoint at = nearest_on_segment(p, line[i], line[i + 1]);
    if (at.distance < best.distance) best = {at.distance, walked + at.t * length, i, at.point};
    walked += length;
  }
  return best;
}

}  // namespace routegraph::model
