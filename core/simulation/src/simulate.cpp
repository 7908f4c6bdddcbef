#include "routegraph/simulation/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "odometry.hpp"
#include "routegraph/error.hpp"

namespace routegraph::simulation {
namespace {

using model::Vec2;

constexpr double kDefaultWidthM = 2.0;   // corridors without a width
constexpr double kTurnRateRadPerS = 1.0; // turning on the spot (U-turns)
constexpr double kLookAheadM = 0.4;      // heading follows the path this far ahead: rounded corners

// A point of the driven path with what the robot knows there.
struct PathPoint {
  Vec2 p;
  std::size_t leg;
  double offset;  // along the leg's corridor
};

double opening_radius(const model::Topology& topology, model::NodeIndex n) {
  // Junction areas (more than two corridors meet) have no side walls.
  std::size_t physical = 0;
  double widest = 0.0;
  for (model::DirectedIndex c : topology.corridors_out_of(n)) {
    ++physical;
    widest = std::max(widest, topology.corridor(c).width.value_or(kDefaultWidthM));
  }
  return physical > 2 ? widest / 2.0 + 0.5 : 0.0;
}

}  // namespace

SimulatedDrive simulate(const model::Topology& topology, const std::vector<Leg>& legs, const RobotOptions& robot,
                        const OdometryError& error, std::uint64_t seed) {
  if (legs.empty()) throw ContractError("simulate: the route is empty");
  if (!(robot.speed_mps > 0.0) || !(robot.sample_period_s > 0.0))
    throw ContractError("simulate: speed and sample period must be positive");
  for (const Leg& leg : legs) {
    if (leg.corridor >= topology.corridors().size())
      throw ContractError("simulate: unknown corridor index " + std::to_string(leg.corridor));
    const double length = topology.corridor(leg.corridor).length;
    if (!(leg.from >= 0.0 && leg.from <= leg.to && leg.to <= length + 1e-9))
      throw ContractError("simulate: leg on corridor '" + topology.corridor(leg.corridor).id +
                          "' has offsets outside [0, length]");
  }

  // The path as runs of dense points (every 5 cm at most); a new run starts where the robot
  // turns around in a corridor (it turns on the spot there).
  std::vector<std::vector<PathPoint>> runs(1);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& leg = legs[i];
    const bool turning_back = i > 0 && topology.corridor(legs[i - 1].corridor).reverse == leg.corridor;
    if (turning_back) runs.emplace_back();
    const double span = leg.to - leg.from;
    const int steps = std::max(1, static_cast<int>(std::ceil(span / 0.05)));
    for (int k = 0; k <= steps; ++k) {
      const double offset = leg.from + span * k / steps;
      const Vec2 p = topology.point_at(leg.corridor, offset);
      if (!runs.back().empty() && (runs.back().back().p - p).norm() < 1e-9) continue;
      runs.back().push_back({p, i, offset});
    }
  }

  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  detail::OdometryIntegrator odometry(error, rng, normal);

  SimulatedDrive out;
  out.drive.source = "simulated";
  double t = 0.0;
  double true_theta = 0.0;
  const auto emit = [&](const PathPoint& pp) {
    const auto& corridor = topology.corridor(legs[pp.leg].corridor);
    const double width = corridor.width.value_or(kDefaultWidthM);
    drives::Sample sample{t, odometry.x(), odometry.y(), odometry.theta(), std::nullopt, std::nullopt};
    const bool open = pp.offset < opening_radius(topology, corridor.from) ||
                      corridor.length - pp.offset < opening_radius(topology, corridor.to);
    if (!open) {
      const double left = width / 2.0 + robot.lateral_offset_m + robot.range_noise_m * normal(rng);
      const double right = width / 2.0 - robot.lateral_offset_m + robot.range_noise_m * normal(rng);
      if (left > 0.05 && left < robot.max_range_m) sample.left = left;
      if (right > 0.05 && right < robot.max_range_m) sample.right = right;
    }
    out.drive.samples.push_back(sample);
    out.truth.push_back({t, pp.p.x(), pp.p.y(), true_theta, legs[pp.leg].corridor, pp.offset});
    t += robot.sample_period_s;
  };
  // Odometry integrates the true motion with its errors.
  const auto move = [&](double ds, double dtheta) {
    odometry.move(ds, dtheta);
    true_theta += dtheta;
  };

