#include "routegraph/corners/generalizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "routegraph/error.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/model/planar.hpp"

namespace routegraph::corners {
namespace {

constexpr double kTiny = 1e-9;  // metres: shorter chords have no direction

/// Metres from p to the line piece a-b (to a if the piece is degenerate).
double distance_to_piece(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double length2 = dx * dx + dy * dy;
  double u = 0.0;
  if (length2 > kTiny * kTiny) u = std::clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0);
  return std::hypot(px - (ax + u * dx), py - (ay + u * dy));
}

double heading(double ax, double ay, double bx, double by) { return std::atan2(by - ay, bx - ax); }

void check_options(const GeneralizerOptions& o) {
  const bool ok = o.fallback_half_width_m > 0.0 && o.width_fraction > 0.0 &&
                  o.min_half_width_m > 0.0 && o.min_half_width_m <= o.max_half_width_m &&
                  std::isfinite(o.max_half_width_m) && o.min_step_m > 0.0 &&
                  o.min_segment_length_m >= 0.0 && o.min_corner_angle_deg >= 0.0 &&
                  o.min_corner_angle_deg < 180.0 && o.width_window >= 1;
  if (!ok) throw ContractError("GeneralizerOptions: a width, length or angle is out of range");
}

}  // namespace

RouteGeneralizer::RouteGeneralizer(const GeneralizerOptions& options)
    : options_((check_options(options), options)),
      widths_(options.width_window, options.width_bin_m, options.max_corridor_width_m) {}

double RouteGeneralizer::half_width() const {
  const auto width = widths_.median();
  if (!width) return options_.fallback_half_width_m;
  return std::clamp(options_.width_fraction * *width, options_.min_half_width_m,
                    options_.max_half_width_m);
}

void RouteGeneralizer::start(const drives::Sample& sample) {
  started_ = true;
  open_ = Corner{};
  open_.first = true;
  open_.x = sample.x;
  open_.y = sample.y;
  open_.t = sample.t;
  open_.heading_rad = model::wrap_angle(sample.theta);  // until the robot has moved
  open_in_heading_ = 0.0;
  window_.assign(1, Point{sample.x, sample.y, sample.t, 0.0});
  fit_bound_ = 0.0;
  last_x_ = sample.x;
  last_y_ = sample.y;
}

std::size_t RouteGeneralizer::add(const drives::Sample& sample) {
  if (!std::isfinite(sample.x) || !std::isfinite(sample.y))
    throw ContractError("RouteGeneralizer::add: sample position is not finite");
  if (sample.left && sample.right && !started_) widths_.add(*sample.left + *sample.right);
  if (!started_) {
    start(sample);
    return 0;
  }
  odometer_ += std::hypot(sample.x - last_x_, sample.y - last_y_);
  last_x_ = sample.x;
  last_y_ = sample.y;
  const Point& previous = window_.back();
  const double step = std::hypot(sample.x - previous.x, sample.y - previous.y);
  // The tolerance keeps samples spaced exactly min_step_m apart (up to rounding).
  if (step < options_.min_step_m * (1.0 - 1e-9)) return 0;
  // One width reading per processed point, so that standing still does not flood the window.
  if (sample.left && sample.right) widths_.add(*sample.left + *sample.right);
  window_.push_back(Point{sample.x, sample.y, sample.t, odometer_});
  fit_bound_ += step;
  return split_until_fits();
}

