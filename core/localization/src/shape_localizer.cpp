#include "routegraph/localization/shape_localizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"
#include "routegraph/model/polyline.hpp"

namespace routegraph::localization {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kSameDirection = kPi / 3.0;  // 60 deg: one place for the confidence
}  // namespace

ShapeLocalizer::ShapeLocalizer(const model::Topology& topology, const ShapeOptions& options,
                               const GeneralizerOptions& generalizer)
    : options_(options), topology_(topology), generalizer_(generalizer), rng_(options.seed) {
  if (options_.particles != 0 && options_.particles < 10)
    throw ContractError("shape localizer: at least 10 particles are needed");
  if (!(options_.step_m > 0.0)) throw ContractError("shape localizer: step_m must be positive");
  if (!(options_.heading_sigma_deg > 0.0)) throw ContractError("shape localizer: heading_sigma_deg must be positive");
  if (!(options_.heading_floor > 0.0 && options_.heading_floor < 1.0))
    throw ContractError("shape localizer: heading_floor must be in (0, 1)");
  if (options_.kld && !(options_.kld_epsilon > 0.0 && options_.kld_cell_m > 0.0 && options_.kld_sector_deg > 0.0 &&
                        options_.kld_min_particles >= 10))
    throw ContractError("shape localizer: kld_epsilon, kld_cell_m and kld_sector_deg must be positive, "
                        "kld_min_particles at least 10");
  const auto corridors = topology_.corridors();
  arcs_.resize(corridors.size());
  headings_.resize(corridors.size());
  spawn_cdf_.resize(corridors.size());
  double sum = 0.0;
  for (std::size_t c = 0; c < corridors.size(); ++c) {
    const auto& line = corridors[c].polyline;
    arcs_[c] = model::arc_lengths(line);
    headings_[c].assign(line.size(), 0.0);
    for (std::size_t i = 1; i < line.size(); ++i) {
      const model::Vec2 d = line[i] - line[i - 1];
      headings_[c][i] = std::atan2(d.y(), d.x());
    }
    sum += polyline_length(static_cast<model::DirectedIndex>(c));
    spawn_cdf_[c] = sum;
  }
  if (!(sum > 0.0)) throw ContractError("shape localizer: the graph has no corridor of positive length");
  if (options_.particles == 0)
    options_.particles = std::clamp(static_cast<std::size_t>(options_.particles_per_m * sum), options_.min_particles,
                                    std::max(options_.min_particles, options_.max_particles));
  reset();
}

void ShapeLocalizer::reset() {
  particles_.assign(options_.particles, Particle{});
  weights_.assign(options_.particles, 1.0 / static_cast<double>(options_.particles));
  last_.reset();
  pending_m_ = 0.0;
  updates_ = 0;
  unexplained_ = options_.unexplained_min;
  alternatives_valid_ = false;
}

double ShapeLocalizer::heading_at(model::DirectedIndex c, double offset) const {
  const auto& headings = headings_[c];
  return headings.size() < 2 ? 0.0 : headings[model::segment_at(arcs_[c], offset)];
}

model::Vec2 ShapeLocalizer::point_at(model::DirectedIndex c, double offset) const {
  return model::point_along(topology_.corridor(c).polyline, arcs_[c], offset);
}

void ShapeLocalizer::spawn(Particle& p, double odometry_heading) {
  std::uniform_real_distribution<double> along(0.0, spawn_cdf_.back());
  const double at = along(rng_);
  const auto it = std::upper_bound(spawn_cdf_.begin(), spawn_cdf_.end(), at);
  const auto c = static_cast<model::DirectedIndex>(std::min<std::size_t>(it - spawn_cdf_.begin(), spawn_cdf_.size() - 1));
  const double start = c == 0 ? 0.0 : spawn_cdf_[c - 1];
  p.corridor = c;
  p.offset = static_cast<float>(std::clamp(at - start, 0.0, polyline_length(c)));
  std::normal_distribution<double> jitter(0.0, 5.0 * kPi / 180.0);
  p.phi = static_cast<float>(heading_at(c, p.offset) - odometry_heading + jitter(rng_));
  p.fit = static_cast<float>(options_.fit_good);
}

std::size_t ShapeLocalizer::skip_to_next(double chance) {
  if (!(chance > 0.0)) return std::numeric_limits<std::size_t>::max();
  if (chance >= 1.0) return 0;
  return std::geometric_distribution<std::size_t>(chance)(rng_);
}

