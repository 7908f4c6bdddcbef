// Medial axis (segment Voronoi diagram) and topology-preserving ring simplification. All CGAL
// of skeleton.hpp lives in this one translation unit (it compiles slowly).
#include "routegraph/geometry/skeleton.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyline_simplification_2/simplify.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>
#include <CGAL/Segment_Delaunay_graph_hierarchy_2.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "routegraph/error.hpp"

namespace routegraph::geometry {
namespace {

bool finite(const model::Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

void require_finite(const std::vector<Ring>& rings, const char* function) {
  for (const Ring& ring : rings)
    for (const model::Vec2& p : ring)
      if (!finite(p)) throw ContractError(std::string(function) + ": ring point is not finite");
}

// --- simplification -------------------------------------------------------------------------

namespace PS = CGAL::Polyline_simplification_2;
using SimplifyKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SimplifyTds = CGAL::Triangulation_data_structure_2<PS::Vertex_base_2<SimplifyKernel>,
                                                         CGAL::Constrained_triangulation_face_base_2<SimplifyKernel>>;
using SimplifyCdt = CGAL::Constrained_Delaunay_triangulation_2<SimplifyKernel, SimplifyTds, CGAL::Exact_predicates_tag>;
using SimplifyCt = CGAL::Constrained_triangulation_plus_2<SimplifyCdt>;

// CGAL's squared-distance cost plus a tiny tie-breaker derived from the vertex position.
// Grid outlines give many equal costs, and CGAL visits the constraints (hence breaks ties) in
// an order that depends on memory addresses; distinct costs make the result depend on the
// input only. The tie-breaker is below 1e-9 x tolerance^2, far below any real difference.
struct TieBrokenCost {
  double scale;
  template <class CDT>
  boost::optional<typename CDT::Geom_traits::FT> operator()(
      const CGAL::Constrained_triangulation_plus_2<CDT>& triangulation,
      typename CGAL::Constrained_triangulation_plus_2<CDT>::Vertices_in_constraint_iterator vertex) const {
    auto cost = PS::Squared_distance_cost()(triangulation, vertex);
    if (!cost) return cost;
    const auto& p = (*vertex)->point();
    std::uint64_t z = std::hash<double>()(p.x()) * 0x9E3779B97F4A7C15ull ^ std::hash<double>()(p.y());
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return *cost + scale * (static_cast<double>(z >> 11) / static_cast<double>(1ull << 53));
  }
};

// --- segment Voronoi diagram ----------------------------------------------------------------

using VoronoiKernel = CGAL::Simple_cartesian<double>;
using VoronoiTraits =
    CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<VoronoiKernel, CGAL::Field_with_sqrt_tag>;
using Voronoi = CGAL::Segment_Delaunay_graph_hierarchy_2<VoronoiTraits>;
using VPoint = VoronoiKernel::Point_2;

double squared_distance_to_site(const VPoint& p, const Voronoi::Site_2& site) {
  if (site.is_point()) return CGAL::squared_distance(p, site.point());
  return CGAL::squared_distance(p, VoronoiKernel::Segment_2(site.source(), site.target()));
}

// The bisector of these two sites touches the boundary: a segment and one of its own end
// points, or two segments meeting at an end point (the bisector starts on the boundary).
bool touches_boundary(const Voronoi::Site_2& a, const Voronoi::Site_2& b) {
  auto is_end_of = [](const VPoint& p, const Voronoi::Site_2& segment) {
    return p == segment.source() || p == segment.target();
  };
  if (a.is_point() && b.is_segment()) return is_end_of(a.point(), b);
  if (b.is_point() && a.is_segment()) return is_end_of(b.point(), a);
  if (a.is_segment() && b.is_segment())
    return is_end_of(a.source(), b) || is_end_of(a.target(), b);
  return false;
}

// The diagram's face order depends on memory addresses; sort vertices (by position, then
// clearance) and edges so that the result depends on the input only.
MedialAxis canonical(MedialAxis axis) {
  std::vector<std::size_t> order(axis.vertices.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& p = axis.vertices[a];
    const auto& q = axis.vertices[b];
    return std::tie(p.x(), p.y(), axis.clearance[a]) < std::tie(q.x(), q.y(), axis.clearance[b]);
  });
  MedialAxis sorted;
  std::vector<std::size_t> new_index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const model::Vec2& p = axis.vertices[order[i]];
    if (sorted.vertices.empty() || sorted.vertices.back() != p) {  // coincident vertices are one
      sorted.vertices.push_back(p);
      sorted.clearance.push_back(axis.clearance[order[i]]);
    }
    new_index[order[i]] = sorted.vertices.size() - 1;
  }
  for (const auto& [u, v] : axis.edges)
    if (new_index[u] != new_index[v])
      sorted.edges.push_back({std::min(new_index[u], new_index[v]), std::max(new_index[u], new_index[v])});
  std::sort(sorted.edges.begin(), sorted.edges.end());
  sorted.edges.erase(std::unique(sorted.edges.begin(), sorted.edges.end()), sorted.edges.end());
  return sorted;
}

}  // namespace