/// Index in (0, n-1) that splits the track into the two straightest pieces: the smallest
/// largest distance of any point to its piece's chord. Only points at least half as far from
/// the whole chord as the farthest one are tried (the others lie on a straight stretch).
std::size_t RouteGeneralizer::best_split(double farthest) const {
  const Point& a = window_.front();
  const Point& q = window_.back();
  const std::size_t n = window_.size();
  std::size_t best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t j = 1; j + 1 < n; ++j) {
    const Point& p = window_[j];
    if (distance_to_piece(p.x, p.y, a.x, a.y, q.x, q.y) < 0.5 * farthest) continue;
    double cost = 0.0;
    for (std::size_t i = 1; i < j && cost < best_cost; ++i)
      cost = std::max(cost, distance_to_piece(window_[i].x, window_[i].y, a.x, a.y, p.x, p.y));
    for (std::size_t i = j + 1; i + 1 < n && cost < best_cost; ++i)
      cost = std::max(cost, distance_to_piece(window_[i].x, window_[i].y, p.x, p.y, q.x, q.y));
    if (cost < best_cost) {
      best_cost = cost;
      best = j;
    }
  }
  return best;
}

std::size_t RouteGeneralizer::split_until_fits() {
  std::size_t confirmed = 0;
  const double w = half_width();
  for (;;) {
    // Provably within the area (the margin covers rounding): the scan would find the same.
    if (fit_bound_ <= w - 1e-9) return confirmed;
    const Point& a = window_.front();
    const Point& q = window_.back();
    double farthest = 0.0;
    for (std::size_t i = 1; i + 1 < window_.size(); ++i)
      farthest = std::max(farthest, distance_to_piece(window_[i].x, window_[i].y, a.x, a.y, q.x, q.y));
    if (farthest <= w) {  // every point fits the acceptance area
      fit_bound_ = farthest;
      return confirmed;
    }
    const std::size_t split = best_split(farthest);
    if (make_corner(window_[split], q)) ++confirmed;
    window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(split));
    fit_bound_ = std::numeric_limits<double>::infinity();  // a new anchor: scan again
  }
}

bool RouteGeneralizer::make_corner(const Point& split, const Point& q) {
  const double in_length = std::hypot(split.x - open_.x, split.y - open_.y);
  const double out_length = std::hypot(q.x - split.x, q.y - split.y);
  const double driven = split.odometer - open_.odometer_m;
  if (driven < options_.min_segment_length_m || in_length < kTiny || out_length < kTiny)
    return false;
  const double in_heading = heading(open_.x, open_.y, split.x, split.y);
  const double turn = model::wrap_angle(heading(split.x, split.y, q.x, q.y) - in_heading);
  if (model::rad_to_deg(std::abs(turn)) < options_.min_corner_angle_deg) return false;

  Corner done = open_;  // the current corner is now confirmed: its segment ends at the split
  done.length_m = in_length;
  done.driven_m = driven;
  done.heading_rad = in_heading;
  done.angle_deg = done.first ? 0.0 : model::rad_to_deg(model::wrap_angle(in_heading - open_in_heading_));
  corners_.push_back(done);

  open_ = Corner{};
  open_.x = split.x;
  open_.y = split.y;
  open_.t = split.t;
  open_.odometer_m = split.odometer;
  open_in_heading_ = in_heading;
  return true;
}

std::optional<Corner> RouteGeneralizer::current() const {
  if (!started_) return std::nullopt;
  Corner c = open_;
  c.length_m = std::hypot(last_x_ - c.x, last_y_ - c.y);
  c.driven_m = odometer_ - c.odometer_m;
  if (c.length_m > kTiny) c.heading_rad = heading(c.x, c.y, last_x_, last_y_);
  else if (!c.first) c.heading_rad = open_in_heading_;
  c.angle_deg = c.first ? 0.0 : model::rad_to_deg(model::wrap_angle(c.heading_rad - open_in_heading_));
  return c;
}

double RouteGeneralizer::distance_since_corner() const {
  return started_ ? odometer_ - open_.odometer_m : 0.0;
}

std::vector<Corner> generalize(std::span<const drives::Sample> samples,
                               const GeneralizerOptions& options) {
  RouteGeneralizer generalizer(options);
  for (const drives::Sample& sample : samples) generalizer.add(sample);
  std::vector<Corner> result = generalizer.corners();
  if (auto last = generalizer.current()) result.push_back(*last);
  return result;
}

}  // namespace routegraph::corners
