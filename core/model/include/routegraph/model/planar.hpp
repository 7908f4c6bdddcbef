#pragma once
// The planar kernel: the small plane geometry every module needs, written once (issue 13).
//
// Frame: any Cartesian frame in metres (x east, y north in a route graph's local frame).
// Angles: radians unless the name ends in _deg; a signed turn is positive to the left
// (counter-clockwise seen from above), the convention of model::Junction::angle_deg.
// Degenerate input (a zero-length segment or direction) gives the documented fallback, never
// NaN from a division; non-finite input gives non-finite output.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::model {

/// Degrees -> radians, as `degrees * pi / 180` (this exact rounding, so results are
/// reproducible wherever it is used).
inline double deg_to_rad(double degrees) { return degrees * std::numbers::pi / 180.0; }
/// Radians -> degrees, as `radians * 180 / pi`.
inline double rad_to_deg(double radians) { return radians * 180.0 / std::numbers::pi; }

/// An angle (e.g. heading difference b - a) wrapped to (-pi, pi], radians: std::remainder(x,
/// 2 pi) with -pi taken to pi, several times faster for |x| <= 2 pi. NaN for NaN and infinities.
double wrap_angle(double radians);
/// Degrees wrapped to (-180, 180], computed in degrees (exact: std::remainder is exact), so
/// that whole-degree inputs give whole-degree results.
inline double wrap_deg(double degrees) {
  const double a = std::remainder(degrees, 360.0);
  return a <= -180.0 ? a + 360.0 : a;
}
/// Unsigned difference of two angles in degrees, [0, 180]: |wrap_deg(a - b)|, for any range of
/// a and b; exact for |a - b| < 360 (tolerance comparisons of whole degrees stay exact).
inline double angle_difference_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

/// z of the cross product u x v: > 0 when v turns left of u.
inline double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Parameter t in [0, 1] of the point a + t (b - a) of segment a-b nearest to p (0 for a
/// degenerate segment a == b).
inline double project_param(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double length2 = d.squaredNorm();
  if (!(length2 > 0.0)) return 0.0;
  return std::clamp((p - a).dot(d) / length2, 0.0, 1.0);
}
/// The point of segment a-b nearest to p.
inline Vec2 project_onto_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return a + project_param(p, a, b) * (b - a);
}
/// Distance from p to segment a-b, metres (to a for a degenerate segment).
inline double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - project_onto_segment(p, a, b)).norm();
}

/// The point of a segment nearest to a point: its parameter, the point and the distance.
struct SegmentPoint {
  double t = 0.0;          ///< [0, 1] along a-b (project_param)
  Vec2 point{0.0, 0.0};    ///< a + t (b - a)
  double distance = 0.0;   ///< metres from p to point
};
inline SegmentPoint nearest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double t = project_param(p, a, b);
  const Vec2 q = a + t * (b - a);
  return {t, q, (p - q).norm()};
}

/// The point of a polyline nearest to a point (the one projection of a point onto a corridor
/// line: localization's view, evaluation's truth placement, the trajectory importer's widths).
struct PolylinePoint {
  double distance = std::numeric_limits<double>::infinity();  ///< metres; infinity: no segment
  double offset = 0.0;     ///< metres along the polyline from its first point
  std::size_t segment = 0; ///< index of the nearest segment (line[segment] - line[segment + 1])
  Vec2 point{0.0, 0.0};    ///< the nearest point
};
/// Scans every segment; ties go to the first segment. Fewer than 2 points: distance infinity,
/// offset 0, segment 0, point (0, 0).
PolylinePoint nearest_on_polyline(const Vec2& p, const std::vector<Vec2>& line);

/// Signed angle from direction u to direction v, radians in [-pi, pi], positive to the left (0
/// if either is zero).
inline double signed_angle(const Vec2& u, const Vec2& v) { return std::atan2(cross(u, v), u.dot(v)); }
/// Unsigned turn in degrees, [0, 180], from direction u to direction v (0 if either is zero).
inline double turn_deg(const Vec2& u, const Vec2& v) { return std::abs(rad_to_deg(signed_angle(u, v))); }
/// Unsigned turn in degrees at vertex b of the path a -> b -> c.
inline double turn_deg(const Vec2& a, const Vec2& b, const Vec2& c) { return turn_deg(b - a, c - b); }

/// Parameter s in (0, 1) on p-q of a proper crossing with segment a-b (both interiors, by
/// more than 1e-9 of either parameter), if any; parallel segments never cross here.
inline std::optional<double> crossing_param(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 r = q - p, s = b - a;
  const double denom = cross(r, s);
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const double t = cross(a - p, s) / denom;
  const double u = cross(a - p, r) / denom;
  constexpr double kInterior = 1e-9;
  if (t <= kInterior || t >= 1 - kInterior || u <= kInterior || u >= 1 - kInterior) return std::nullopt;
  return t;
}

}  // namespace routegraph::model