void ShapeLocalizer::move(Particle& p, double ds, double along_sigma, bool turn_round, double odometry_heading) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  double offset = p.offset + ds + along_sigma * unit(rng_);
  model::DirectedIndex c = p.corridor;
  if (turn_round) {
    const auto reverse = topology_.corridor(c).reverse;
    if (reverse != model::kNone) {
      offset = polyline_length(c) - offset;
      c = reverse;
    }
  }
  for (int hops = 0; offset > polyline_length(c) && hops < 16; ++hops) {
    offset -= polyline_length(c);
    const model::DirectedCorridor& here = topology_.corridor(c);
    const auto out = topology_.corridors_out_of(here.to);
    // Choose the next corridor: half of the particles by how well its first direction fits the
    // robot's heading now (it may go straight on), half uniformly (it may be about to turn).
    std::size_t options_count = 0;
    for (auto next : out) options_count += next != here.reverse ? 1 : 0;
    if (options_count == 0) {  // dead end: the robot can only turn round
      if (here.reverse == model::kNone) {
        offset = polyline_length(c);
        break;
      }
      c = here.reverse;
      continue;
    }
    const double predicted = odometry_heading + p.phi;
    const bool by_heading = uniform(rng_) < 0.5;
    double total = 0.0;
    std::array<double, 32> score{};
    std::size_t k = 0;
    for (auto next : out) {
      if (next == here.reverse || k >= score.size()) continue;
      double s = 1.0;
      if (by_heading) {
        const double d = model::wrap_angle(topology_.corridor(next).start_heading - predicted);
        s = 0.05 + std::exp(-0.5 * d * d / (0.5 * 0.5));
      }
      score[k++] = s;
      total += s;
    }
    double pick = uniform(rng_) * total;
    k = 0;
    model::DirectedIndex chosen = c;
    for (auto next : out) {
      if (next == here.reverse || k >= score.size()) continue;
      chosen = next;
      pick -= score[k++];
      if (pick <= 0.0) break;
    }
    c = chosen;
  }
  p.corridor = c;
  p.offset = static_cast<float>(std::clamp(offset, 0.0, polyline_length(c)));
  p.phi += static_cast<float>(options_.drift_deg * kPi / 180.0 * std::sqrt(ds) * unit(rng_));
}

void ShapeLocalizer::update(double ds, double odometry_heading, std::optional<double> free_width) {
  if (updates_ == 0)
    for (auto& p : particles_) spawn(p, odometry_heading);
  ++updates_;
  const double sigma = options_.heading_sigma_deg * kPi / 180.0;
  const double floor = options_.heading_floor;
  const double blend = std::min(1.0, ds / options_.fit_window_m);
  // The relative and the absolute along noise, both normal, add up to one normal.
  const double along_sigma = std::hypot(options_.distance_noise * ds, options_.along_noise_m);
  const double turn_chance = options_.turn_round_per_m * ds;
  std::size_t next_turn = skip_to_next(turn_chance);
  double sum = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    Particle& p = particles_[i];
    const bool turn_round = next_turn == 0;
    next_turn = turn_round ? skip_to_next(turn_chance) : next_turn - 1;
    move(p, ds, along_sigma, turn_round, odometry_heading);
    const double d = model::wrap_angle(odometry_heading + p.phi - heading_at(p.corridor, p.offset));
    double per_metre = floor + (1.0 - floor) * std::exp(-0.5 * d * d / (sigma * sigma));
    if (free_width) {
      if (const auto& width = topology_.corridor(p.corridor).width; width && *width > 0.0) {
        const bool wider = *free_width > options_.width_over * *width + options_.width_slack_m;
        const bool narrower = *free_width < *width / options_.width_over - options_.width_slack_m;
        if (wider || narrower) per_metre *= options_.width_mismatch_per_m;
      }
    }
    p.fit = static_cast<float>(p.fit + blend * (per_metre - p.fit));
    weights_[i] *= std::pow(per_metre, ds);
    sum += weights_[i];
  }
  // sum is the particles' evidence for this step (their weights summed to 1 before it).
  if (options_.unexplained_per_m > 0.0) {
    const double u = unexplained_ * std::pow(options_.unexplained_per_m, ds);
    const double m = (1.0 - unexplained_) * sum;
    unexplained_ = std::max(options_.unexplained_min, u / (u + m));
  }
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    std::fill(weights_.begin(), weights_.end(), 1.0 / static_cast<double>(weights_.size()));
  } else {
    for (double& w : weights_) w /= sum;
  }
  resample();
  // Injection: a few uniform particles, at the mean weight, so a wrong convergence can recover.
  const double w = 1.0 / static_cast<double>(particles_.size());
  for (std::size_t i = skip_to_next(options_.inject); i < particles_.size();) {
    spawn(particles_[i], odometry_heading);
    weights_[i] = w;
    const std::size_t skip = skip_to_next(options_.inject);
    if (skip >= particles_.size() - i) break;
    i += skip + 1;
  }
  const double total = std::accumulate(weights_.begin(), weights_.end(), 0.0);
  for (double& weight : weights_) weight /= total;
  alternatives_valid_ = false;
}

