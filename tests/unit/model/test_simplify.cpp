// douglas_peucker: the one simplifier the importers share.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "routegraph/model/simplify.hpp"

using routegraph::model::douglas_peucker;
using routegraph::model::Vec2;

TEST(DouglasPeucker, StraightLineKeepsItsEndsAndAnLItsCorner) {
  std::vector<Vec2> line;
  for (int i = 0; i <= 10; ++i) line.emplace_back(i, 0.01 * (i % 2));
  EXPECT_EQ(douglas_peucker(line, 0.05), (std::vector<std::size_t>{0, 10}));
  const std::vector<Vec2> l{{0, 0}, {5, 0}, {10, 0}, {10, 5}, {10, 10}};
  EXPECT_EQ(douglas_peucker(l, 0.1), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_TRUE(douglas_peucker({}, 1.0).empty());
  EXPECT_EQ(douglas_peucker(std::vector<Vec2>{{1, 1}}, 1.0), (std::vector<std::size_t>{0}));
}

TEST(DouglasPeucker, AUTurnSplitsBecauseDistancesAreToTheSegment) {
  // Out 10 m and back 8 m along the same line: every point is on the chord's line, but the
  // tip is 2 m beyond the chord's end.
  const std::vector<Vec2> u{{0, 0}, {5, 0}, {10, 0}, {6, 0}, {2, 0}};
  EXPECT_EQ(douglas_peucker(u, 0.5), (std::vector<std::size_t>{0, 2, 4}));
}

TEST(DouglasPeucker, MustSplitForcesASplitWithinTheTolerance) {
  const std::vector<Vec2> ring{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 0}};
  // The chord of a ring is a point: split it anyway, at the farthest vertex.
  const auto closed = [&](std::size_t first, std::size_t last) { return (ring[last] - ring[first]).norm() < 1e-9; };
  EXPECT_EQ(douglas_peucker(ring, 100.0, closed), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(douglas_peucker(ring, 100.0), (std::vector<std::size_t>{0, 4}));
}

TEST(DouglasPeucker, ALongArcKeepsWhatTheToleranceNeeds) {
  // 200,000 points on a 1 km semicircle: splits are balanced (the farthest point is the
  // middle), and the kept chords are within the tolerance, so about pi / sqrt(8 e / r) of them.
  std::vector<Vec2> arc;
  const double r = 1000.0;
  for (int i = 0; i <= 200000; ++i) {
    const double a = M_PI * i / 200000.0;
    arc.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const auto kept = douglas_peucker(arc, 0.1);
  const double expected = M_PI / std::sqrt(8.0 * 0.1 / r);  // chords with sagitta 0.1 m: ~111
  EXPECT_GT(kept.size(), 0.8 * expected);
  EXPECT_LT(kept.size(), 2.5 * expected);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), arc.size() - 1);
}
