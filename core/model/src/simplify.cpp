#include "routegraph/model/simplify.hpp"

#include <algorithm>
#include <utility>

#include "routegraph/model/planar.hpp"

namespace routegraph::model {
std::vector<std::size_t> douglas_peucker(std::span<const Vec2> points, double tolerance, const SplitTest& must_split) {
  if (points.empty()) return {};
  std::vector<bool> keep(points.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, points.size() - 1}};
  while (!todo.empty()) {
    const auto [first, last] = todo.back();
    todo.pop_back();
    if (last <= first + 1) continue;
    double worst = -1.0;
    std::size_t at = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = segment_distance(points[i], points[first], points[last]);
      if (d > worst) worst = d, at = i;
    }
    if (worst <= tolerance && !(must_split && must_split(first, last))) continue;
    keep[at] = true;
    todo.emplace_back(first, at);
    todo.emplace_back(at, last);
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i]) kept.push_back(i);
  return kept;
}

}  // namespace routegraph::model
