#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "routegraph/error.hpp"
#include "routegraph/model/edit.hpp"

using namespace routegraph::model;
using routegraph::ContractError;

namespace {
// An L: a (0,0) - b (10,0) - c (10,5); "ab" straight, "bc" with a bent geometry and a width.
Graph l_graph() {
  Graph g;
  g.name = "L";
  g.nodes = {{"a", {}, {0, 0}, {"1"}}, {"b", {}, {10, 0}, {"1"}}, {"c", {}, {10, 5}, {}}};
  Corridor ab{"ab", "a", "b"};
  ab.width = 2.0;
  ab.name = "Hall";
  Corridor bc{"bc", "b", "c"};
  bc.geometry = {{10, 0}, {12, 0}, {12, 5}, {10, 5}};  // 2 + 5 + 2 = 9 m
  bc.oneway = true;
  bc.provenance = {"osm:way/1"};
  g.corridors = {ab, bc};
  return g;
}

// Structural equality of two graphs (the model has no operator==).
bool same(const Graph& x, const Graph& y) {
  if (x.name != y.name || x.nodes.size() != y.nodes.size() || x.corridors.size() != y.corridors.size())
    return false;
  for (std::size_t i = 0; i < x.nodes.size(); ++i) {
    const Node &p = x.nodes[i], &q = y.nodes[i];
    if (p.id != q.id || p.name != q.name || p.position != q.position || p.level != q.level) return false;
  }
  for (std::size_t i = 0; i < x.corridors.size(); ++i) {
    const Corridor &p = x.corridors[i], &q = y.corridors[i];
    if (p.id != q.id || p.from != q.from || p.to != q.to || p.oneway != q.oneway || p.width != q.width ||
        p.measured_length != q.measured_length || p.geometry != q.geometry || p.name != q.name ||
        p.provenance != q.provenance)
      return false;
  }
  return true;
}

// Runs an edit that must throw ContractError and checks that the graph is untouched.
template <typename Edit>
void expect_refused(Edit edit) {
  Graph g = l_graph();
  EXPECT_THROW(edit(g), ContractError);
  EXPECT_TRUE(same(g, l_graph())) << "a failed edit changed the graph";
}
}  // namespace

TEST(Edit, SameHelperSeesDifferences) {
  Graph g = l_graph();
  EXPECT_TRUE(same(g, l_graph()));
  g.corridors[1].geometry[1].x() = 11;
  EXPECT_FALSE(same(g, l_graph()));
}

TEST(Edit, AddNodeAppends) {
  Graph g = l_graph();
  add_node(g, {"d", std::string("Door"), {3, 4}, {"2"}});
  ASSERT_EQ(g.nodes.size(), 4u);
  EXPECT_EQ(g.nodes.back().id, "d");
  EXPECT_EQ(g.find_node("d")->position, Vec2(3, 4));
  EXPECT_EQ(g.find_node("d")->name, "Door");
}

TEST(Edit, AddNodeRefusesEmptyOrDuplicateId) {
  expect_refused([](Graph& g) { add_node(g, {"", {}, {1, 1}, {}}); });
  expect_refused([](Graph& g) { add_node(g, {"b", {}, {1, 1}, {}}); });
}

TEST(Edit, AddNodeMayReuseACorridorId) {
  Graph g = l_graph();
  add_node(g, {"ab", {}, {1, 1}, {}});  // nodes and corridors have separate id spaces
  EXPECT_EQ(g.nodes.size(), 4u);
}

TEST(Edit, AddCorridorKeepsGivenId) {
  Graph g = l_graph();
  Corridor ca{"diag", "c", "a"};
  ca.width = 1.5;
  EXPECT_EQ(add_corridor(g, ca), "diag");
  ASSERT_NE(g.find_corridor("diag"), nullptr);
  EXPECT_EQ(g.find_corridor("diag")->width, 1.5);
  EXPECT_DOUBLE_EQ(corridor_length(g, *g.find_corridor("diag")), std::hypot(10.0, 5.0));
}

TEST(Edit, AddCorridorMakesUpUniqueIds) {
  Graph g = l_graph();
  EXPECT_EQ(add_corridor(g, {"", "a", "c"}), "a-c");
  EXPECT_EQ(add_corridor(g, {"", "a", "c"}), "a-c-2");
  EXPECT_EQ(add_corridor(g, {"", "a", "c"}), "a-c-3");
  EXPECT_EQ(g.corridors.size(), 5u);
}

TEST(Edit, AddCorridorRefusesBadInput) {
  expect_refused([](Graph& g) { add_corridor(g, {"ab", "a", "c"}); });    // id taken
  expect_refused([](Graph& g) { add_corridor(g, {"x", "a", "nope"}); });  // missing node
  expect_refused([](Graph& g) { add_corridor(g, {"x", "nope", "a"}); });
  expect_refused([](Graph& g) { add_corridor(g, {"x", "a", "a"}); });     // self-loop
  expect_refused([](Graph& g) { add_corridor(g, {"", "b", "b"}); });
}

