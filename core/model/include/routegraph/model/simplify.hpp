#pragma once
// Douglas-Peucker simplification of polylines, shared by every importer that straightens lines
// (trajectory legs, the topology builder's chains, occupancy skeleton chains).
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::model {

/// Must the span points[first..last] be split even though every point is within the tolerance
/// of its chord? (e.g. the chord leaves free space). first < last.
using SplitTest = std::function<bool(std::size_t first, std::size_t last)>;

/// Indices of the points Douglas-Peucker keeps, ascending, first and last always included
/// (empty for no points, {0} for one). A span is split at its point farthest from the chord
/// (point-to-segment distance in metres, so a U-turn splits; for a closed span whose ends
/// coincide, the distance to that end) while that distance exceeds `tolerance` (metres, >= 0)
/// or `must_split` says so. Iterative: a million points take no stack.
std::vector<std::size_t> douglas_peucker(std::span<const Vec2> points, double tolerance,
                                         const SplitTest& must_split = {});

}  // namespace routegraph::model
