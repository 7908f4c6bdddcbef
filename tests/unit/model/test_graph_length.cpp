// total_length: the sum of corridor_length over a graph, without a linear look-up per corridor.
#include <gtest/gtest.h>

#include "routegraph/error.hpp"
#include "routegraph/model/graph.hpp"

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