TEST(Edit, RemoveNodeRemovesTouchingCorridors) {
  Graph g = l_graph();
  EXPECT_EQ(remove_element(g, "b"), 2u);
  EXPECT_EQ(g.nodes.size(), 2u);
  EXPECT_TRUE(g.corridors.empty());
  EXPECT_EQ(g.find_node("b"), nullptr);
}

TEST(Edit, RemoveLeafNodeKeepsOtherCorridors) {
  Graph g = l_graph();
  EXPECT_EQ(remove_element(g, "a"), 1u);
  ASSERT_EQ(g.corridors.size(), 1u);
  EXPECT_EQ(g.corridors[0].id, "bc");
}

TEST(Edit, RemoveCorridorKeepsNodes) {
  Graph g = l_graph();
  EXPECT_EQ(remove_element(g, "bc"), 1u);
  EXPECT_EQ(g.nodes.size(), 3u);
  EXPECT_EQ(g.find_corridor("bc"), nullptr);
}

TEST(Edit, RemoveLooksUpNodesFirst) {
  Graph g = l_graph();
  add_node(g, {"ab", {}, {5, 5}, {}});
  EXPECT_EQ(remove_element(g, "ab"), 0u);  // the node, not the corridor
  EXPECT_NE(g.find_corridor("ab"), nullptr);
  EXPECT_EQ(g.find_node("ab"), nullptr);
}

TEST(Edit, RemoveUnknownIdThrows) {
  expect_refused([](Graph& g) { remove_element(g, "nothing"); });
}

TEST(Edit, MoveNodeDragsGeometryEnds) {
  Graph g = l_graph();
  move_node(g, "c", {11, 6});
  EXPECT_EQ(g.find_node("c")->position, Vec2(11, 6));
  const auto& geometry = g.find_corridor("bc")->geometry;
  EXPECT_EQ(geometry.back(), Vec2(11, 6));
  EXPECT_EQ(geometry.front(), Vec2(10, 0));  // the other end stays
  EXPECT_EQ(geometry[1], Vec2(12, 0));       // inner vertices stay
  move_node(g, "b", {9, 0});
  EXPECT_EQ(g.find_corridor("bc")->geometry.front(), Vec2(9, 0));
  EXPECT_TRUE(g.find_corridor("ab")->geometry.empty());  // straight corridors stay straight
  EXPECT_DOUBLE_EQ(corridor_length(g, *g.find_corridor("ab")), 9.0);
}

TEST(Edit, MoveUnknownNodeThrows) {
  expect_refused([](Graph& g) { move_node(g, "ab", {1, 1}); });  // a corridor, not a node
}

TEST(Edit, RenameNodeUpdatesReferences) {
  Graph g = l_graph();
  rename_element(g, "b", "corner");
  EXPECT_EQ(g.find_node("b"), nullptr);
  ASSERT_NE(g.find_node("corner"), nullptr);
  EXPECT_EQ(g.find_corridor("ab")->to, "corner");
  EXPECT_EQ(g.find_corridor("bc")->from, "corner");
}

TEST(Edit, RenameCorridor) {
  Graph g = l_graph();
  rename_element(g, "bc", "ramp");
  EXPECT_EQ(g.find_corridor("bc"), nullptr);
  ASSERT_NE(g.find_corridor("ramp"), nullptr);
  EXPECT_EQ(g.find_corridor("ramp")->from, "b");
}

TEST(Edit, RenameToSameIdIsANoOp) {
  Graph g = l_graph();
  rename_element(g, "b", "b");
  EXPECT_TRUE(same(g, l_graph()));
}

TEST(Edit, RenameRefusesTakenEmptyOrUnknown) {
  expect_refused([](Graph& g) { rename_element(g, "a", "b"); });
  expect_refused([](Graph& g) { rename_element(g, "ab", "bc"); });
  expect_refused([](Graph& g) { rename_element(g, "a", ""); });
  expect_refused([](Graph& g) { rename_element(g, "nothing", "x"); });
}

TEST(Edit, SplitStraightCorridor) {
  Graph g = l_graph();
  EXPECT_EQ(split_corridor(g, "ab", 4.0, "m"), "ab-2");
  ASSERT_EQ(g.corridors.size(), 3u);
  const Corridor& head = g.corridors[0];
  const Corridor& tail = g.corridors[1];  // inserted right after the original
  EXPECT_EQ(head.id, "ab");
  EXPECT_EQ(head.from, "a");
  EXPECT_EQ(head.to, "m");
  EXPECT_EQ(tail.id, "ab-2");
  EXPECT_EQ(tail.from, "m");
  EXPECT_EQ(tail.to, "b");
  EXPECT_TRUE(head.geometry.empty());
  EXPECT_TRUE(tail.geometry.empty());
  EXPECT_EQ(tail.width, 2.0);
  EXPECT_EQ(tail.name, "Hall");
  EXPECT_EQ(g.find_node("m")->position, Vec2(4, 0));
  EXPECT_EQ(g.find_node("m")->level, "1");  // both ends on level 1
  EXPECT_DOUBLE_EQ(corridor_length(g, head), 4.0);
  EXPECT_DOUBLE_EQ(corridor_length(g, tail), 6.0);
}

