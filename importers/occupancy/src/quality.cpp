// The import's quality report: corridors in free space, widths against the clearance field,
// connectivity and coverage of the corridor-like free space.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "internal.hpp"
#include "routegraph/model/disjoint_sets.hpp"
#include "routegraph/model/node_lookup.hpp"

namespace routegraph::importers::occupancy_detail {
namespace {

using model::Vec2;

Vec2 to_grid(const OccupancyMap& map, const Vec2& p) {
  const double c = std::cos(map.origin_yaw_rad), s = std::sin(map.origin_yaw_rad);
  const Vec2 d = p - map.origin;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

// Points every `step` metres along the polyline, both ends included.
std::vector<Vec2> samples_along(const std::vector<Vec2>& polyline, double step) {
  std::vector<Vec2> samples;
  if (polyline.empty()) return samples;
  samples.push_back(polyline.front());
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Vec2 a = polyline[i], b = polyline[i + 1];
    const double length = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 1; k <= n; ++k) samples.push_back(a + (b - a) * (double(k) / n));
  }
  return samples;
}

// The largest clearance of the free cells within radius of p (grid metres): the clearance
// of the skeleton a corridor line straightens, which may lie that far off the line.
float largest_clearance_near(const FreeGrid& grid, const std::vector<float>& clearance, const Vec2& p, double radius) {
  const double res = grid.resolution_m;
  const int c0 = int(std::floor((p.x() - radius) / res)), c1 = int(std::floor((p.x() + radius) / res));
  const int r0 = int(std::floor((p.y() - radius) / res)), r1 = int(std::floor((p.y() + radius) / res));
  const double reach = radius + 0.5 * res;
  const double reach2 = reach * reach;
  float best = 0.0f;
  for (int r = r0; r <= r1; ++r) {
    const double dy = (r + 0.5) * res - p.y();
    if (dy * dy > reach2) continue;
    for (int c = c0; c <= c1; ++c) {
      const double dx = (c + 0.5) * res - p.x();
      if (dx * dx + dy * dy <= reach2 && grid.is_free(c, r))
        best = std::max(best, clearance[static_cast<std::size_t>(r) * grid.width + c]);
    }
  }
  return best;
}

// Centre cells of the passages: free cells with clearance in [low, high] that are ridges (along
// some axis or diagonal, not below either neighbour and above one of them) and local maxima
// of the clearance within half their clearance (at least 2 cells). The second test drops the
// ridges that every wall bump and room corner makes, keeping the centre lines.
std::vector<std::size_t> centre_cells(const FreeGrid& grid, const std::vector<float>& clearance, double low, double high) {
  std::vector<std::size_t> centres;
  auto at = [&](int c, int r) -> float {
    return grid.is_free(c, r) ? clearance[static_cast<std::size_t>(r) * grid.width + c] : 0.0f;
  };
  auto is_ridge = [&](int c, int r, float d) {
    constexpr int directions[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    for (const auto& dir : directions) {
      const float a = at(c + dir[0], r + dir[1]), b = at(c - dir[0], r - dir[1]);
      if (d >= a && d >= b && (d > a || d > b)) return true;
    }
    return false;
  };
  auto is_local_maximum = [&](int c, int r, float d) {
    const int radius = std::max(2, static_cast<int>(std::lround(0.5 * d / grid.resolution_m)));
    const float limit = d + static_cast<float>(grid.resolution_m);  // one cell of noise
    for (int dr = -radius; dr <= radius; ++dr)
      for (int dc = -radius; dc <= radius; ++dc)
        if (dr * dr + dc * dc <= radius * radius && at(c + dc, r + dr) > limit) return false;
    return true;
  };
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c) {
      const float d = at(c, r);
      if (grid.is_free(c, r) && d >= low && d <= high && is_ridge(c, r, d) && is_local_maximum(c, r, d))
        centres.push_back(static_cast<std::size_t>(r) * grid.width + c);
    }
  return centres;
}

// Marks every cell whose centre lies within radius of a segment of the polylines.
std::vector<std::uint8_t> near_corridors(const FreeGrid& grid, const std::vector<std::vector<Vec2>>& polylines,
                                         double radius) {
  std::vector<std::uint8_t> near(grid.free.size(), 0);
  const double res = grid.resolution_m;
  for (const auto& polyline : polylines)
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
      const Vec2 a = polyline[i], b = polyline[i + 1];
      const Vec2 ab = b - a;
      const double length2 = ab.squaredNorm();
      const int c0 = std::max(0, int(std::floor((std::min(a.x(), b.x()) - radius) / res)));
      const int c1 = std::min(grid.width - 1, int(std::floor((std::max(a.x(), b.x()) + radius) / res)));
      const int r0 = std::max(0, int(std::floor((std::min(a.y(), b.y()) - radius) / res)));
      const int r1 = std::min(grid.height - 1, int(std::floor((std::max(a.y(), b.y()) + radius) / res)));
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) {
          const Vec2 p((c + 0.5) * res, (r + 0.5) * res);
          const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
          if ((p - (a + t * ab)).squaredNorm() <= radius * radius) near[static_cast<std::size_t>(r) * grid.width + c] = 1;
        }
    }
  return near;
}

}  // namespace

