// Big graphs: the checks must not recurse (stack) nor compare all pairs (time). No timing
// assertions; these just have to finish and be right.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "graphs.hpp"

using namespace testgraphs;
using routegraph::validation::Report;
using routegraph::validation::validate;

namespace {
std::size_t count_of(const Report& report, const std::string& check) {
  std::size_t n = 0;
  for (const Issue& i : report.issues) n += i.check_id == check;
  return n;
}
}  // namespace

TEST(LargeGraphs, GridOfHundredThousandNodesValidates) {
  constexpr int kSide = 317;  // 100489 nodes, about 200000 corridors
  Graph g;
  g.nodes.reserve(kSide * kSide);
  auto id = [](int x, int y) { return std::to_string(x) + "_" + std::to_string(y); };
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) g.nodes.push_back(node(id(x, y), 3.0 * x, 3.0 * y));
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      if (x + 1 < kSide) g.corridors.push_back(corridor("h" + id(x, y), id(x, y), id(x + 1, y)));
      if (y + 1 < kSide) g.corridors.push_back(corridor("v" + id(x, y), id(x, y), id(x, y + 1)));
    }
  const Report report = validate(g);
  EXPECT_EQ(report.errors, 0u);
  EXPECT_EQ(report.checks_run.size(), 24u);
  EXPECT_EQ(count_of(report, "internal.check_failed"), 0u);
  EXPECT_EQ(count_of(report, "geometry.crossing_without_node"), 0u);
  EXPECT_EQ(count_of(report, "topology.unreachable_node"), 0u);
  EXPECT_EQ(count_of(report, "topology.not_strongly_connected"), 0u);
  EXPECT_EQ(count_of(report, "node.coincident"), 0u);
  EXPECT_EQ(count_of(report, "ambiguity.summary"), 1u);
  // A grid all looks alike: >100000 confused junctions, in a few look-alike groups.
  std::size_t groups = 0, members = 0;
  for (const auto& issue : report.issues)
    if (issue.check_id == "ambiguity.indistinguishable") ++groups, members += issue.members.size();
  EXPECT_GT(members, 100000u);
  EXPECT_LT(groups, 1000u);
}

TEST(LargeGraphs, LongOneWayRingIsOneStrongComponent) {
  // Depth-first search along a ring of 300000 nodes: a recursive Tarjan would overflow.
  constexpr int kNodes = 300000;
  Graph g;
  for (int i = 0; i < kNodes; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kNodes;
    g.nodes.push_back(node("n" + std::to_string(i), 50000.0 * std::cos(a), 50000.0 * std::sin(a)));
  }
  for (int i = 0; i < kNodes; ++i) {
    Corridor c = corridor("c" + std::to_string(i), "n" + std::to_string(i), "n" + std::to_string((i + 1) % kNodes));
    c.oneway = true;
    g.corridors.push_back(c);
  }
  EXPECT_TRUE(issues(g, "topology.*").empty());
  g.corridors.back().oneway = false;  // still one component
  EXPECT_TRUE(issues(g, "topology.*").empty());
  g.corridors.erase(g.corridors.begin());  // a one-way path: (almost) every node its own component
  EXPECT_EQ(issues(g, "topology.not_strongly_connected").size(), kNodes - 2u);  // n0 and the last node still form one
}
