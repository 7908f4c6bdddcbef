#pragma once
// The one home for "which corridor is nearest to this point": a static uniform grid over the
// segments of a Topology's corridor polylines, built once, queried in about constant time for
// graphs of roughly even density (Topology::nearest_corridor, route snapping of `X,Y`).
//
// Frame: the graph's local metric frame (metres, x east, y north). Both directed corridors of a
// two-way pair share one line; only the forward (first) one is indexed and returned, as
// Topology::nearest_corridor always did. Ties (equal distance) go to the corridor and segment
// first in Topology order, so that results equal a linear scan's.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "routegraph/model/topology.hpp"

namespace routegraph::model {

class CorridorIndex {
 public:
  /// Indexes every corridor polyline of `topology`, which must outlive the index. Linear in the
  /// number of polyline segments (memory: a few cells per segment). Never throws for defective
  /// geometry: non-finite points are left out.
  explicit CorridorIndex(const Topology& topology);

  /// Nearest point on any indexed corridor (distance in metres, offset in metres along the
  /// polyline from the corridor's start); nullopt if there is none.
  std::optional<CorridorPoint> nearest(const Vec2& p) const;
  /// The same among the corridors for which accept(forward directed index) is true (e.g. those
  /// wide enough); nullopt if none is accepted.
  std::optional<CorridorPoint> nearest(const Vec2& p, const std::function<bool(DirectedIndex)>& accept) const;

  std::size_t segment_count() const noexcept { return segments_.size(); }
  double cell_size() const noexcept { return cell_; }

 private:
  struct Segment {
    Vec2 a, b;
    double along = 0.0;        // metres along the polyline where the segment starts
    DirectedIndex corridor = 0;
  };
  std::uint32_t cell_of(double x, double y, int& cx, int& cy) const;

  std::vector<Segment> segments_;  // in Topology order (the tie-break order)
  Vec2 min_{0.0, 0.0};
  double cell_ = 1.0;
  int columns_ = 0, rows_ = 0;
  std::vector<std::uint32_t> cell_offsets_, cell_list_;  // CSR: per cell, the segment indices
};

}  // namespace routegraph::model