void ShapeLocalizer::draw_systematic(std::size_t count, std::vector<Particle>& into) {
  const std::size_t n = particles_.size();
  into.clear();
  into.reserve(count);
  std::uniform_real_distribution<double> start(0.0, 1.0 / static_cast<double>(count));
  double u = start(rng_), cumulative = weights_[0];
  std::size_t i = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double target = u + static_cast<double>(k) / static_cast<double>(count);
    while (cumulative < target && i + 1 < n) cumulative += weights_[++i];
    into.push_back(particles_[i]);
  }
}

std::size_t ShapeLocalizer::kld_count(const std::vector<Particle>& sample) {
  const double cell = options_.kld_cell_m;
  const double sector = options_.kld_sector_deg * kPi / 180.0;
  bins_.resize(sample.size());
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const Particle& p = sample[i];
    const model::Vec2 at = point_at(p.corridor, p.offset);
    const auto ix = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(at.x() / cell)) & 0xffffff);
    const auto iy = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(at.y() / cell)) & 0xffffff);
    const auto is = static_cast<std::uint64_t>(
        static_cast<std::int64_t>(std::floor((heading_at(p.corridor, p.offset) + kPi) / sector)) & 0xffff);
    bins_[i] = (ix << 40) | (iy << 16) | is;
  }
  std::sort(bins_.begin(), bins_.end());
  const auto k = static_cast<double>(std::unique(bins_.begin(), bins_.end()) - bins_.begin());
  if (k < 2.0) return options_.kld_min_particles;
  // Fox's bound: the chi-square quantile through the Wilson-Hilferty approximation.
  const double a = 2.0 / (9.0 * (k - 1.0));
  const double cube = 1.0 - a + std::sqrt(a) * options_.kld_z;
  const double n = (k - 1.0) / (2.0 * options_.kld_epsilon) * cube * cube * cube;
  return n >= static_cast<double>(std::numeric_limits<std::size_t>::max() / 2) ? std::numeric_limits<std::size_t>::max() / 2
                                                                              : static_cast<std::size_t>(std::ceil(n));
}

void ShapeLocalizer::resample() {
  double squares = 0.0;
  for (double w : weights_) squares += w * w;
  const double effective = 1.0 / squares;
  if (effective > 0.5 * static_cast<double>(particles_.size())) return;
  std::size_t count = particles_.size();
  draw_systematic(count, drawn_);
  if (options_.kld) {
    const std::size_t ceiling = options_.particles;
    const std::size_t floor = std::min(options_.kld_min_particles, ceiling);
    count = std::clamp(kld_count(drawn_), floor, ceiling);
    if (count != particles_.size()) draw_systematic(count, drawn_);
  }
  particles_.swap(drawn_);
  weights_.assign(count, 1.0 / static_cast<double>(count));
}

void ShapeLocalizer::add(const drives::Sample& sample) {
  generalizer_.add(sample);
  if (last_) pending_m_ += std::hypot(sample.x - last_->x, sample.y - last_->y);
  last_ = sample;
  if (pending_m_ >= options_.step_m) {
    std::optional<double> free_width;
    if (sample.left && sample.right) free_width = *sample.left + *sample.right;
    update(pending_m_, sample.theta, free_width);
    pending_m_ = 0.0;
  }
}

double ShapeLocalizer::place_confidence(double share, double fit) const {
  // A place whose particles follow the drive badly is not trusted fully, and none while the
  // graph as a whole does not explain the drive: the robot must know when it does not know.
  const double fit_factor = options_.fit_good > 0.0 ? std::min(1.0, fit / options_.fit_good) : 1.0;
  return std::clamp(share * fit_factor * (1.0 - unexplained_), 0.0, 1.0);
}

