// Route generalizer on synthetic tracks with exactly known corners, with and without noise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "routegraph/error.hpp"
#include "routegraph/corners/generalizer.hpp"

namespace routegraph::corners {
namespace {

using drives::Sample;
struct P {
  double x, y;
};

/// Samples every `step` metres along the polyline, vertices included; t = metres driven.
std::vector<Sample> along(const std::vector<P>& vertices, double step = 0.05,
                          std::optional<double> side = std::nullopt) {
  std::vector<Sample> samples;
  double t = 0.0;
  samples.push_back({0.0, vertices[0].x, vertices[0].y, 0.0, side, side});
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    const P a = vertices[i - 1], b = vertices[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / step - 1e-9)));
    for (int k = 1; k <= steps; ++k) {
      const double u = static_cast<double>(k) / steps;
      t += length / steps;
      samples.push_back({t, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), std::atan2(b.y - a.y, b.x - a.x),
                         side, side});
    }
  }
  return samples;
}

struct Result {
  std::vector<Corner> corners;  // confirmed, then the current one
  std::size_t confirmed_events = 0;
};

Result run(const std::vector<Sample>& samples, const GeneralizerOptions& options = {}) {
  RouteGeneralizer generalizer(options);
  Result result;
  for (const Sample& s : samples) result.confirmed_events += generalizer.add(s);
  result.corners = generalizer.corners();
  result.corners.push_back(*generalizer.current());
  EXPECT_EQ(result.confirmed_events, generalizer.corners().size());
  return result;
}

TEST(Generalizer, StraightRunHasOnlyTheStart) {
  const Result r = run(along({{0, 0}, {20, 0}}));
  ASSERT_EQ(r.corners.size(), 1u);
  const Corner& c = r.corners[0];
  EXPECT_TRUE(c.first);
  EXPECT_DOUBLE_EQ(c.angle_deg, 0.0);
  EXPECT_NEAR(c.length_m, 20.0, 1e-9);
  EXPECT_NEAR(c.driven_m, 20.0, 1e-9);
  EXPECT_NEAR(c.heading_rad, 0.0, 1e-12);
}

TEST(Generalizer, LeftAndRightLTurns) {
  for (const double side : {1.0, -1.0}) {
    const Result r = run(along({{0, 0}, {10, 0}, {10, 8 * side}}));
    ASSERT_EQ(r.corners.size(), 2u) << side;
    EXPECT_TRUE(r.corners[0].first);
    EXPECT_NEAR(r.corners[0].length_m, 10.0, 1e-9);
    EXPECT_NEAR(r.corners[0].heading_rad, 0.0, 1e-12);
    const Corner& turn = r.corners[1];
    EXPECT_FALSE(turn.first);
    EXPECT_NEAR(turn.angle_deg, 90.0 * side, 1e-9);
    EXPECT_NEAR(turn.length_m, 8.0, 1e-9);
    EXPECT_NEAR(turn.x, 10.0, 1e-12);
    EXPECT_NEAR(turn.y, 0.0, 1e-12);
    EXPECT_NEAR(turn.t, 10.0, 1e-9);
    EXPECT_NEAR(turn.odometer_m, 10.0, 1e-9);
  }
}

TEST(Generalizer, CurrentCornerIsVolatileUntilTheNextOneIsFound) {
  const auto samples = along({{0, 0}, {10, 0}, {10, 6}, {4, 6}});
  RouteGeneralizer g;
  std::size_t i = 0;
  auto drive_to = [&](double t) {
    std::size_t confirmed = 0;
    for (; i < samples.size() && samples[i].t <= t + 1e-9; ++i) confirmed += g.add(samples[i]);
    return confirmed;
  };
  EXPECT_EQ(drive_to(10.5), 0u);  // 0.5 m past the corner: still inside the acceptance area
  EXPECT_TRUE(g.current()->first);
  EXPECT_NEAR(g.distance_since_corner(), 10.5, 1e-9);
  EXPECT_EQ(drive_to(12.0), 1u);  // the turn is found, the start segment confirmed
  ASSERT_EQ(g.corners().size(), 1u);
  EXPECT_NEAR(g.corners()[0].length_m, 10.0, 1e-9);
  EXPECT_NEAR(g.current()->angle_deg, 90.0, 1e-9);
  EXPECT_NEAR(g.current()->length_m, 2.0, 1e-9);
  EXPECT_NEAR(g.distance_since_corner(), 2.0, 1e-9);
  EXPECT_EQ(drive_to(16.0), 0u);
  EXPECT_NEAR(g.current()->length_m, 6.0, 1e-9);  // grows while the robot drives on
  EXPECT_EQ(drive_to(22.0), 1u);                   // second left turn confirms the first
  ASSERT_EQ(g.corners().size(), 2u);
  EXPECT_NEAR(g.corners()[1].angle_deg, 90.0, 1e-9);
  EXPECT_NEAR(g.corners()[1].length_m, 6.0, 1e-9);
  EXPECT_NEAR(g.current()->angle_deg, 90.0, 1e-9);
  EXPECT_NEAR(g.current()->length_m, 6.0, 1e-9);
}

