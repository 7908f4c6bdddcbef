#include <gtest/gtest.h>

#include <cmath>

#include "routegraph/geometry/intersect.hpp"

using routegraph::geometry::Crossing;
using routegraph::geometry::intersect;
using routegraph::geometry::TaggedPolyline;
using routegraph::model::Vec2;

namespace {
TaggedPolyline line(std::size_t tag, std::vector<Vec2> points) { return {tag, std::move(points)}; }
}  // namespace

TEST(Intersect, XCrossingIsReportedAtTheExactPoint) {
  const auto crossings = intersect({line(0, {{-1, -1}, {1, 1}}), line(1, {{-1, 1}, {1, -1}})});
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_EQ(crossings[0].tag_a, 0u);
  EXPECT_EQ(crossings[0].tag_b, 1u);
  EXPECT_DOUBLE_EQ(crossings[0].point.x(), 0.0);
  EXPECT_DOUBLE_EQ(crossings[0].point.y(), 0.0);
}

TEST(Intersect, TagsAreOrderedWhateverTheInputOrder) {
  const auto crossings = intersect({line(7, {{0, -1}, {0, 1}}), line(3, {{-1, 0}, {1, 0}})});
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_EQ(crossings[0].tag_a, 3u);
  EXPECT_EQ(crossings[0].tag_b, 7u);
}

TEST(Intersect, TTouchingCountsAsCrossing) {
  // The stem ends on the middle of the bar: an end point of one polyline only.
  const auto crossings = intersect({line(0, {{-5, 0}, {5, 0}}), line(1, {{0, -3}, {0, 0}})});
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_DOUBLE_EQ(crossings[0].point.x(), 0.0);
  EXPECT_DOUBLE_EQ(crossings[0].point.y(), 0.0);
}

TEST(Intersect, CollinearOverlapIsOneMeeting) {
  const auto crossings = intersect({line(0, {{0, 0}, {10, 0}}), line(1, {{4, 0}, {20, 0}})});
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_DOUBLE_EQ(crossings[0].point.x(), 7.0);  // middle of the overlap [4, 10]
  EXPECT_DOUBLE_EQ(crossings[0].point.y(), 0.0);
}

TEST(Intersect, SharedEndPointIsNotReported) {
  // Three corridors meeting at their common node (0, 0), one of them a polyline.
  const auto crossings = intersect({line(0, {{0, 0}, {10, 0}}), line(1, {{0, 5}, {0, 0}}),
                                    line(2, {{-3, -3}, {-1, 0.5}, {0, 0}})});
  EXPECT_TRUE(crossings.empty());
}

TEST(Intersect, SharedEndPointWithOverlapIsReported) {
  // Both start at (0, 0) but run along each other: not just a common node.
  // Meetings: the overlap [0, 4] (its middle) and the vertex (4, 0) where the second leaves.
  const auto crossings = intersect({line(0, {{0, 0}, {10, 0}}), line(1, {{0, 0}, {4, 0}, {4, 4}})});
  ASSERT_EQ(crossings.size(), 2u);
  EXPECT_DOUBLE_EQ(crossings[0].point.x(), 2.0);
  EXPECT_DOUBLE_EQ(crossings[1].point.x(), 4.0);
}

TEST(Intersect, NearParallelLinesThatDoNotMeet) {
  // Almost parallel, 1e-9 apart at the near end: exact predicates say no.
  const auto crossings = intersect({line(0, {{0, 0}, {1000, 0}}), line(1, {{0, 1e-9}, {1000, 1e-3}})});
  EXPECT_TRUE(crossings.empty());
}

TEST(Intersect, NearParallelLinesThatDoMeet) {
  const auto crossings = intersect({line(0, {{0, 0}, {1000, 0}}), line(1, {{0, -1e-9}, {1000, 1e-3}})});
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_NEAR(crossings[0].point.y(), 0.0, 1e-12);
  EXPECT_GT(crossings[0].point.x(), 0.0);
  EXPECT_LT(crossings[0].point.x(), 1e-3);
}

TEST(Intersect, CrossingAtAnInteriorVertexIsReportedOnce) {
  // The polyline bends exactly on the other line: found by both of its segments.
  const auto crossings = intersect({line(0, {{-1, -1}, {0, 0}, {1, -1}}), line(1, {{-2, 0}, {2, 0}})});
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_DOUBLE_EQ(crossings[0].point.x(), 0.0);
}

TEST(Intersect, SelfCrossingOfOnePolylineIsIgnored) {
  EXPECT_TRUE(intersect({line(0, {{0, 0}, {2, 2}, {2, 0}, {0, 2}})}).empty());
}

TEST(Intersect, MultipleCrossingsOfOnePairAreAllReported) {
  const auto crossings = intersect({line(0, {{0, 0}, {10, 0}}), line(1, {{1, -1}, {2, 1}, {3, -1}})});
  EXPECT_EQ(crossings.size(), 2u);
}

TEST(Intersect, NonFiniteAndDegenerateSegmentsAreSkipped) {
  const double nan = std::nan("");
  const auto crossings = intersect({line(0, {{-1, 0}, {1, 0}}), line(1, {{0, -1}, {nan, 1}}), line(2, {{0, 0}, {0, 0}})});
  EXPECT_TRUE(crossings.empty());
}

TEST(Intersect, GridOfStraightLinesHasEveryInteriorCrossing) {
  // 20 horizontal and 20 vertical lines crossing each other away from their end points.
  std::vector<TaggedPolyline> lines;
  for (int i = 0; i < 20; ++i) lines.push_back(line(lines.size(), {{-1, double(i)}, {20, double(i)}}));
  for (int i = 0; i < 20; ++i) lines.push_back(line(lines.size(), {{double(i), -1}, {double(i), 20}}));
  EXPECT_EQ(intersect(lines).size(), 400u);
}

TEST(Intersect, SegmentsGiveTheCrossingsOfTheirTwoPointPolylines) {
  // Random segments between points of a coarse lattice, so that crossings, T's, shared ends,
  // collinear overlaps, copies and degenerate segments all occur; some tags repeat (a
  // polyline's pieces, whose meetings are not reported).
  using routegraph::geometry::TaggedSegment;
  std::uint32_t state = 12345;
  const auto next = [&state](int n) {
    state = state * 1664525u + 1013904223u;
    return static_cast<int>((state >> 8) % static_cast<std::uint32_t>(n));
  };
  std::vector<TaggedSegment> segments;
  std::vector<TaggedPolyline> polylines;
  for (std::size_t i = 0; i < 400; ++i) {
    const Vec2 a(next(12), next(12)), b(next(12), next(12));
    const std::size_t tag = next(5) == 0 && i > 0 ? segments.back().tag : i;
    segments.push_back({tag, a, b});
    polylines.push_back(line(tag, {a, b}));
  }
  const auto from_segments = intersect(segments);
  const auto from_polylines = intersect(polylines);
  ASSERT_GT(from_polylines.size(), 1000u);
  ASSERT_EQ(from_segments.size(), from_polylines.size());
  for (std::size_t k = 0; k < from_polylines.size(); ++k) {
    EXPECT_EQ(from_segments[k].tag_a, from_polylines[k].tag_a);
    EXPECT_EQ(from_segments[k].tag_b, from_polylines[k].tag_b);
    EXPECT_EQ(from_segments[k].point, from_polylines[k].point);
  }
}
