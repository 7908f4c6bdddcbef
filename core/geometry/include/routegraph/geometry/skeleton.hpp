#pragma once
// Medial axis of free space bounded by closed rings, and topology-preserving ring
// simplification: thin wrappers around CGAL (Segment_Delaunay_graph_2 and
// Polyline_simplification_2). No CGAL type appears here: inputs and outputs are plain doubles
// (metres, any Cartesian frame; the caller's) and indices.
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::geometry {

/// A closed ring: the last point joins the first (not repeated). Metres.
using Ring = std::vector<model::Vec2>;

/// Simplifies every ring so that no ring vertex moves further than tolerance_m from the
/// original ring (CGAL Polyline_simplification_2, squared-distance cost, stop above
/// tolerance_m^2), never making rings cross themselves or each other (the simplification runs
/// on a constrained triangulation of all rings; equal costs are broken by vertex position so
/// that the result depends on the input only). Rings keep their order and orientation; a ring that would
/// shrink below 3 vertices is returned unsimplified. Input rings must be simple and disjoint
/// except at shared vertices. tolerance_m <= 0 returns the input. Throws ContractError for a
/// non-finite tolerance or a non-finite point.
std::vector<Ring> simplify_rings(const std::vector<Ring>& rings, double tolerance_m);

struct MedialAxisOptions {
  /// Voronoi vertices closer than this to the nearest boundary segment are dropped with their
  /// edges (narrow gaps that nothing can drive through). Metres, >= 0.
  double min_clearance_m = 0.0;
};

/// The inner part of the Voronoi diagram of the ring segments: vertices with their clearance
/// (exact distance to the nearest boundary segment), edges as straight links between them.
struct MedialAxis {
  std::vector<model::Vec2> vertices;               ///< metres, caller's frame
  std::vector<double> clearance;                   ///< metres, one per vertex
  std::vector<std::array<std::size_t, 2>> edges;   ///< indices into vertices
};

/// Medial axis of the region bounded by `rings` (CGAL Segment_Delaunay_graph_2 of all ring
/// segments, filtered traits without intersections: segments may meet only at shared end
/// points). Keeps the Voronoi edges whose two end vertices are finite, satisfy `inside` and
/// have clearance >= options.min_clearance_m, and drops the bisectors that touch the
/// boundary (between a segment and its own end point, or two segments sharing an end point).
/// Parabolic arcs (point-segment bisectors) are returned as their chords. Vertices come
/// sorted by position (coincident ones merged), edges sorted and unique, so that the result
/// depends on the input only (CGAL's face order depends on memory addresses).
/// Rings with fewer than 3 vertices are ignored. Throws ContractError for non-finite points or
/// a negative min_clearance_m.
MedialAxis medial_axis(const std::vector<Ring>& rings,
                       const std::function<bool(const model::Vec2&)>& inside,
                       const MedialAxisOptions& options = {});

}  // namespace routegraph::geometry
