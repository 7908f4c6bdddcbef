// The planar kernel (model/planar.hpp) on hand-computed cases, degenerate input included.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "routegraph/model/planar.hpp"

namespace routegraph::model {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Planar, DegreesAndRadians) {
  EXPECT_EQ(deg_to_rad(180.0), kPi);
  EXPECT_EQ(rad_to_deg(kPi), 180.0);
  EXPECT_EQ(deg_to_rad(30.0), 30.0 * kPi / 180.0);  // this exact rounding, documented
  EXPECT_DOUBLE_EQ(rad_to_deg(deg_to_rad(37.5)), 37.5);
}

TEST(Planar, WrapsAnglesIntoTheHalfOpenRange) {
  EXPECT_EQ(wrap_angle(kPi), kPi);
  EXPECT_EQ(wrap_angle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(3 * kPi / 2), -kPi / 2);
  EXPECT_DOUBLE_EQ(wrap_angle(10 * kPi + 0.25), 0.25);
  EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<double>::infinity())));
  EXPECT_EQ(wrap_deg(190.0), -170.0);
  EXPECT_EQ(wrap_deg(-180.0), 180.0);
  EXPECT_EQ(wrap_deg(720.0 + 45.0), 45.0);
  EXPECT_EQ(angle_difference_deg(350.0, 10.0), 20.0);
  EXPECT_EQ(angle_difference_deg(-170.0, 170.0), 20.0);
  EXPECT_EQ(angle_difference_deg(0.0, 180.0), 180.0);
}

TEST(Planar, SegmentProjectionAndDistance) {
  const Vec2 a(0, 0), b(10, 0);
  EXPECT_EQ(project_param(Vec2(2.5, 3), a, b), 0.25);
  EXPECT_EQ(project_param(Vec2(-5, 1), a, b), 0.0);  // clamped
  EXPECT_EQ(project_param(Vec2(15, 1), a, b), 1.0);
  EXPECT_EQ(project_param(Vec2(3, 3), a, a), 0.0);   // degenerate
  EXPECT_EQ(segment_distance(Vec2(2.5, 3), a, b), 3.0);
  EXPECT_EQ(segment_distance(Vec2(13, 4), a, b), 5.0);
  const SegmentPoint at = nearest_on_segment(Vec2(4, -2), a, b);
  EXPECT_EQ(at.t, 0.4);
  EXPECT_EQ(at.point, Vec2(4, 0));
  EXPECT_EQ(at.distance, 2.0);
}

TEST(Planar, PolylineProjection) {
  const std::vector<Vec2> l{{0, 0}, {10, 0}, {10, 10}};
  PolylinePoint at = nearest_on_polyline(Vec2(11, 4), l);
  EXPECT_EQ(at.segment, 1u);
  EXPECT_EQ(at.distance, 1.0);
  EXPECT_EQ(at.offset, 14.0);
  EXPECT_EQ(at.point, Vec2(10, 4));
  at = nearest_on_polyline(Vec2(3, -1), l);
  EXPECT_EQ(at.segment, 0u);
  EXPECT_EQ(at.offset, 3.0);
  // Equally near both segments (the corner): the first wins.
  at = nearest_on_polyline(Vec2(11, -1), l);
  EXPECT_EQ(at.segment, 0u);
  EXPECT_EQ(at.offset, 10.0);
  // Fewer than two points: no segment.
  EXPECT_TRUE(std::isinf(nearest_on_polyline(Vec2(1, 1), {Vec2(0, 0)}).distance));
  EXPECT_TRUE(std::isinf(nearest_on_polyline(Vec2(1, 1), {}).distance));
}

TEST(Planar, TurnsAndCrossings) {
  EXPECT_DOUBLE_EQ(signed_angle(Vec2(1, 0), Vec2(0, 1)), kPi / 2);  // left is positive
  EXPECT_DOUBLE_EQ(signed_angle(Vec2(1, 0), Vec2(0, -1)), -kPi / 2);
  EXPECT_DOUBLE_EQ(turn_deg(Vec2(0, 0), Vec2(10, 0), Vec2(10, -5)), 90.0);
  EXPECT_EQ(turn_deg(Vec2(0, 0), Vec2(0, 0)), 0.0);
  const auto s = crossing_param(Vec2(0, 0), Vec2(10, 0), Vec2(4, -1), Vec2(4, 1));
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(*s, 0.4);
  EXPECT_FALSE(crossing_param(Vec2(0, 0), Vec2(10, 0), Vec2(0, 1), Vec2(10, 1)));  // parallel
  EXPECT_FALSE(crossing_param(Vec2(0, 0), Vec2(10, 0), Vec2(10, -1), Vec2(10, 1)));  // at an end
}

}  // namespace
}  // namespace routegraph::model