std::vector<Ring> simplify_rings(const std::vector<Ring>& rings, double tolerance_m) {
  if (!std::isfinite(tolerance_m)) throw ContractError("simplify_rings: tolerance is not finite");
  require_finite(rings, "simplify_rings");
  if (tolerance_m <= 0.0) return rings;

  SimplifyCt triangulation;
  std::vector<std::optional<SimplifyCt::Constraint_id>> ids(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (rings[r].size() < 3) continue;
    std::vector<SimplifyKernel::Point_2> points;
    points.reserve(rings[r].size());
    for (const model::Vec2& p : rings[r]) points.emplace_back(p.x(), p.y());
    ids[r] = triangulation.insert_constraint(points.begin(), points.end(), /*close=*/true);
  }
  PS::simplify(triangulation, TieBrokenCost{tolerance_m * tolerance_m * 1e-9},
               PS::Stop_above_cost_threshold(tolerance_m * tolerance_m));

  std::vector<Ring> simplified(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (!ids[r]) {
      simplified[r] = rings[r];
      continue;
    }
    Ring ring;
    for (auto it = triangulation.points_in_constraint_begin(*ids[r]);
         it != triangulation.points_in_constraint_end(*ids[r]); ++it)
      ring.emplace_back(it->x(), it->y());
    if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    simplified[r] = ring.size() >= 3 ? std::move(ring) : rings[r];
  }
  return simplified;
}

MedialAxis medial_axis(const std::vector<Ring>& rings, const std::function<bool(const model::Vec2&)>& inside,
                       const MedialAxisOptions& options) {
  require_finite(rings, "medial_axis");
  if (!(options.min_clearance_m >= 0.0) || !std::isfinite(options.min_clearance_m))
    throw ContractError("medial_axis: min_clearance_m must be finite and >= 0");

  std::vector<VPoint> points;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  for (const Ring& ring : rings) {
    if (ring.size() < 3) continue;
    const std::size_t first = points.size();
    for (const model::Vec2& p : ring) points.emplace_back(p.x(), p.y());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const std::size_t a = first + i, b = first + (i + 1) % ring.size();
      if (points[a] != points[b]) segments.emplace_back(a, b);
    }
  }
  MedialAxis axis;
  if (segments.empty()) return axis;

  Voronoi voronoi;
  voronoi.insert_segments(points, segments.begin(), segments.end());

  // Every finite face is a Voronoi vertex; keep those inside with enough clearance.
  constexpr std::size_t dropped = std::numeric_limits<std::size_t>::max();
  std::unordered_map<const void*, std::size_t> vertex_of_face;
  vertex_of_face.reserve(2 * points.size());
  for (auto f = voronoi.finite_faces_begin(); f != voronoi.finite_faces_end(); ++f) {
    const VPoint centre = voronoi.primal(f);
    const model::Vec2 position(centre.x(), centre.y());
    std::size_t index = dropped;
    if (finite(position) && inside(position)) {
      double squared = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) squared = std::min(squared, squared_distance_to_site(centre, f->vertex(k)->site()));
      const double clearance = std::sqrt(squared);
      if (clearance >= options.min_clearance_m) {
        index = axis.vertices.size();
        axis.vertices.push_back(position);
        axis.clearance.push_back(clearance);
      }
    }
    vertex_of_face.emplace(&*f, index);
  }

  for (auto e = voronoi.finite_edges_begin(); e != voronoi.finite_edges_end(); ++e) {
    const Voronoi::Face_handle face = e->first, other = face->neighbor(e->second);
    if (voronoi.is_infinite(face) || voronoi.is_infinite(other)) continue;
    const Voronoi::Site_2 a = face->vertex(Voronoi::ccw(e->second))->site();
    const Voronoi::Site_2 b = face->vertex(Voronoi::cw(e->second))->site();
    if (touches_boundary(a, b)) continue;
    const std::size_t u = vertex_of_face.at(&*face), v = vertex_of_face.at(&*other);
    if (u == dropped || v == dropped) continue;
    axis.edges.push_back({u, v});
  }
  return canonical(std::move(axis));
}

}  // namespace routegraph::geometry
