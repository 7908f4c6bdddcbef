#pragma once
// Thin wrappers around CGAL's exact predicates and constructions. No CGAL type appears here:
// inputs and outputs are plain doubles (metres) and indices.
#include <cstddef>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::geometry {

/// A polyline with a caller-chosen tag (e.g. a corridor index).
struct TaggedPolyline {
  std::size_t tag = 0;
  std::vector<model::Vec2> points;  ///< metres, at least 2
};

/// A point where two polylines meet.
struct Crossing {
  std::size_t tag_a = 0, tag_b = 0;  ///< tag_a < tag_b
  model::Vec2 point{0.0, 0.0};       ///< metres (rounded from the exact intersection)
};

struct IntersectOptions {
  /// Meetings closer than this to an end point of *both* polylines are not reported (they
  /// share a node there). Metres.
  double endpoint_tolerance_m = 1e-6;
};

/// All pairwise crossings between different polylines (exact segment intersection predicates,
/// CGAL Epeck kernel, candidate pairs from a sweep over bounding boxes). Touching and
/// overlapping segments count as crossings. Never throws for valid finite input; points that
/// are not finite are skipped.
std::vector<Crossing> intersect(const std::vector<TaggedPolyline>& polylines, const IntersectOptions& options = {});

}  // namespace routegraph::geometry
