#pragma once
// Internal: the odometry error model of OdometryError applied to true motion increments, shared
// by simulate() (motion along a planned route) and degrade() (motion between recorded poses).
// The random draws happen in a fixed order so that a seed always gives the same drive.
#include <cmath>
#include <random>

#include "routegraph/simulation/simulate.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::simulation::detail {

/// Integrates true motion into an odometry pose with the errors of an OdometryError.
/// Construction draws the per-drive errors (distance scale, heading drift, turn scale, in that
/// order) from `normal(rng)`; every move() then draws the distance noise and the heading noise.
/// The generator and the distribution are the caller's, so that other draws (range noise) can
/// interleave with the odometry's exactly as before.
class OdometryIntegrator {
 public:
  OdometryIntegrator(const OdometryError& error, std::mt19937_64& rng, std::normal_distribution<double>& normal,
                     double x = 0.0, double y = 0.0, double theta = 0.0)
      : error_(error), rng_(rng), normal_(normal), x_(x), y_(y), theta_(theta) {
    scale_ = 1.0 + error.distance_scale_sd * normal_(rng_);
    drift_ = model::deg_to_rad(error.heading_drift_sd_deg_per_m) * normal_(rng_);
    turn_scale_ = 1.0 + error.turn_scale_sd * normal_(rng_);
  }

  /// The robot moves `ds` metres (>= 0) while turning by `dtheta` radians; the motion's direction
  /// is the mean heading during the step plus `travel_angle` radians (0 = straight forward, pi =
  /// backwards, small values = sideways slip of a recorded trajectory).
  void move(double ds, double dtheta, double travel_angle = 0.0) {
    const double ds_odo = ds * scale_ + error_.distance_noise_sd * std::sqrt(ds) * normal_(rng_);
    double dtheta_odo =
        dtheta * turn_scale_ + drift_ * ds + model::deg_to_rad(error_.heading_noise_sd_deg) * std::sqrt(ds) * normal_(rng_);
    // Only drawn when used: error models without it keep their random sequence (and bytes).
    if (error_.turn_noise_sd_deg_per_sqrt_deg > 0.0)
      dtheta_odo += model::deg_to_rad(error_.turn_noise_sd_deg_per_sqrt_deg) * std::sqrt(model::rad_to_deg(std::abs(dtheta))) *
                    normal_(rng_);
    const double direction = odometry_heading_mid(dtheta_odo) + travel_angle;
    x_ += ds_odo * std::cos(direction);
    y_ += ds_odo * std::sin(direction);
    theta_ += dtheta_odo;
  }

  double x() const { return x_; }
  double y() const { return y_; }
  double theta() const { return theta_; }  ///< radians, not wrapped

 private:
  double odometry_heading_mid(double dtheta_odo) const { return theta_ + dtheta_odo / 2.0; }

  const OdometryError& error_;
  std::mt19937_64& rng_;
  std::normal_distribution<double>& normal_;
  double scale_ = 1.0, drift_ = 0.0, turn_scale_ = 1.0;
  double x_, y_, theta_;
};

}  // namespace routegraph::simulation::detail
