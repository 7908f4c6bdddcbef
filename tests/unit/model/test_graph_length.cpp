// total_length and NodeLookup: corridor lengths over a graph without a linear look-up per corridor.
#include <gtest/gtest.h>

#include "routegraph/error.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/model/node_lookup.hpp"

using namespace routegraph::model;

TEST(TotalLength, SumsStraightBentAndMeasuredCorridors) {
  Graph g;
  g.nodes = {{"a", {}, {0, 0}, {}}, {"b", {}, {10, 0}, {}}, {"c", {}, {10, 5}, {}}};
  Corridor ab{"ab", "a", "b"};
  Corridor bc{"bc", "b", "c"};
  bc.geometry = {{10, 0}, {12, 0}, {12, 5}, {10, 5}};  // 9 m
  Corridor ca{"ca", "c", "a"};
  ca.measured_length = 14.0;  // overrides the 11.18 m straight line
  g.corridors = {ab, bc, ca};
  double by_corridor = 0.0;
  for (const Corridor& c : g.corridors) by_corridor += corridor_length(g, c);
  EXPECT_DOUBLE_EQ(total_length(g), 33.0);
  EXPECT_DOUBLE_EQ(total_length(g), by_corridor);
  EXPECT_DOUBLE_EQ(total_length(Graph{}), 0.0);
}

TEST(TotalLength, MissingNodeIsAContractErrorNamingIt) {
  Graph g;
  g.nodes = {{"a", {}, {0, 0}, {}}};
  g.corridors = {{"ax", "a", "x"}};
  try {
    (void)total_length(g);
    FAIL() << "no error";
  } catch (const routegraph::ContractError& e) {
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
  }
}

// NodeLookup: the same polylines, lengths and errors as the linear Graph overloads.
TEST(NodeLookup, AgreesWithTheLinearLookUpIncludingDuplicatesAndErrors) {
  Graph g;
  // "b" twice: both look-ups take the first, as Graph::find_node does
  g.nodes = {{"a", {}, {0, 0}, {}}, {"b", {}, {10, 0}, {}}, {"c", {}, {10, 5}, {}}, {"b", {}, {99, 99}, {}}};
  Corridor ab{"ab", "a", "b"};
  Corridor bc{"bc", "b", "c"};
  bc.geometry = {{10, 0}, {12, 0}, {12, 5}, {10, 5}};
  Corridor ca{"ca", "c", "a"};
  ca.measured_length = 14.0;
  g.corridors = {ab, bc, ca};
  const NodeLookup nodes(g);
  EXPECT_EQ(nodes.find("b"), &g.nodes[1]);
  EXPECT_EQ(nodes.find("zz"), nullptr);
  for (const Corridor& c : g.corridors) {
    EXPECT_EQ(corridor_polyline(nodes, c), corridor_polyline(g, c)) << c.id;
    EXPECT_EQ(corridor_length(nodes, c), corridor_length(g, c)) << c.id;  // bit for bit
  }
  for (const Corridor& broken : {Corridor{"xa", "x", "a"}, Corridor{"ay", "a", "y"}}) {
    std::string linear, indexed;
    try {
      (void)corridor_length(g, broken);
    } catch (const routegraph::ContractError& e) {
      linear = e.what();
    }
    try {
      (void)corridor_length(nodes, broken);
    } catch (const routegraph::ContractError& e) {
      indexed = e.what();
    }
    EXPECT_FALSE(linear.empty());
    EXPECT_EQ(indexed, linear);
    EXPECT_THROW((void)corridor_polyline(nodes, broken), routegraph::ContractError);
  }
}
