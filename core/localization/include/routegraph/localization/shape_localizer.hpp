#pragma once
// Path-shape localization on a route graph: a particle filter whose particles are places on the
// graph's directed corridors (corridor, offset along its polyline) with a heading offset between
// the graph's frame and the odometry frame. They move with the odometry distance, choose a
// corridor at every node, and are weighted by how well the odometry heading, turned into the
// graph's frame by their offset, follows the corridor's polyline where they are (after
// Brubaker, Geiger and Urtasun, "Lost! Leveraging the crowd for probabilistic visual
// self-localization", CVPR 2013, which localizes on OpenStreetMap road graphs from odometry
// alone). Unlike corner matching, it needs no corner of the drive to be a junction of the graph:
// door spurs, knots of short corridors, bends of a polyline and gently curving paths are only
// geometry that the particles follow. See docs/localization.md ("Path-shape engine").
//
// Streaming use like RouteLocalizer: add() samples in time order, estimate() at any time.
// Frames: samples in the odometry frame; estimates on the graph given and in its local frame.
#include <cstdint>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

#include "routegraph/corners/generalizer.hpp"
#include "routegraph/drives/drive.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::localization {

struct ShapeOptions {
  /// Particles; 0: automatic, particles_per_m per metre of directed corridor, clamped to
  /// [min_particles, max_particles]. Global localization needs a few per metre at the start.
  std::size_t particles = 0;
  double particles_per_m = 4.0;
  std::size_t min_particles = 2000;
  std::size_t max_particles = 50000;
  /// Metres driven (odometry) between two updates of the particles.
  double step_m = 0.25;
  /// Degrees: spread of the heading likelihood (robot heading vs corridor direction). Its power
  /// is taken per metre driven, so turning on the spot weighs nothing.
  double heading_sigma_deg = 15.0;
  /// Floor of the per-metre heading likelihood: a detour, a diagonal across a hall or a
  /// corridor drawn crooked costs this factor per metre at most, not the particle's life.
  double heading_floor = 0.3;
  /// Relative odometry distance noise per update (1 sigma).
  double distance_noise = 0.05;
  /// Degrees per square root of a metre: random walk of the heading offset (odometry drift).
  double drift_deg = 1.0;
  /// Per metre: probability that a particle turns round in its corridor (the robot may U-turn).
  double turn_round_per_m = 0.01;
  /// Share of the particles replaced by uniform ones at every update, so that a filter that
  /// converged on a wrong place can recover (kidnapped robot).
  double inject = 0.001;
  /// Metres: particles this close whose directions agree within 60 deg are one place.
  double same_place_m = 8.0;
  /// Confidence at or above which an estimate counts as localized.
  double confident = 0.5;
  /// Metres: the window over which a place's fit (mean per-metre heading likelihood of its
  /// particles) is averaged; a place that fits worse than `fit_good` is not trusted fully.
  double fit_window_m = 20.0;
  double fit_good = 0.8;
  /// Per metre, the "the graph does not explain the drive" alternative explains the odometry
  /// this well (a matching place scores near 1 per metre, a mismatching one heading_floor).
  /// While the particles fit worse than this it grows and no place can be confident.
  double unexplained_per_m = 0.45;
  /// Its share at least (so that it can grow back within a few metres).
  double unexplained_min = 1e-3;
  /// Metres (1 sigma) of along-corridor noise per update besides the relative noise: keeps the
  /// particles of one place spread over the uncertainty of the graph's corridor lengths.
  double along_noise_m = 0.15;
  /// Per metre, the factor for a place whose corridor width disagrees with the two side
  /// readings: both return and their sum exceeds width_over * width + width_slack_m (the robot
  /// sees past the corridor's walls) or is below width / width_over - width_slack_m. Corridors
  /// without a width, and readings without return, are not judged. 1 switches it off.
  double width_mismatch_per_m = 0.85;
  double width_over = 1.5;
  double width_slack_m = 1.0;
  /// KLD sampling (Fox, "Adapting the sample size in particle filters through KLD-sampling",
  /// IJRR 2003): at every resampling the number of particles becomes what bounds the error of
  /// the particle approximation by kld_epsilon (K-L divergence) with probability of the normal
  /// quantile kld_z, counted over bins of kld_cell_m x kld_cell_m and kld_sector_deg of
  /// direction; at least kld_min_particles (or `particles` if that is fewer), at most
  /// `particles` (the start's count). A filter that has found its place keeps 5,000 particles
  /// instead of up to 50,000; fewer than 5,000 kept too few places alive on the campus
  /// (docs/localization.md). false: always `particles`. Throws ContractError at construction
  /// for kld_epsilon, kld_cell_m or kld_sector_deg not positive, or kld_min_particles below 10.
  bool kld = true;
  double kld_epsilon = 0.05;
  double kld_z = 2.326;  // 99 %
  double kld_cell_m = 2.0;
  double kld_sector_deg = 30.0;
  std::size_t kld_min_particles = 5000;
  std::uint64_t seed = 1;
};