QualityReport assess_quality(const model::Graph& graph, const OccupancyMap& map, const FreeGrid& cleaned,
                             const std::vector<float>& clearance, const OccupancyOptions& options) {
  QualityReport report;
  const double res = cleaned.resolution_m;
  // Widths are those left for the robot's centre (free space eroded by robot_radius_m); the
  // clearance here is the cleaned map's, so the robot's radius is taken off it.
  const double radius = options.robot_radius_m;
  double total_length = 0.0, free_length = 0.0, consistent_length = 0.0, band_length = 0.0;
  report.worst_free_share = 1.0;
  std::vector<std::vector<Vec2>> grid_polylines;
  for (const model::Corridor& corridor : graph.corridors) {
    std::vector<Vec2> polyline = model::corridor_polyline(graph, corridor);
    for (Vec2& p : polyline) p = to_grid(map, p);
    const double length = model::polyline_length(polyline);
    const std::vector<Vec2> samples = samples_along(polyline, options.quality_sample_step_m);
    std::size_t free_samples = 0, band_samples = 0;
    std::vector<float> sampled;   // largest clearance near each sample: the passage
    std::vector<double> at_line;  // clearance at each sample: the room of the line itself
    const double half_width = corridor.width ? *corridor.width / 2.0 : 0.0;
    for (const Vec2& p : samples) {
      const bool free = cleaned.is_free_at(p);
      free_samples += free;
      at_line.push_back(clearance_at(cleaned, clearance, p));
      band_samples += free && at_line.back() - radius >= half_width - res;
      sampled.push_back(free ? largest_clearance_near(cleaned, clearance, p, options.straighten_tolerance_m) : 0.0f);
    }
    const double share = samples.empty() ? 0.0 : double(free_samples) / samples.size();
    if (share < report.worst_free_share) {
      report.worst_free_share = share;
      report.worst_free_corridor = corridor.id;
    }
    std::nth_element(sampled.begin(), sampled.begin() + sampled.size() / 2, sampled.end());
    const double passage = sampled.empty() ? 0.0 : std::max(0.0, sampled[sampled.size() / 2] - radius);
    double room = passage;
    if (!at_line.empty()) {
      const auto nth = at_line.begin() + static_cast<std::ptrdiff_t>(
                                             std::floor(options.band_clearance_percentile * (at_line.size() - 1)));
      std::nth_element(at_line.begin(), nth, at_line.end());
      room = std::min(passage, std::max(0.0, *nth - radius));
    }
    if (corridor.width) {
      const double tolerance = std::max(0.25 * *corridor.width, 4.0 * res);
      if (*corridor.width <= 2.0 * passage + tolerance && *corridor.width >= 2.0 * room - tolerance)
        consistent_length += length;
    }
    total_length += length;
    free_length += share * length;
    if (!samples.empty()) band_length += length * double(band_samples) / samples.size();
    grid_polylines.push_back(std::move(polyline));
  }
  report.free_share = total_length > 0 ? free_length / total_length : 0.0;
  report.width_consistent_share = total_length > 0 ? consistent_length / total_length : 0.0;
  report.band_free_share = total_length > 0 ? band_length / total_length : 0.0;
  if (graph.corridors.empty()) report.worst_free_share = 0.0;

  const model::NodeLookup nodes(graph);
  model::DisjointSets components(graph.nodes.size());
  for (const model::Corridor& corridor : graph.corridors) {
    const auto from = nodes.index_of(corridor.from), to = nodes.index_of(corridor.to);
    if (from && to) components.unite(*from, *to);
  }
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) report.components += components.find(i) == i;
  report.connected = report.components == 1;

  const auto ridge = centre_cells(cleaned, clearance, options.min_width_m / 2.0 + radius,
                                  options.corridor_max_width_m / 2.0 + radius);
  const auto near = near_corridors(cleaned, grid_polylines, options.coverage_radius_m);
  std::size_t covered = 0;
  for (std::size_t cell : ridge) covered += near[cell];
  report.corridor_like_cells = ridge.size();
  report.coverage = ridge.empty() ? 0.0 : double(covered) / ridge.size();
  report.passed = report.worst_free_share >= 0.99 && report.connected;
  return report;
}

}  // namespace routegraph::importers::occupancy_detail