TEST(Generalizer, UTurnIs180Degrees) {
  const Result r = run(along({{0, 0}, {10, 0}, {1, 0}}));
  ASSERT_EQ(r.corners.size(), 2u);
  EXPECT_DOUBLE_EQ(r.corners[1].angle_deg, 180.0);
  EXPECT_NEAR(r.corners[1].x, 10.0, 1e-12);
  EXPECT_NEAR(r.corners[1].length_m, 9.0, 1e-9);
  // Turning around on a small loop (0.6 m across): one corner, not two 90 deg ones.
  const Result loop = run(along({{0, 0}, {10, 0}, {10, 0.6}, {1, 0.6}}));
  ASSERT_EQ(loop.corners.size(), 2u);
  EXPECT_GT(std::abs(loop.corners[1].angle_deg), 175.0);
  EXPECT_NEAR(loop.corners[1].length_m, 9.0, 0.05);
}

TEST(Generalizer, ZigZagExactAnglesAndLengths) {
  const Result r = run(along({{0, 0}, {6, 0}, {12, 6}, {18, 0}, {24, 6}}));
  ASSERT_EQ(r.corners.size(), 4u);
  const double diagonal = 6.0 * std::numbers::sqrt2;
  const double angles[] = {0.0, 45.0, -90.0, 90.0};
  const double lengths[] = {6.0, diagonal, diagonal, diagonal};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(r.corners[i].angle_deg, angles[i], 1e-9) << i;
    EXPECT_NEAR(r.corners[i].length_m, lengths[i], 1e-9) << i;
  }
}

TEST(Generalizer, GentleBendIsNotACorner) {
  // 15 deg < min_corner_angle_deg (30): the track leaves the rectangle but stays one segment.
  const double bend = 15.0 * std::numbers::pi / 180.0;
  const Result r = run(along({{0, 0}, {15, 0}, {15 + 15 * std::cos(bend), 15 * std::sin(bend)}}));
  ASSERT_EQ(r.corners.size(), 1u);
  EXPECT_NEAR(r.corners[0].driven_m, 30.0, 1e-9);
  // With a lower threshold the same bend is a corner.
  GeneralizerOptions options;
  options.min_corner_angle_deg = 10.0;
  const Result sharp = run(along({{0, 0}, {15, 0}, {15 + 15 * std::cos(bend), 15 * std::sin(bend)}}),
                           options);
  ASSERT_EQ(sharp.corners.size(), 2u);
  EXPECT_NEAR(sharp.corners[1].angle_deg, 15.0, 1e-9);
}

TEST(Generalizer, AcceptanceWidthFromSideReadings) {
  RouteGeneralizer none;
  none.add({0, 0, 0, 0, std::nullopt, std::nullopt});
  EXPECT_DOUBLE_EQ(none.half_width(), GeneralizerOptions{}.fallback_half_width_m);
  EXPECT_FALSE(none.corridor_width());

  // A 2 m corridor (left 1.2 + right 0.8): half-width = 0.5 * 2 m.
  RouteGeneralizer corridor;
  for (const Sample& s : along({{0, 0}, {10, 0}}, 0.2, 1.0)) corridor.add(s);
  ASSERT_TRUE(corridor.corridor_width());
  EXPECT_NEAR(*corridor.corridor_width(), 2.0, 0.1);
  EXPECT_NEAR(corridor.half_width(), 1.0, 0.05);

  // Clamped: a 7 m hall gives 2.5 m, readings beyond the 8 m corridor limit are ignored.
  RouteGeneralizer hall, open;
  for (const Sample& s : along({{0, 0}, {10, 0}}, 0.2, 3.5)) hall.add(s);
  for (const Sample& s : along({{0, 0}, {10, 0}}, 0.2, 20.0)) open.add(s);
  EXPECT_DOUBLE_EQ(hall.half_width(), 2.5);
  EXPECT_DOUBLE_EQ(open.half_width(), GeneralizerOptions{}.fallback_half_width_m);
}