  const double step = robot.speed_mps * robot.sample_period_s;
  for (const auto& run : runs) {
    if (run.size() < 2) continue;
    std::vector<double> along(run.size(), 0.0);
    for (std::size_t k = 1; k < run.size(); ++k) along[k] = along[k - 1] + (run[k].p - run[k - 1].p).norm();
    const double total = along.back();
    std::size_t k = 0;
    const auto at = [&](double s) {  // point of the run at arc length s
      while (k + 1 < run.size() - 1 && along[k + 1] <= s) ++k;
      while (k > 0 && along[k] > s) --k;
      const double seg = along[k + 1] - along[k];
      const double u = seg > 0.0 ? std::clamp((s - along[k]) / seg, 0.0, 1.0) : 0.0;
      PathPoint pp = run[k];
      pp.p = run[k].p + u * (run[k + 1].p - run[k].p);
      if (run[k + 1].leg == run[k].leg) pp.offset = run[k].offset + u * (run[k + 1].offset - run[k].offset);
      return pp;
    };
    const auto heading = [&](double s) {
      const double a = std::min(s, std::max(0.0, total - kLookAheadM));
      const Vec2 d = at(std::min(total, a + kLookAheadM)).p - at(a).p;
      return std::atan2(d.y(), d.x());
    };
    const double start_heading = heading(0.0);
    if (out.drive.samples.empty()) {
      true_theta = start_heading;
      emit(at(0.0));
    } else {  // turn on the spot towards the new run
      double remaining = model::wrap_angle(start_heading - true_theta);
      const double per_sample = kTurnRateRadPerS * robot.sample_period_s;
      while (std::abs(remaining) > per_sample) {
        const double d = std::copysign(per_sample, remaining);
        move(0.0, d);
        remaining -= d;
        emit(at(0.0));
      }
      move(0.0, remaining);
    }
    for (double previous = 0.0; previous < total;) {
      const double s = std::min(total, previous + step);
      move(s - previous, model::wrap_angle(heading(s) - true_theta));
      emit(at(s));
      previous = s;
    }
  }
  out.drive.pose_source = drives::PoseSource::csv;
  return out;
}

std::vector<Leg> route_through(const model::Topology& topology, const std::vector<std::string>& node_ids,
                               double start_offset, double end_offset) {
  if (node_ids.size() < 2) throw ContractError("a route needs at least two nodes");
  std::vector<Leg> legs;
  for (std::size_t i = 0; i + 1 < node_ids.size(); ++i) {
    const auto a = topology.find_node(node_ids[i]);
    const auto b = topology.find_node(node_ids[i + 1]);
    if (!a) throw ContractError("route: unknown node '" + node_ids[i] + "'");
    if (!b) throw ContractError("route: unknown node '" + node_ids[i + 1] + "'");
    const auto c = topology.find_corridor(*a, *b);
    if (!c)
      throw ContractError("route: nodes '" + node_ids[i] + "' and '" + node_ids[i + 1] +
                          "' are not joined by a corridor (in that direction)");
    legs.push_back({*c, 0.0, topology.corridor(*c).length});
  }
  legs.front().from = std::clamp(start_offset, 0.0, legs.front().to);
  legs.back().to = std::clamp(legs.back().to - end_offset, legs.back().from, legs.back().to);
  return legs;
}

std::vector<Leg> random_walk(const model::Topology& topology, double metres, std::uint64_t seed) {
  if (topology.corridors().empty()) throw ContractError("random walk: the graph has no corridors");
  if (!(metres > 0.0)) throw ContractError("random walk: the distance must be positive");
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick_corridor(0, topology.corridors().size() - 1);
  model::DirectedIndex c = static_cast<model::DirectedIndex>(pick_corridor(rng));
  const double length = topology.corridor(c).length;
  const double start = std::uniform_real_distribution<double>(0.0, 0.5)(rng) * length;
  std::vector<Leg> legs{{c, start, length}};
  double driven = length - start;
  while (driven < metres) {
    std::vector<model::DirectedIndex> onward;
    for (model::JunctionIndex j : topology.junctions_out_of(c))
      if (!topology.junction(j).turn) onward.push_back(topology.junction(j).out);
    if (onward.empty()) {  // dead end (or one-way trap): turn around if possible
      const auto turn = topology.turn_junction_of(c);
      if (!turn) break;
      onward.push_back(topology.junction(*turn).out);
    }
    c = onward[std::uniform_int_distribution<std::size_t>(0, onward.size() - 1)(rng)];
    const double l = topology.corridor(c).length;
    const double take = std::min(l, metres - driven);
    legs.push_back({c, 0.0, driven + l > metres ? take : l});
    driven += legs.back().to;
  }
  return legs;
}

}  // namespace routegraph::simulation
