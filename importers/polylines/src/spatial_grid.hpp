#pragma once
// A uniform hash grid of items (vertex ids, segment ids, node ids) for the near-neighbour
// queries of the builder (shared vertices, snapping, consolidation): a query looks at the cells
// within its radius, at most 3 x 3 when the cell is no smaller than the radius. Insertion is incremental
// (chained lists, one map entry per occupied cell, in a flat hash map). Distinct cells may share a hash slot;
// callers always check the true distance, so that only costs a candidate.
#include <cmath>
#include <cstdint>
#include <vector>

#include "routegraph/model/flat_index_map.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers::detail {

class SpatialGrid {
 public:
  /// cell_m > 0, metres. Coordinates must be finite and within 1e7 m (checked by cleaning).
  explicit SpatialGrid(double cell_m) : cell_(cell_m) {}

  double cell() const noexcept { return cell_; }

  /// Registers item in the cell containing p.
  void insert(const model::Vec2& p, std::uint32_t item) { insert_cell(cell_of(p.x()), cell_of(p.y()), item); }

  /// Registers item in every cell a segment a-b passes through (conservatively: the cells
  /// covered by the boxes of sub-pieces no longer than a cell).
  void insert_segment(const model::Vec2& a, const model::Vec2& b, std::uint32_t item) {
    const double length = (b - a).norm();
    const auto pieces = static_cast<std::size_t>(std::ceil(length / cell_)) + 1;
    std::int64_t last_x = INT64_MIN, last_y = INT64_MIN;
    for (std::size_t k = 0; k < pieces; ++k) {
      const model::Vec2 p = a + (b - a) * (double(k) / double(pieces));
      const model::Vec2 q = a + (b - a) * (double(k + 1) / double(pieces));
      const std::int64_t x0 = cell_of(std::min(p.x(), q.x())), x1 = cell_of(std::max(p.x(), q.x()));
      const std::int64_t y0 = cell_of(std::min(p.y(), q.y())), y1 = cell_of(std::max(p.y(), q.y()));
      for (std::int64_t x = x0; x <= x1; ++x)
        for (std::int64_t y = y0; y <= y1; ++y) {
          if (x == last_x && y == last_y) continue;  // cheap de-duplication along the segment
          insert_cell(x, y, item);
        }
      last_x = x1;
      last_y = y1;
    }
  }

  /// Calls visit(item) for every item in the cells that the square [p - radius, p + radius]
  /// overlaps (at most 3 x 3 cells for radius <= cell; an item registered in several of them
  /// is visited several times).
  template <class Visit>
  void near(const model::Vec2& p, double radius, Visit&& visit) const {
    const std::int64_t x0 = cell_of(p.x() - radius), x1 = cell_of(p.x() + radius);
    const std::int64_t y0 = cell_of(p.y() - radius), y1 = cell_of(p.y() + radius);
    for (std::int64_t x = x0; x <= x1; ++x)
      for (std::int64_t y = y0; y <= y1; ++y) {
        const std::uint32_t* head = heads_.find(key(x, y));
        if (!head) continue;
        for (std::uint32_t link = *head; link != kEnd; link = links_[link].next) visit(links_[link].item);
      }
  }

 private:
  static constexpr std::uint32_t kEnd = 0xffffffffu;
  struct Link {
    std::uint32_t item, next;
  };

  std::int64_t cell_of(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(y) + 0x632BE59BD9B4E019ull);
  }
  void insert_cell(std::int64_t x, std::int64_t y, std::uint32_t item) {
    auto [head, added] = heads_.try_emplace(key(x, y), kEnd);
    links_.push_back({item, head});
    head = static_cast<std::uint32_t>(links_.size() - 1);
  }

  double cell_;
  model::FlatIndexMap heads_;
  std::vector<Link> links_;
};

}  // namespace routegraph::importers::detail