class ShapeLocalizer {
 public:
  /// The topology must outlive the localizer. Throws ContractError on invalid options or a
  /// topology without corridors.
  explicit ShapeLocalizer(const model::Topology& topology, const ShapeOptions& options = {},
                          const GeneralizerOptions& generalizer = {});

  /// Feeds the next odometry sample (time order). Cost: one update of every particle per
  /// step_m driven (particle_count() changes with KLD sampling).
  void add(const drives::Sample& sample);
  /// Best estimate now; nullopt before the robot has moved one step.
  std::optional<Estimate> estimate() const;
  /// Up to k estimates at distinct places (same_place_m apart or going other ways), best first.
  std::vector<Estimate> alternatives(std::size_t k) const;
  /// Back to the uniform belief.
  void reset();

  /// The corners of the drive (not used by the filter; kept for the trace and the reports).
  const RouteGeneralizer& generalizer() const { return generalizer_; }
  const ShapeOptions& options() const { return options_; }
  std::size_t particle_count() const { return particles_.size(); }
  /// Share of the belief on "the graph does not explain the drive", in [unexplained_min, 1).
  double unexplained() const { return unexplained_; }

 private:
  struct Particle {
    model::DirectedIndex corridor;
    float offset;       // metres along the corridor's polyline
    float phi;          // radians: graph heading minus odometry heading
    float fit;          // running mean of the per-metre heading likelihood
  };
  void spawn(Particle& p, double odometry_heading);
  void update(double ds, double odometry_heading, std::optional<double> free_width);
  void move(Particle& p, double ds, double along_sigma, bool turn_round, double odometry_heading);
  // Particles to skip before the next one that an event of probability `chance` per particle
  // hits (geometric): one draw per event instead of one per particle.
  std::size_t skip_to_next(double chance);
  double heading_at(model::DirectedIndex c, double offset) const;  // radians, from headings_
  model::Vec2 point_at(model::DirectedIndex c, double offset) const;
  double polyline_length(model::DirectedIndex c) const { return arcs_[c].empty() ? 0.0 : arcs_[c].back(); }
  void resample();
  // Confidence of a place holding `share` of the belief with mean fit `fit`.
  double place_confidence(double share, double fit) const;
  // Systematic resampling of the weighted particles into `count` equally weighted ones.
  void draw_systematic(std::size_t count, std::vector<Particle>& into);
  // KLD sampling's particle count for the bins that `sample` occupies.
  std::size_t kld_count(const std::vector<Particle>& sample);

  ShapeOptions options_;
  const model::Topology& topology_;
  RouteGeneralizer generalizer_;
  std::vector<std::vector<double>> arcs_;       // per directed corridor: arc length at each vertex
  // Per directed corridor: heading of each segment (index i: from vertex i - 1 to i), what
  // model::heading_along computes, kept because every particle asks for it at every update.
  std::vector<std::vector<double>> headings_;
  std::vector<double> spawn_cdf_;               // cumulative corridor length, for uniform spawns
  std::vector<Particle> particles_;
  std::vector<double> weights_;
  std::mt19937_64 rng_;
  std::optional<drives::Sample> last_;
  double pending_m_ = 0.0;
  std::size_t updates_ = 0;
  double unexplained_ = 0.0;  // share of the belief on "the graph does not explain the drive"
  // Per particle, kept between calls of alternatives() (no allocation per update).
  mutable std::vector<model::Vec2> positions_;
  mutable std::vector<double> directions_;
  mutable std::vector<std::uint64_t> keys_;
  mutable std::unordered_map<std::uint64_t, double> buckets_;  // weight per (cell, direction) key
  std::vector<Particle> drawn_;                                 // resampling's buffer
  std::vector<std::uint64_t> bins_;                             // KLD sampling's bin keys
  mutable std::vector<char> taken_;
  // The places of the last update (estimate() is the first), for the largest k asked since.
  std::vector<Estimate> find_places(std::size_t k) const;
  const std::vector<Estimate>& places(std::size_t k) const;  // find_places, kept per update
  mutable std::vector<Estimate> alternatives_;
  mutable std::size_t alternatives_k_ = 0;
  mutable bool alternatives_valid_ = false;
};

}  // namespace routegraph::localization
