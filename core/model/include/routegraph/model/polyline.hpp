#pragma once
// Look-ups by distance along a polyline (metres along it from its first point), the one home
// of this arithmetic: Topology::point_at walks the polyline once per call; callers that look up
// many points on the same lines (the path-shape localizer's particles) keep each line's arc
// lengths and binary-search them.
#include <cstddef>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::model {

/// Arc length at each vertex of `line`, metres: 0 at the first, the polyline's length at the
/// last; empty for an empty line.
std::vector<double> arc_lengths(const std::vector<Vec2>& line);

/// The segment line[i - 1] -> line[i] holding the point `offset` metres along the polyline,
/// returned as i in [1, arcs.size() - 1]; offsets before the start or past the end fall on the
/// first or last segment. arcs: arc_lengths(line) of a line of at least 2 points.
std::size_t segment_at(const std::vector<double>& arcs, double offset);

/// The point `offset` metres along the polyline, clamped to [0, length]. arcs: arc_lengths(line).
/// A line of one point gives that point, an empty line (0, 0).
Vec2 point_along(const std::vector<Vec2>& line, const std::vector<double>& arcs, double offset);

/// The same without kept arc lengths: walks the segments, linear in the line's points.
Vec2 point_along(const std::vector<Vec2>& line, double offset);

/// Direction of travel, radians counter-clockwise from +x, of the segment holding `offset`
/// (segment_at); 0 for a line of fewer than 2 points.
double heading_along(const std::vector<Vec2>& line, const std::vector<double>& arcs, double offset);

}  // namespace routegraph::model
