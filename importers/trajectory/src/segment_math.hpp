#pragma once
// Plain double geometry on straight segments for the trajectory importer (metres).
#include <algorithm>
#include <cmath>
#include <optional>

#include "routegraph/model/graph.hpp"

namespace routegraph::importers::detail {

using model::Vec2;

/// Parameter in [0, 1] of the point of segment a-b nearest to p (0 for a degenerate segment).
inline double project_param(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return 0.0;
  return std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
}

/// Distance from p to the segment a-b.
inline double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - (a + project_param(p, a, b) * (b - a))).norm();
}

inline double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Parameter s in (0, 1) on p-q of a proper crossing with segment a-b (both interiors), if any.
inline std::optional<double> crossing_param(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 r = q - p, s = b - a;
  const double denom = cross(r, s);
  if (std::abs(denom) < 1e-12) return std::nullopt;  // parallel: overlaps are handled by snapping
  const double t = cross(a - p, s) / denom;
  const double u = cross(a - p, r) / denom;
  constexpr double kInterior = 1e-9;
  if (t <= kInterior || t >= 1 - kInterior || u <= kInterior || u >= 1 - kInterior) return std::nullopt;
  return t;
}

/// Unsigned turn in degrees [0, 180] from direction u to direction v (0 for degenerate ones).
inline double turn_deg(const Vec2& u, const Vec2& v) {
  const double nu = u.norm(), nv = v.norm();
  if (nu <= 0.0 || nv <= 0.0) return 0.0;
  return std::acos(std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace routegraph::importers::detail
