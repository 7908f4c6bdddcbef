#include "routegraph/model/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace routegraph::model {

std::vector<double> arc_lengths(const std::vector<Vec2>& line) {
  std::vector<double> arcs(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) arcs[i] = arcs[i - 1] + (line[i] - line[i - 1]).norm();
  return arcs;
}

std::size_t segment_at(const std::vector<double>& arcs, double offset) {
  if (arcs.size() <= 2) return 1;
  return static_cast<std::size_t>(std::upper_bound(arcs.begin() + 1, arcs.end() - 1, offset) - arcs.begin());
}

Vec2 point_along(const std::vector<Vec2>& line, const std::vector<double>& arcs, double offset) {
  if (line.size() < 2) return line.empty() ? Vec2(0.0, 0.0) : line.front();
  const std::size_t i = segment_at(arcs, offset);
  const double length = arcs[i] - arcs[i - 1];
  const double t = length > 0.0 ? std::clamp((offset - arcs[i - 1]) / length, 0.0, 1.0) : 0.0;
  return line[i - 1] + t * (line[i] - line[i - 1]);
}

Vec2 point_along(const std::vector<Vec2>& line, double offset) {
  if (line.empty()) return Vec2(0.0, 0.0);
  if (offset <= 0.0 || line.size() < 2) return line.front();
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double segment = (line[k] - line[k - 1]).norm();
    if (offset <= segment && segment > 0.0) return line[k - 1] + (offset / segment) * (line[k] - line[k - 1]);
    offset -= segment;
  }
  return line.back();
}

double heading_along(const std::vector<Vec2>& line, const std::vector<double>& arcs, double offset) {
  if (line.size() < 2) return 0.0;
  const std::size_t i = segment_at(arcs, offset);
  const Vec2 d = line[i] - line[i - 1];
  return std::atan2(d.y(), d.x());
}

}  // namespace routegraph::model
