#include "legs.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "routegraph/corners/generalizer.hpp"

#include "routegraph/error.hpp"
#include "routegraph/model/simplify.hpp"

namespace routegraph::importers::detail {
namespace {

// Largest distance of path[first+1 .. last-1] from the segment path[first]-path[last], and where.
std::pair<double, std::size_t> farthest(const std::vector<PathPoint>& path, std::size_t first, std::size_t last) {
  double worst = -1.0;
  std::size_t at = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = model::segment_distance(path[i].position, path[first].position, path[last].position);
    if (d > worst) worst = d, at = i;
  }
  return {worst, at};
}

// Douglas-Peucker vertex indices, in path order.
std::vector<std::size_t> douglas_peucker(const std::vector<PathPoint>& path, double tolerance) {
  std::vector<Vec2> points;
  points.reserve(path.size());
  for (const PathPoint& p : path) points.push_back(p.position);
  return model::douglas_peucker(points, tolerance);
}

}  // namespace

std::vector<PathPoint> resample(const drives::Drive& drive, double step_m) {
  std::vector<PathPoint> path;
  for (std::size_t i = 0; i < drive.samples.size(); ++i) {
    const drives::Sample& s = drive.samples[i];
    if (!std::isfinite(s.x) || !std::isfinite(s.y))
      throw InputError(drive.source, std::nullopt, "sample " + std::to_string(i), "position is not finite");
    const Vec2 p(s.x, s.y);
    if (path.empty() || (p - path.back().position).norm() >= step_m) {
      path.push_back({p, i});
    } else if (i + 1 == drive.samples.size() && (p - path.back().position).norm() > 0.0) {
      path.push_back({p, i});
    }
  }
  return path;
}

std::vector<Leg> straight_legs(const std::vector<PathPoint>& path, const TrajectoryOptions& options) {
  if (path.size() < 2) return {};
  std::vector<std::size_t> vertices = douglas_peucker(path, options.simplify_tolerance_m);

  // Remove the gentlest removable bend first, until every bend left is a corner or removing it
  // would cut across the path. Vertex counts are small (hundreds), so quadratic is fine.
  std::vector<bool> blocked(vertices.size(), false);
  for (;;) {
    double gentlest = options.min_corner_deg;
    std::size_t best = 0;
    for (std::size_t k = 1; k + 1 < vertices.size(); ++k) {
      if (blocked[k]) continue;
      const Vec2& a = path[vertices[k - 1]].position;
      const Vec2& v = path[vertices[k]].position;
      const Vec2& b = path[vertices[k + 1]].position;
      const double turn = model::turn_deg(v - a, b - v);
      if (turn < gentlest) gentlest = turn, best = k;
    }
    if (best == 0) break;
    if (farthest(path, vertices[best - 1], vertices[best + 1]).first <= options.max_leg_deviation_m) {
      vertices.erase(vertices.begin() + static_cast<std::ptrdiff_t>(best));
      blocked.erase(blocked.begin() + static_cast<std::ptrdiff_t>(best));
      // The neighbours' turns changed: let them be tried again.
      blocked[best - 1] = false;
      if (best < blocked.size()) blocked[best] = false;
    } else {
      blocked[best] = true;
    }
  }

  std::vector<Leg> legs;
  for (std::size_t k = 0; k + 1 < vertices.size(); ++k) legs.push_back({vertices[k], vertices[k + 1]});
  return legs;
}

std::vector<Leg> generalized_legs(const drives::Drive& drive, const std::vector<PathPoint>& path,
                                  const TrajectoryOptions& options) {
  if (path.size() < 2) return {};
  corners::RouteGeneralizer generalizer(options.generalizer);
  std::vector<double> odometer(drive.samples.size(), 0.0);  // as the generalizer counts it
  for (std::size_t i = 0; i < drive.samples.size(); ++i) {
    generalizer.add(drive.samples[i]);
    if (i > 0)
      odometer[i] = odometer[i - 1] + std::hypot(drive.samples[i].x - drive.samples[i - 1].x,
                                                 drive.samples[i].y - drive.samples[i - 1].y);
  }
  std::vector<std::size_t> vertices{0};
  std::vector<corners::Corner> corners = generalizer.corners();
  // The volatile last corner is as final as it gets when the drive ends.
  if (const auto last = generalizer.current(); last && !last->first) corners.push_back(*last);
  for (std::size_t k = 1; k < corners.size(); ++k) {  // corners[0] is the start of the drive
    const auto sample = static_cast<std::size_t>(
        std::lower_bound(odometer.begin(), odometer.end(), corners[k].odometer_m) - odometer.begin());
    const auto at = static_cast<std::size_t>(
        std::lower_bound(path.begin(), path.end(), sample,
                         [](const PathPoint& p, std::size_t s) { return p.sample < s; }) -
        path.begin());
    if (at > vertices.back() && at + 1 < path.size()) vertices.push_back(at);
  }
  vertices.push_back(path.size() - 1);
  std::vector<Leg> legs;
  for (std::size_t k = 0; k + 1 < vertices.size(); ++k) legs.push_back({vertices[k], vertices[k + 1]});
  return legs;
}

}  // namespace routegraph::importers::detail
