// The corridor index against a linear scan over every segment.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "routegraph/model/corridor_index.hpp"

namespace routegraph::model {
namespace {

// Reference: the nearest point by looking at every segment (ties: first in order).
CorridorPoint scan(const Topology& t, const Vec2& p) {
  CorridorPoint best;
  best.distance = 1e300;
  for (DirectedIndex c = 0; c < t.corridors().size(); ++c) {
    const auto& line = t.corridor(c).polyline;
    if (!t.corridor(c).forward && t.corridor(c).reverse != kNone) continue;
    double along = 0;
    for (std::size_t k = 1; k < line.size(); ++k) {
      const Vec2 d = line[k] - line[k - 1];
      const double u = d.squaredNorm() == 0 ? 0 : std::clamp((p - line[k - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const Vec2 q = line[k - 1] + u * d;
      if ((q - p).norm() < best.distance) best = CorridorPoint{c, along + u * d.norm(), (q - p).norm(), q};
      along += d.norm();
    }
  }
  return best;
}

Graph random_graph(std::mt19937_64& rng, int nodes) {
  Graph g;
  std::uniform_real_distribution<double> coord(-200, 200);
  for (int i = 0; i < nodes; ++i) g.nodes.push_back({"n" + std::to_string(i), std::nullopt, Vec2(coord(rng), coord(rng)), std::nullopt});
  std::uniform_int_distribution<int> pick(0, nodes - 1);
  for (int i = 0; i < 2 * nodes; ++i) {
    Corridor c;
    c.id = "c" + std::to_string(i);
    c.from = g.nodes[pick(rng)].id;
    c.to = g.nodes[pick(rng)].id;
    c.oneway = i % 5 == 0;
    if (i % 3 == 0) c.geometry = {g.find_node(c.from)->position, Vec2(coord(rng), coord(rng)), g.find_node(c.to)->position};
    g.corridors.push_back(c);
  }
  return g;
}

TEST(CorridorIndex, EqualsALinearScanOnRandomGraphs) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-260, 260);
  for (int nodes : {1, 2, 10, 200}) {
    const Graph g = random_graph(rng, nodes);
    const Topology t(g);
    const CorridorIndex index(t);
    for (int q = 0; q < 300; ++q) {
      const Vec2 p(coord(rng), coord(rng));
      const auto got = index.nearest(p);
      ASSERT_TRUE(got);
      const CorridorPoint want = scan(t, p);
      EXPECT_EQ(got->corridor, want.corridor);
      EXPECT_DOUBLE_EQ(got->distance, want.distance);
      EXPECT_NEAR(got->offset, want.offset, 1e-9);
      EXPECT_EQ(t.nearest_corridor(p)->corridor, got->corridor);
    }
  }
}

TEST(CorridorIndex, FilterAndEmptyGraphs) {
  Graph g;
  g.nodes = {{"a", std::nullopt, Vec2(0, 0), std::nullopt}, {"b", std::nullopt, Vec2(10, 0), std::nullopt},
             {"c", std::nullopt, Vec2(0, 10), std::nullopt}};
  g.corridors = {{"ab", "a", "b"}, {"ac", "a", "c"}};
  const Topology t(g);
  const CorridorIndex index(t);
  EXPECT_EQ(t.corridor(index.nearest({5, 1})->corridor).id, "ab");
  const auto not_ab = index.nearest({5, 1}, [&](DirectedIndex d) { return t.corridor(d).id != "ab"; });
  ASSERT_TRUE(not_ab);
  EXPECT_EQ(t.corridor(not_ab->corridor).id, "ac");
  EXPECT_NEAR(not_ab->distance, std::hypot(5.0, 0.0), 1e-12);
  EXPECT_FALSE(index.nearest({5, 1}, [](DirectedIndex) { return false; }));
  const Topology empty{Graph{}};
  EXPECT_FALSE(CorridorIndex(empty).nearest({0, 0}));
}

}  // namespace
}  // namespace routegraph::model