TEST(Edit, SplitBentCorridorCutsItsGeometry) {
  Graph g = l_graph();
  EXPECT_EQ(split_corridor(g, "bc", 4.5, "mid", std::string("bc-upper")), "bc-upper");
  const Corridor* head = g.find_corridor("bc");
  const Corridor* tail = g.find_corridor("bc-upper");
  ASSERT_TRUE(head && tail);
  EXPECT_EQ(g.find_node("mid")->position, Vec2(12, 2.5));
  EXPECT_FALSE(g.find_node("mid")->level);  // b and c are on different levels
  EXPECT_EQ(head->geometry, (std::vector<Vec2>{{10, 0}, {12, 0}, {12, 2.5}}));
  EXPECT_EQ(tail->geometry, (std::vector<Vec2>{{12, 2.5}, {12, 5}, {10, 5}}));
  EXPECT_TRUE(tail->oneway);
  EXPECT_EQ(tail->provenance, (std::vector<std::string>{"osm:way/1"}));
  EXPECT_DOUBLE_EQ(corridor_length(g, *head) + corridor_length(g, *tail), 9.0);
}

TEST(Edit, SplitAtAVertexDoesNotDuplicateIt) {
  Graph g = l_graph();
  split_corridor(g, "bc", 2.0, "mid");
  EXPECT_EQ(g.find_corridor("bc")->geometry, (std::vector<Vec2>{{10, 0}, {12, 0}}));
  EXPECT_EQ(g.find_corridor("bc-2")->geometry, (std::vector<Vec2>{{12, 0}, {12, 5}, {10, 5}}));
}

TEST(Edit, SplitSharesMeasuredLengthInProportion) {
  Graph g = l_graph();
  g.corridors[0].measured_length = 20.0;  // geometric 10 m: offsets are in measured metres
  split_corridor(g, "ab", 5.0, "m");
  EXPECT_EQ(g.find_node("m")->position, Vec2(2.5, 0));
  EXPECT_DOUBLE_EQ(*g.find_corridor("ab")->measured_length, 5.0);
  EXPECT_DOUBLE_EQ(*g.find_corridor("ab-2")->measured_length, 15.0);
}

TEST(Edit, SplitRefusesBadArguments) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_refused([](Graph& g) { split_corridor(g, "nothing", 1.0, "m"); });
  expect_refused([](Graph& g) { split_corridor(g, "ab", 0.0, "m"); });
  expect_refused([](Graph& g) { split_corridor(g, "ab", 10.0, "m"); });
  expect_refused([](Graph& g) { split_corridor(g, "ab", -1.0, "m"); });
  expect_refused([nan](Graph& g) { split_corridor(g, "ab", nan, "m"); });
  expect_refused([](Graph& g) { split_corridor(g, "ab", 5.0, "b"); });   // node id taken
  expect_refused([](Graph& g) { split_corridor(g, "ab", 5.0, ""); });
  expect_refused([](Graph& g) { split_corridor(g, "ab", 5.0, "m", std::string("bc")); });  // corridor id taken
}

TEST(Edit, SplitRefusesDanglingStraightCorridor) {
  Graph g = l_graph();
  g.corridors[0].to = "ghost";
  const Graph before = g;
  EXPECT_THROW(split_corridor(g, "ab", 5.0, "m"), ContractError);
  EXPECT_TRUE(same(g, before));
}

TEST(Edit, MergeNodesReattachesAndDropsLoops) {
  Graph g = l_graph();
  add_node(g, {"b2", {}, {10.2, 0}, {}});
  add_corridor(g, {"b2c", "b2", "c"});
  add_corridor(g, {"bb2", "b", "b2"});  // becomes a self-loop
  Corridor bent{"b2a", "b2", "a"};
  bent.geometry = {{10.2, 0}, {5, 1}, {0, 0}};
  add_corridor(g, bent);
  EXPECT_EQ(merge_nodes(g, "b", "b2"), 1u);
  EXPECT_EQ(g.find_node("b2"), nullptr);
  EXPECT_EQ(g.find_corridor("bb2"), nullptr);
  EXPECT_EQ(g.find_corridor("b2c")->from, "b");
  EXPECT_EQ(g.find_corridor("b2a")->from, "b");
  EXPECT_EQ(g.find_corridor("b2a")->geometry.front(), Vec2(10, 0));  // snapped to the kept node
  EXPECT_EQ(g.corridors.size(), 4u);
}

TEST(Edit, MergeRefusesUnknownOrSameNode) {
  expect_refused([](Graph& g) { merge_nodes(g, "a", "a"); });
  expect_refused([](Graph& g) { merge_nodes(g, "a", "nothing"); });
  expect_refused([](Graph& g) { merge_nodes(g, "nothing", "a"); });
}
