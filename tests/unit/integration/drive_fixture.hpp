#pragma once
// Synthetic drives for the integrator's tests: a robot driving straight between waypoints in
// 1.6 m wide corridors, with odometry that drifts in heading at a constant rate.
#include <cmath>
#include <vector>

#include "routegraph/drives/drive.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::testing {

struct DriveOptions {
  double step_m = 0.1;            ///< metres between samples
  double speed_mps = 0.8;
  double drift_deg_per_m = 0.0;   ///< heading drift of the odometry
  double half_width_m = 0.8;      ///< side ranges
};

/// Samples along the polyline `waypoints` (metres); the odometry starts at waypoints[0] with the
/// true heading and integrates the true motion with the heading drift. `truth`, if given,
/// receives the true position of every sample.
inline std::vector<drives::Sample> drive_through(const std::vector<model::Vec2>& waypoints,
                                                 const DriveOptions& o = {},
                                                 std::vector<model::Vec2>* truth = nullptr) {
  std::vector<drives::Sample> out;
  double t = 0.0, x = waypoints.front().x(), y = waypoints.front().y();
  double drift = 0.0;
  model::Vec2 previous = waypoints.front();
  auto emit = [&](const model::Vec2& position) {
    const model::Vec2 d = position - previous;
    const double step = d.norm();
    if (step > 0) {
      drift += o.drift_deg_per_m * step * M_PI / 180.0;
      const double heading = std::atan2(d.y(), d.x()) + drift;
      x += step * std::cos(heading);
      y += step * std::sin(heading);
    }
    previous = position;
    const double theta = step > 0 ? std::atan2(d.y(), d.x()) + drift : (out.empty() ? 0.0 : out.back().theta);
    out.push_back({t, x, y, theta, o.half_width_m, o.half_width_m});
    if (truth) truth->push_back(position);
    t += step / o.speed_mps;
  };
  emit(waypoints.front());
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const model::Vec2 a = waypoints[i - 1], b = waypoints[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / o.step_m)));
    for (int k = 1; k <= n; ++k) emit(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

/// `loop` repeated `times` (the first point again at the end of each lap).
inline std::vector<model::Vec2> laps(const std::vector<model::Vec2>& loop, int times) {
  std::vector<model::Vec2> out;
  for (int i = 0; i < times; ++i) out.insert(out.end(), loop.begin(), loop.end());
  out.push_back(loop.front());
  return out;
}

}  // namespace routegraph::testing
