#include "routegraph/model/corridor_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "routegraph/model/planar.hpp"

namespace routegraph::model {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

CorridorIndex::CorridorIndex(const Topology& topology) {
  const auto corridors = topology.corridors();
  for (DirectedIndex c = 0; c < corridors.size(); ++c) {
    const DirectedCorridor& corridor = corridors[c];
    if (!corridor.forward && corridor.reverse != kNone) continue;  // same line as its forward twin
    double along = 0.0;
    for (std::size_t k = 1; k < corridor.polyline.size(); ++k) {
      const Vec2& a = corridor.polyline[k - 1];
      const Vec2& b = corridor.polyline[k];
      if (finite(a) && finite(b)) segments_.push_back(Segment{a, b, along, c});
      along += (b - a).norm();
    }
  }
  if (segments_.empty()) return;
  Vec2 lo = segments_.front().a, hi = lo;
  for (const Segment& s : segments_) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
  }
  const double width = hi.x() - lo.x(), height = hi.y() - lo.y();
  const double n = static_cast<double>(segments_.size());
  // About one segment per cell; at least extent / n so that a line of segments gets n cells.
  cell_ = std::max({std::sqrt(width * height / n), std::max(width, height) / n, 1e-9});
  min_ = lo;
  columns_ = static_cast<int>(std::floor(width / cell_)) + 1;
  rows_ = static_cast<int>(std::floor(height / cell_)) + 1;

  const auto cells_of = [&](const Segment& s, auto&& visit) {
    int x0, y0, x1, y1;
    cell_of(std::min(s.a.x(), s.b.x()), std::min(s.a.y(), s.b.y()), x0, y0);
    cell_of(std::max(s.a.x(), s.b.x()), std::max(s.a.y(), s.b.y()), x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y) * columns_ + x);
  };
  const std::size_t cells = static_cast<std::size_t>(columns_) * rows_;
  cell_offsets_.assign(cells + 1, 0);
  for (const Segment& s : segments_) cells_of(s, [&](std::size_t cell) { ++cell_offsets_[cell + 1]; });
  for (std::size_t k = 0; k < cells; ++k) cell_offsets_[k + 1] += cell_offsets_[k];
  cell_list_.resize(cell_offsets_.back());
  std::vector<std::uint32_t> fill(cell_offsets_.begin(), cell_offsets_.end() - 1);
  for (std::uint32_t i = 0; i < segments_.size(); ++i)
    cells_of(segments_[i], [&](std::size_t cell) { cell_list_[fill[cell]++] = i; });
}

std::uint32_t CorridorIndex::cell_of(double x, double y, int& cx, int& cy) const {
  const auto clamp_cell = [](double v, int count) {
    if (!(v > 0.0)) return 0;  // also NaN
    return static_cast<int>(std::min(std::floor(v), static_cast<double>(count - 1)));
  };
  cx = clamp_cell((x - min_.x()) / cell_, columns_);
  cy = clamp_cell((y - min_.y()) / cell_, rows_);
  return static_cast<std::uint32_t>(cy) * columns_ + cx;
}

std::optional<CorridorPoint> CorridorIndex::nearest(const Vec2& p) const {
  return nearest(p, [](DirectedIndex) { return true; });
}

std::optional<CorridorPoint> CorridorIndex::nearest(const Vec2& p,
                                                    const std::function<bool(DirectedIndex)>& accept) const {
  if (segments_.empty() || !finite(p)) return std::nullopt;
  int cx, cy;
  cell_of(p.x(), p.y(), cx, cy);
  std::optional<CorridorPoint> best;
  std::uint32_t best_segment = 0;
  const auto test = [&](std::uint32_t i) {
    const Segment& s = segments_[i];
    const SegmentPoint at = nearest_on_segment(p, s.a, s.b);
    if (best && (at.distance > best->distance || (at.distance == best->distance && i >= best_segment))) return;
    if (!accept(s.corridor)) return;
    best = CorridorPoint{s.corridor, s.along + at.t * (s.b - s.a).norm(), at.distance, at.point};
    best_segment = i;
  };
  const auto visit = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= columns_ || y >= rows_) return;
    const std::size_t cell = static_cast<std::size_t>(y) * columns_ + x;
    for (std::uint32_t k = cell_offsets_[cell]; k < cell_offsets_[cell + 1]; ++k) test(cell_list_[k]);
  };
  const int rings = std::max(columns_, rows_);
  for (int r = 0; r <= rings; ++r) {
    if (r == 0) {
      visit(cx, cy);
    } else {
      for (int x = cx - r; x <= cx + r; ++x) {
        visit(x, cy - r);
        visit(x, cy + r);
      }
      for (int y = cy - r + 1; y <= cy + r - 1; ++y) {
        visit(cx - r, y);
        visit(cx + r, y);
      }
    }
    // Nothing unvisited is nearer than the covered box's inner sides (sides at the grid's edge
    // have nothing beyond them).
    double margin = std::numeric_limits<double>::infinity();
    bool whole = true;
    if (cx - r > 0) margin = std::min(margin, p.x() - (min_.x() + (cx - r) * cell_)), whole = false;
    if (cx + r < columns_ - 1) margin = std::min(margin, min_.x() + (cx + r + 1) * cell_ - p.x()), whole = false;
    if (cy - r > 0) margin = std::min(margin, p.y() - (min_.y() + (cy - r) * cell_)), whole = false;
    if (cy + r < rows_ - 1) margin = std::min(margin, min_.y() + (cy + r + 1) * cell_ - p.y()), whole = false;
    if (whole || (best && best->distance < margin)) break;
  }
  return best;
}

}  // namespace routegraph::model