TEST(Generalizer, NarrowCorridorFindsTheTurnEarlier) {
  // The turn is found once the corner point is w away from the line to the robot: after
  // about w metres into the new corridor. Fallback w = 0.8 m; a 1 m corridor gives ~0.5 m.
  auto found_after = [](std::optional<double> side) {
    RouteGeneralizer g;
    for (const Sample& s : along({{0, 0}, {10, 0}, {10, 5}}, 0.05, side))
      if (g.add(s) > 0) return g.distance_since_corner();
    return -1.0;
  };
  EXPECT_NEAR(found_after(std::nullopt), 0.85, 0.051);
  EXPECT_NEAR(found_after(0.5), 0.55, 0.051);
}

TEST(Generalizer, RejectsBadOptionsAndSamples) {
  GeneralizerOptions options;
  options.fallback_half_width_m = -1.0;
  EXPECT_THROW(RouteGeneralizer{options}, ContractError);
  options = {};
  options.min_half_width_m = 3.0;  // above max_half_width_m
  EXPECT_THROW(RouteGeneralizer{options}, ContractError);
  RouteGeneralizer g;
  EXPECT_FALSE(g.current());
  EXPECT_THROW(g.add({0, NAN, 0, 0, std::nullopt, std::nullopt}), ContractError);
}

/// Odometry of a robot driving `route` with rounded corners (radius 0.6 m): heading drift
/// (bias plus random walk) is integrated into the position, plus white position noise.
std::vector<Sample> noisy_drive(const std::vector<P>& route, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double step = 0.05, radius = 0.6;
  const double bias = 0.15 * std::numbers::pi / 180.0;         // rad per metre
  const double walk = 0.05 * std::numbers::pi / 180.0;         // rad per sqrt(metre)
  const double position_noise = 0.02;                          // metres
  // True headings and turn lengths: straight legs shortened by the fillets.
  std::vector<Sample> samples;
  double x = route[0].x, y = route[0].y, drift = 0.0, t = 0.0;
  auto emit = [&](double heading, double ds) {
    drift += bias * ds + walk * std::sqrt(ds) * unit(random);
    x += ds * std::cos(heading + drift);
    y += ds * std::sin(heading + drift);
    t += ds;
    samples.push_back({t, x + position_noise * unit(random), y + position_noise * unit(random),
                       heading + drift, std::nullopt, std::nullopt});
  };
  samples.push_back({0.0, x, y, 0.0, std::nullopt, std::nullopt});
  for (std::size_t i = 1; i < route.size(); ++i) {
    const double heading = std::atan2(route[i].y - route[i - 1].y, route[i].x - route[i - 1].x);
    double length = std::hypot(route[i].x - route[i - 1].x, route[i].y - route[i - 1].y);
    if (i > 1) length -= radius;
    if (i + 1 < route.size()) length -= radius;
    for (double s = 0.0; s < length; s += step) emit(heading, std::min(step, length - s));
    if (i + 1 < route.size()) {  // quarter-ish arc to the next heading
      const double next = std::atan2(route[i + 1].y - route[i].y, route[i + 1].x - route[i].x);
      const double turn = std::remainder(next - heading, 2 * std::numbers::pi);
      const double arc = radius * std::abs(turn);
      for (double s = 0.0; s < arc; s += step) emit(heading + turn * (s + step / 2) / arc, std::min(step, arc - s));
    }
  }
  return samples;
}

TEST(Generalizer, NoisyOdometryStillFindsTheCorners) {
  const std::vector<P> route = {{0, 0}, {15, 0}, {15, 12}, {3, 12}, {3, 20}, {20, 20}, {20, 8}};
  const double angles[] = {0.0, 90.0, 90.0, -90.0, -90.0, -90.0};
  const double lengths[] = {15.0, 12.0, 12.0, 8.0, 17.0, 12.0};
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Result r = run(noisy_drive(route, seed));
    ASSERT_EQ(r.corners.size(), 6u) << "seed " << seed;
    for (std::size_t i = 1; i < 6; ++i)
      EXPECT_NEAR(r.corners[i].angle_deg, angles[i], 10.0) << "seed " << seed << " corner " << i;
    for (std::size_t i = 0; i < 6; ++i)
      EXPECT_NEAR(r.corners[i].length_m, lengths[i], 1.0) << "seed " << seed << " corner " << i;
  }
}

}  // namespace
}  // namespace routegraph::corners
