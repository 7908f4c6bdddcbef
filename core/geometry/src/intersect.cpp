// The only translation unit of RouteGraph that includes CGAL (it compiles slowly).
#include "routegraph/geometry/intersect.hpp"

#include <CGAL/Bbox_2.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <variant>

namespace routegraph::geometry {
namespace {

// Segments are kept and tested in the inexact-constructions kernel: its predicates
// (do_intersect, collinear, equality) are exact, filtered with interval arithmetic, and need no
// heap per point. Only a crossing point that is not a shared vertex is constructed exactly.
using Fast = CGAL::Exact_predicates_inexact_constructions_kernel;
using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Fast::Point_2;
using Segment = Fast::Segment_2;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;

// One non-degenerate segment of an input polyline.
struct SegmentRef {
  std::size_t polyline = 0;  // index into the input vector
  std::size_t vertex = 0;    // the segment runs from points[vertex] to points[vertex + 1]
  Segment segment;
};

bool finite(const model::Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Near the first or last point of the polyline (where it ends at its node).
bool near_end(const TaggedPolyline& line, const model::Vec2& p, double tolerance) {
  return (p - line.points.front()).norm() <= tolerance || (p - line.points.back()).norm() <= tolerance;
}

model::Vec2 to_vec(const Point& p) { return {p.x(), p.y()}; }
model::Vec2 to_vec(const Exact::Point_2& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }
Exact::Segment_2 to_exact(const Segment& s) {
  return {Exact::Point_2(s.source().x(), s.source().y()), Exact::Point_2(s.target().x(), s.target().y())};
}

// Shortcut for the common case of two segments sharing a vertex (every pair of corridors at
// a node, consecutive segments along a line): unless they run along each other from there,
// they meet only at that vertex. Avoids an exact construction per pair. Returns false if the
// shortcut does not apply.
bool shared_vertex_only(const Segment& a, const Segment& b, Point& shared) {
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k)
      if (a.vertex(i) == b.vertex(k)) {
        const Point& a_far = a.vertex(1 - i);
        const Point& b_far = b.vertex(1 - k);
        if (CGAL::collinear(a_far, a.vertex(i), b_far) &&
            !CGAL::collinear_are_strictly_ordered_along_line(a_far, a.vertex(i), b_far))
          return false;  // they overlap
        shared = a.vertex(i);
        return true;
      }
  return false;
}

// The meeting point of two segments that intersect: the point itself, or the midpoint of a
// collinear overlap (an overlap is one meeting, wherever it is), constructed exactly and then
// rounded to doubles.
std::optional<model::Vec2> meeting_point(const Segment& a, const Segment& b) {
  Point shared;
  if (shared_vertex_only(a, b, shared)) return to_vec(shared);
  const auto result = CGAL::intersection(to_exact(a), to_exact(b));
  if (!result) return std::nullopt;
  if (const auto* p = boost::get<Exact::Point_2>(&*result)) return to_vec(*p);
  if (const auto* s = boost::get<Exact::Segment_2>(&*result)) return to_vec(CGAL::midpoint(s->source(), s->target()));
  return std::nullopt;
}

}  // namespace

std::vector<Crossing> intersect(const std::vector<TaggedPolyline>& polylines, const IntersectOptions& options) {
  std::size_t most = 0;
  for (const auto& line : polylines) most += line.points.empty() ? 0 : line.points.size() - 1;
  std::vector<SegmentRef> segments;
  std::vector<Box> boxes;
  segments.reserve(most);
  boxes.reserve(most);
  for (std::size_t l = 0; l < polylines.size(); ++l) {
    const auto& points = polylines[l].points;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const model::Vec2& p = points[k];
      const model::Vec2& q = points[k + 1];
      if (!finite(p) || !finite(q) || p == q) continue;  // skipped: not finite or degenerate
      boxes.emplace_back(CGAL::Bbox_2(std::min(p.x(), q.x()), std::min(p.y(), q.y()), std::max(p.x(), q.x()),
                                      std::max(p.y(), q.y())),
                         segments.size());
      segments.push_back({l, k, Segment(Point(p.x(), p.y()), Point(q.x(), q.y()))});
    }
  }

  std::vector<Crossing> crossings;
  auto on_candidate = [&](const Box& box_a, const Box& box_b) {
    const SegmentRef& a = segments[box_a.info()];
    const SegmentRef& b = segments[box_b.info()];
    const TaggedPolyline& line_a = polylines[a.polyline];
    const TaggedPolyline& line_b = polylines[b.polyline];
    if (line_a.tag == line_b.tag) return;  // same polyline (or same caller tag)
    if (!CGAL::do_intersect(a.segment, b.segment)) return;  // exact, filtered predicate
    const auto point = meeting_point(a.segment, b.segment);
    if (!point) return;
    const double tolerance = options.endpoint_tolerance_m;
    if (near_end(line_a, *point, tolerance) && near_end(line_b, *point, tolerance)) return;  // common node
    crossings.push_back({std::min(line_a.tag, line_b.tag), std::max(line_a.tag, line_b.tag), *point});
  };
  // Closed boxes: touching boxes (a T, a horizontal and a vertical segment) are candidates too.
  // Cutoff (below it CGAL scans instead of splitting further): 1000, not CGAL's default 10:
  // 6 % fewer instructions for all of `validate` on a 100k-node street grid (issue 18,
  // docs/performance.md). The pairs reported are the same; only their order changes, and the
  // crossings are sorted below.
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), on_candidate, std::ptrdiff_t(1000),
                                CGAL::Box_intersection_d::CLOSED);

  // Deterministic order; a meeting at an interior vertex is found by two segments: keep one.
  auto key = [](const Crossing& c) { return std::tuple(c.tag_a, c.tag_b, c.point.x(), c.point.y()); };
  std::sort(crossings.begin(), crossings.end(), [&](const Crossing& l, const Crossing& r) { return key(l) < key(r); });
  crossings.erase(std::unique(crossings.begin(), crossings.end(),
                              [&](const Crossing& l, const Crossing& r) { return key(l) == key(r); }),
                  crossings.end());
  return crossings;
}

}  // namespace routegraph::geometry
