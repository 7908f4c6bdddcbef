#include <gtest/gtest.h>

#include <cmath>

#include "routegraph/model/topology.hpp"

using namespace routegraph::model;

namespace {
// A T: west (w) - centre (c) - east (e), and a stem south (s). All two-way.
Graph t_graph() {
  Graph g;
  g.nodes = {{"w", {}, {-10, 0}, {}}, {"c", {}, {0, 0}, {}}, {"e", {}, {20, 0}, {}}, {"s", {}, {0, -5}, {}}};
  g.corridors = {{"wc", "w", "c"}, {"ce", "c", "e"}, {"cs", "c", "s"}};
  return g;
}

const Junction* find(const Topology& t, const std::string& label) {
  for (JunctionIndex j = 0; j < t.junctions().size(); ++j)
    if (!t.junction(j).turn && t.junction_label(j) == label) return &t.junction(j);
  return nullptr;
}
}  // namespace

TEST(Topology, DirectedCorridorsKnowTheirReverse) {
  Topology t(t_graph());
  ASSERT_EQ(t.corridors().size(), 6u);
  auto wc = t.find_corridor("wc");
  auto cw = t.find_corridor("wc~");
  ASSERT_TRUE(wc && cw);
  EXPECT_EQ(t.corridor(*wc).reverse, *cw);
  EXPECT_EQ(t.corridor(*cw).reverse, *wc);
  EXPECT_DOUBLE_EQ(t.corridor(*wc).length, 10.0);
  EXPECT_EQ(t.node_id(t.corridor(*cw).from), "c");
}

TEST(Topology, JunctionsAreOrderedPairsWithoutReversal) {
  Topology t(t_graph());
  // Node c has degree 3: 3 * 2 ordinary junctions; leaves have none.
  EXPECT_EQ(t.junction_count(), 6u);
  // One turn-junction per directed corridor with a reverse.
  EXPECT_EQ(t.turn_junction_count(), 6u);
  const Junction* straight = find(t, "w>c>e");
  const Junction* right = find(t, "w>c>s");
  const Junction* left = find(t, "e>c>s");
  ASSERT_TRUE(straight && right && left);
  EXPECT_NEAR(straight->angle_deg, 0.0, 1e-9);
  EXPECT_NEAR(right->angle_deg, -90.0, 1e-9);  // heading east, turning south = right
  EXPECT_NEAR(left->angle_deg, 90.0, 1e-9);    // heading west, turning south = left
  EXPECT_DOUBLE_EQ(right->out_length, 5.0);
}

TEST(Topology, OnewayCorridorsGiveOneDirectionAndNoTurnJunction) {
  Graph g = t_graph();
  g.corridors[1].oneway = true;  // c -> e only
  Topology t(g);
  EXPECT_EQ(t.corridors().size(), 5u);
  EXPECT_FALSE(t.find_corridor("ce~"));
  EXPECT_EQ(t.turn_junction_count(), 4u);
  EXPECT_FALSE(find(t, "e>c>s"));
  EXPECT_TRUE(find(t, "w>c>e"));
  EXPECT_EQ(t.corridors_into(*t.find_node("e")).size(), 1u);
  EXPECT_EQ(t.corridors_out_of(*t.find_node("e")).size(), 0u);
}

TEST(Topology, TurnJunctionIsSharedByEveryJunctionIntoTheCorridor) {
  Topology t(t_graph());
  const DirectedIndex cs = *t.find_corridor("cs");
  const auto turn = t.turn_junction_of(cs);
  ASSERT_TRUE(turn);
  EXPECT_TRUE(t.junction(*turn).turn);
  EXPECT_DOUBLE_EQ(t.junction(*turn).angle_deg, 180.0);
  EXPECT_EQ(t.junction(*turn).out, *t.find_corridor("cs~"));
  // Junctions w>c>s and e>c>s lead into cs; both have the same turn-junction as successor.
  int into = 0;
  for (JunctionIndex j : t.junctions_into(cs)) {
    if (t.junction(j).turn) continue;
    ++into;
    bool has_turn = false;
    for (JunctionIndex s : t.successors(j)) has_turn |= (s == *turn);
    EXPECT_TRUE(has_turn);
  }
  EXPECT_EQ(into, 2);
}

TEST(Topology, AngleUsesGeometryEndSegments) {
  Graph g;
  g.nodes = {{"a", {}, {0, 0}, {}}, {"b", {}, {10, 10}, {}}, {"c", {}, {20, 10}, {}}};
  // a -> b leaves east, then bends north into b: its last segment heads north.
  Corridor ab{"ab", "a", "b"};
  ab.geometry = {{0, 0}, {10, 0}, {10, 10}};
  g.corridors = {ab, {"bc", "b", "c"}};
  Topology t(g);
  EXPECT_NEAR(find(t, "a>b>c")->angle_deg, -90.0, 1e-9);
  EXPECT_NEAR(find(t, "c>b>a")->angle_deg, 90.0, 1e-9);  // west, then south along the bend
  EXPECT_DOUBLE_EQ(t.corridor(*t.find_corridor("ab")).length, 20.0);
}

TEST(Topology, AnglesAreInHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI);
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-12);
}

TEST(Topology, DanglingCorridorsAreSkipped) {
  Graph g = t_graph();
  g.corridors.push_back({"cx", "c", "nowhere"});
  Topology t(g);
  EXPECT_EQ(t.corridors().size(), 6u);
}

TEST(Topology, NearestCorridorAndPointAt) {
  Topology t(t_graph());
  auto near = t.nearest_corridor({5, 1});
  ASSERT_TRUE(near);
  EXPECT_EQ(t.corridor(near->corridor).id, "ce");
  EXPECT_NEAR(near->offset, 5.0, 1e-12);
  EXPECT_NEAR(near->distance, 1.0, 1e-12);
  const Vec2 p = t.point_at(*t.find_corridor("ce~"), 5.0);
  EXPECT_NEAR(p.x(), 15.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  const Vec2 clamped = t.point_at(*t.find_corridor("ce"), 100.0);
  EXPECT_NEAR(clamped.x(), 20.0, 1e-12);
}
