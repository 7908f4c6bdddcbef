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

/// A single segment with a caller-chosen tag: intersect() of segments is that of the two-point
/// polylines {tag, {a, b}}, without a vector per segment (noding a million segments).
struct TaggedSegment {
  std::size_t tag = 0;
  model::Vec2 a{0.0, 0.0}, b{0.0, 0.0};  ///< metres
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
/// At most 2^32 polylines of at most 2^32 points each.
std::vector<Crossing> intersect(const std::vector<TaggedPolyline>& polylines, const IntersectOptions& options = {});
/// The same for single segments (TaggedSegment).
std::vector<Crossing> intersect(const std::vector<TaggedSegment>& segments, const IntersectOptions& options = {});

}  // namespace routegraph::geometry
