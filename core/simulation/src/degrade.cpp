#include "routegraph/simulation/degrade.hpp"

#include <cmath>
#include <random>

#include "odometry.hpp"
#include "routegraph/error.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::simulation {

OdometryError paper_sized_error() {
  OdometryError error;  // distances as simulate()'s default: 1 % scale, 5 mm per sqrt(m)
  error.heading_drift_sd_deg_per_m = 0.2;
  error.heading_noise_sd_deg = 1.0;
  error.turn_scale_sd = 0.05;
  error.turn_noise_sd_deg_per_sqrt_deg = 1.5;
  return error;
}

drives::Drive degrade(const drives::Drive& truth, const OdometryError& error, std::uint64_t seed) {
  if (truth.samples.empty()) throw ContractError("degrade: the drive " + truth.source + " has no samples");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const drives::Sample& first = truth.samples.front();
  detail::OdometryIntegrator odometry(error, rng, normal, first.x, first.y, first.theta);

  drives::Drive out = truth;
  out.source = truth.source + " (degraded, seed " + std::to_string(seed) + ")";
  for (std::size_t i = 1; i < truth.samples.size(); ++i) {
    const drives::Sample& a = truth.samples[i - 1];
    const drives::Sample& b = truth.samples[i];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double ds = std::hypot(dx, dy);
    const double dtheta = model::wrap_angle(b.theta - a.theta);
    // Direction of travel relative to the mean heading: ~0 forward, ~pi when backing up;
    // recorded trajectories also slip sideways a little. Undefined when standing still.
    const double travel = ds > 1e-9 ? model::wrap_angle(std::atan2(dy, dx) - (a.theta + dtheta / 2.0)) : 0.0;
    odometry.move(ds, dtheta, travel);
    out.samples[i].x = odometry.x();
    out.samples[i].y = odometry.y();
    out.samples[i].theta = odometry.theta();
  }
  return out;
}

double end_error_m(const drives::Drive& truth, const drives::Drive& degraded) {
  if (truth.samples.empty() || degraded.samples.empty()) return 0.0;
  const drives::Sample& a = truth.samples.back();
  const drives::Sample& b = degraded.samples.back();
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace routegraph::simulation