const std::vector<Estimate>& ShapeLocalizer::places(std::size_t k) const {
  // The places are found greedily, best first, so the first k of a longer list are the same.
  if (!alternatives_valid_ || alternatives_k_ < k) {
    alternatives_ = find_places(k);
    alternatives_k_ = k;
    alternatives_valid_ = true;
  }
  return alternatives_;
}

std::optional<Estimate> ShapeLocalizer::estimate() const {
  if (updates_ == 0) return std::nullopt;
  const auto& best = places(1);
  if (best.empty()) return std::nullopt;
  return best.front();
}

std::vector<Estimate> ShapeLocalizer::alternatives(std::size_t k) const {
  if (updates_ == 0 || k == 0) return {};
  const auto& found = places(k);
  return {found.begin(), found.begin() + static_cast<std::ptrdiff_t>(std::min(k, found.size()))};
}

std::vector<Estimate> ShapeLocalizer::find_places(std::size_t k) const {
  std::vector<Estimate> places;
  if (updates_ == 0 || k == 0) return places;
  const double cell = options_.same_place_m;
  const std::size_t n = particles_.size();
  std::vector<model::Vec2>& positions = positions_;
  std::vector<double>& directions = directions_;
  std::vector<std::uint64_t>& keys = keys_;
  std::vector<char>& taken = taken_;
  positions.resize(n);
  directions.resize(n);
  keys.resize(n);
  taken.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Particle& p = particles_[i];
    positions[i] = point_at(p.corridor, p.offset);
    directions[i] = heading_at(p.corridor, p.offset);
    const auto ix = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(positions[i].x() / cell)) & 0xfffff);
    const auto iy = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(positions[i].y() / cell)) & 0xfffff);
    const auto sector = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor((directions[i] + kPi) / (kPi / 4.0))) & 7);
    keys[i] = (ix << 23) | (iy << 3) | sector;
  }
  auto& buckets = buckets_;
  while (places.size() < k) {
    // The heaviest bucket of what is left defines a centre and a direction; every particle near
    // it going the same way belongs to that place. Ties: the smaller key, so the choice does not
    // depend on the hash table's order.
    buckets.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (!taken[i]) buckets[keys[i]] += weights_[i];
    std::uint64_t best_key = 0;
    double best = 0.0;
    for (const auto& [key, weight] : buckets)
      if (weight > best || (weight == best && weight > 0.0 && key < best_key)) {
        best = weight;
        best_key = key;
      }
    if (!(best > 0.0)) break;
    model::Vec2 centre(0.0, 0.0);
    double sx = 0.0, sy = 0.0, in_bucket = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (!taken[i] && keys[i] == best_key) {
        centre += weights_[i] * positions[i];
        sx += weights_[i] * std::cos(directions[i]);
        sy += weights_[i] * std::sin(directions[i]);
        in_bucket += weights_[i];
      }
    if (!(in_bucket > 0.0)) break;
    centre /= in_bucket;
    const double direction = std::atan2(sy, sx);
    double share = 0.0, fit = 0.0;
    model::Vec2 mean(0.0, 0.0);
    std::unordered_map<model::DirectedIndex, double> per_corridor;
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < n; ++i) {
      if (taken[i] || (positions[i] - centre).norm() > options_.same_place_m) continue;
      if (std::abs(model::wrap_angle(directions[i] - direction)) > kSameDirection) continue;
      members.push_back(i);
      share += weights_[i];
      fit += weights_[i] * particles_[i].fit;
      mean += weights_[i] * positions[i];
      per_corridor[particles_[i].corridor] += weights_[i];
    }
    if (members.empty() || !(share > 0.0)) break;
    Estimate e;
    e.position = mean / share;
    fit /= share;
    e.corridor = std::max_element(per_corridor.begin(), per_corridor.end(),
                                  [](const auto& a, const auto& b) { return a.second < b.second; })
                     ->first;
    double offset = 0.0, on = 0.0;
    for (std::size_t i : members) {
      taken[i] = 1;
      if (particles_[i].corridor != e.corridor) continue;
      offset += weights_[i] * particles_[i].offset;
      on += weights_[i];
    }
    e.offset = on > 0.0 ? offset / on : 0.0;
    e.junction = model::kNone;
    e.confidence = place_confidence(share, fit);
    places.push_back(e);
  }
  return places;
}

}  // namespace routegraph::localization
