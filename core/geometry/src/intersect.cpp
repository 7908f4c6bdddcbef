// The only translation unit of RouteGraph that includes CGAL (it compiles slowly).
#include "routegraph/geometry/intersect.hpp"

#include <CGAL/Bbox_2.h>
#include <CGAL/Box_intersection_d/Box_traits_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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
// The bounding box of one non-degenerate segment of an input polyline, in CGAL's box traits'
// terms: 40 bytes, with the segment's place as its identity (CGAL's Box_with_info_d with an
// explicit id is 48, and a separate segment record per box made 144 bytes per segment with the
// copy box_self_intersection_d makes of the boxes).
struct Box {
  using NT = double;
  using ID = std::size_t;
  double lo[2], hi[2];
  std::uint32_t polyline;  // index into the input vector
  std::uint32_t vertex;    // the segment runs from points[vertex] to points[vertex + 1]
  static int dimension() { return 2; }
  double min_coord(int d) const { return lo[d]; }
  double max_coord(int d) const { return hi[d]; }
  ID id() const { return (ID(polyline) << 32) | vertex; }
};

// The input as polylines (intersect of TaggedPolyline) or as single segments (TaggedSegment).
struct PolylineInput {
  const std::vector<TaggedPolyline>& lines;
  std::size_t size() const { return lines.size(); }
  std::size_t tag(std::size_t l) const { return lines[l].tag; }
  std::size_t points(std::size_t l) const { return lines[l].points.size(); }
  const model::Vec2& point(std::size_t l, std::size_t k) const { return lines[l].points[k]; }
};
struct SegmentInput {
  const std::vector<TaggedSegment>& segments;
  std::size_t size() const { return segments.size(); }
  std::size_t tag(std::size_t l) const { return segments[l].tag; }
  static std::size_t points(std::size_t) { return 2; }
  const model::Vec2& point(std::size_t l, std::size_t k) const { return k == 0 ? segments[l].a : segments[l].b; }
};

bool finite(const model::Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Near the first or last point of the polyline (where it ends at its node).
template <class Input>
bool near_end(const Input& input, std::size_t l, const model::Vec2& p, double tolerance) {
  return (p - input.point(l, 0)).norm() <= tolerance || (p - input.point(l, input.points(l) - 1)).norm() <= tolerance;
}

Segment segment_of(const model::Vec2& p, const model::Vec2& q) { return {Point(p.x(), p.y()), Point(q.x(), q.y())}; }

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

template <class Input>
std::vector<Crossing> intersect_input(const Input& input, const IntersectOptions& options) {
  std::size_t most = 0;
  for (std::size_t l = 0; l < input.size(); ++l) most += input.points(l) == 0 ? 0 : input.points(l) - 1;
  std::vector<Box> boxes;
  boxes.reserve(most);
  for (std::size_t l = 0; l < input.size(); ++l)
    for (std::size_t k = 0; k + 1 < input.points(l); ++k) {
      const model::Vec2& p = input.point(l, k);
      const model::Vec2& q = input.point(l, k + 1);
      if (!finite(p) || !finite(q) || p == q) continue;  // skipped: not finite or degenerate
      boxes.push_back({{std::min(p.x(), q.x()), std::min(p.y(), q.y())},
                       {std::max(p.x(), q.x()), std::max(p.y(), q.y())},
                       static_cast<std::uint32_t>(l),
                       static_cast<std::uint32_t>(k)});
    }

  std::vector<Crossing> crossings;
  auto on_candidate = [&](const Box& a, const Box& b) {
    const std::size_t tag_a = input.tag(a.polyline), tag_b = input.tag(b.polyline);
    if (tag_a == tag_b) return;  // same polyline (or same caller tag)
    const Segment segment_a = segment_of(input.point(a.polyline, a.vertex), input.point(a.polyline, a.vertex + 1));
    const Segment segment_b = segment_of(input.point(b.polyline, b.vertex), input.point(b.polyline, b.vertex + 1));
    if (!CGAL::do_intersect(segment_a, segment_b)) return;  // exact, filtered predicate
    const auto point = meeting_point(segment_a, segment_b);
    if (!point) return;
    const double tolerance = options.endpoint_tolerance_m;
    if (near_end(input, a.polyline, *point, tolerance) && near_end(input, b.polyline, *point, tolerance)) return;  // common node
    crossings.push_back({std::min(tag_a, tag_b), std::max(tag_a, tag_b), *point});
  };
  // Closed boxes: touching boxes (a T, a horizontal and a vertical segment) are candidates too.
  // Cutoff (below it CGAL scans instead of splitting further): 1000, not CGAL's default 10:
  // 6 % fewer instructions for all of `validate` on a 100k-node street grid (issue 18,
  // docs/performance.md). The pairs reported are the same; only their order changes, and the
  // crossings are sorted below.
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), on_candidate, CGAL::Box_intersection_d::Box_traits_d<Box>(),
                                std::ptrdiff_t(1000), CGAL::Box_intersection_d::CLOSED);

  // Deterministic order; a meeting at an interior vertex is found by two segments: keep one.
  auto key = [](const Crossing& c) { return std::tuple(c.tag_a, c.tag_b, c.point.x(), c.point.y()); };
  std::sort(crossings.begin(), crossings.end(), [&](const Crossing& l, const Crossing& r) { return key(l) < key(r); });
  crossings.erase(std::unique(crossings.begin(), crossings.end(),
                              [&](const Crossing& l, const Crossing& r) { return key(l) == key(r); }),
                  crossings.end());
  return crossings;
}

}  // namespace

std::vector<Crossing> intersect(const std::vector<TaggedPolyline>& polylines, const IntersectOptions& options) {
  return intersect_input(PolylineInput{polylines}, options);
}

std::vector<Crossing> intersect(const std::vector<TaggedSegment>& segments, const IntersectOptions& options) {
  return intersect_input(SegmentInput{segments}, options);
}

}  // namespace routegraph::geometry
