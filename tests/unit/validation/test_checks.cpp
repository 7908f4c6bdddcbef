// Every built-in check catches the defect it names on a small graph; the clean graph stays
// silent (test_registry.cpp, CleanGraphIsSilent).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "graphs.hpp"

using namespace testgraphs;
using routegraph::validation::Options;
using routegraph::validation::Severity;
using testing::HasSubstr;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Corridor& corridor_named(Graph& g, const std::string& id) { return *g.find_corridor(id); }
}  // namespace

TEST(Checks, DanglingNode) {
  Graph g = clean_graph();
  g.corridors.push_back(corridor("ghost", "a", "nowhere"));
  const auto list = issues(g, "reference.dangling_node");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "ghost");
  EXPECT_EQ(list[0].severity, Severity::error);
  EXPECT_THAT(list[0].message, HasSubstr("'nowhere'"));
  // The other checks cope with the dangling corridor (no internal failure).
  EXPECT_FALSE(has_issue_on(issues(g, ""), "internal.check_failed", ""));
}

TEST(Checks, DuplicateIds) {
  Graph g = clean_graph();
  g.nodes.push_back(node("a", 50, 50));
  g.corridors.push_back(corridor("bc", "a", "e"));
  auto list = issues(g, "id.duplicate_node");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "a");
  EXPECT_THAT(list[0].message, HasSubstr("2 times"));
  list = issues(g, "id.duplicate_corridor");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "bc");
}

TEST(Checks, EmptyIds) {
  Graph g = clean_graph();
  g.nodes.push_back(node("", 50, 50));
  g.corridors.push_back(corridor("", "a", "c"));
  const auto list = issues(g, "id.empty");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_THAT(list[0].message, HasSubstr("node #7"));
  EXPECT_THAT(list[1].message, HasSubstr("corridor #7"));
}

TEST(Checks, CoordinateInvalid) {
  Graph g = clean_graph();
  g.nodes.push_back(node("nan", kNaN, 0));
  g.nodes.push_back(node("inf", 0, kInf));
  g.nodes.push_back(node("far", 2e7, 0));
  const auto list = issues(g, "node.coordinate_invalid");
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].element_id, "nan");
  EXPECT_EQ(list[1].element_id, "inf");
  EXPECT_EQ(list[2].element_id, "far");
  Options options;
  options.max_abs_coordinate_m = 3e7;
  EXPECT_EQ(issues(g, "node.coordinate_invalid", options).size(), 2u);
}

TEST(Checks, CoincidentNodes) {
  Graph g = clean_graph();
  g.nodes.push_back(node("c2", 16.03, 9.0));   // 3 cm from c
  g.nodes.push_back(node("c3", 16.0, 9.049));  // 4.9 cm from c, 5.7 cm from c2
  g.nodes.push_back(node("near_a", 0.0, -0.06));  // 6 cm: not coincident
  const auto list = issues(g, "node.coincident");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].element_id, "c");
  EXPECT_THAT(list[0].message, HasSubstr("'c2'"));
  EXPECT_EQ(list[1].element_id, "c");
  EXPECT_THAT(list[1].message, HasSubstr("'c3'"));
}

TEST(Checks, LengthInvalid) {
  Graph g = clean_graph();
  corridor_named(g, "ab").measured_length = 0.0;
  corridor_named(g, "bc").measured_length = -3.0;
  corridor_named(g, "cd").measured_length = kNaN;
  g.nodes.push_back(node("twin", 10, 0));  // same place as b: zero geometric length
  g.corridors.push_back(corridor("zero", "b", "twin"));
  const auto list = issues(g, "corridor.length_invalid");
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0].element_id, "ab");
  EXPECT_EQ(list[1].element_id, "bc");
  EXPECT_EQ(list[2].element_id, "cd");
  EXPECT_EQ(list[3].element_id, "zero");
  EXPECT_THAT(list[3].message, HasSubstr("geometric"));
}

TEST(Checks, LengthImplausible) {
  Graph g = clean_graph();
  g.nodes.push_back(node("close", 30.1, -4));
  g.nodes.push_back(node("remote", 6030, -4));
  g.corridors.push_back(corridor("short", "f", "close"));
  g.corridors.push_back(corridor("long", "f", "remote"));
  const auto list = issues(g, "corridor.length_implausible");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].element_id, "short");
  EXPECT_EQ(list[1].element_id, "long");
  EXPECT_EQ(list[1].severity, Severity::warning);
}

TEST(Checks, WidthInvalidAndImplausible) {
  Graph g = clean_graph();
  corridor_named(g, "ab").width = 0.0;
  corridor_named(g, "bc").width = kNaN;
  corridor_named(g, "cd").width = 0.2;
  corridor_named(g, "de").width = 80.0;
  auto list = issues(g, "corridor.width_invalid");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].element_id, "ab");
  EXPECT_EQ(list[1].element_id, "bc");
  list = issues(g, "corridor.width_implausible");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].element_id, "cd");
  EXPECT_EQ(list[1].element_id, "de");
}

TEST(Checks, GeometryEndpointMismatch) {
  Graph g = clean_graph();
  corridor_named(g, "ab").geometry = {{0, 0}, {5, 1}, {10.3, 0}};   // 0.3 m off: within tolerance
  corridor_named(g, "bc").geometry = {{10, 0}, {13, 5}, {17, 9}};   // ends 1 m from c
  corridor_named(g, "cd").geometry = {{16, 9}};                     // a single point
  const auto list = issues(g, "corridor.geometry_endpoint_mismatch");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].element_id, "bc");
  EXPECT_THAT(list[0].message, HasSubstr("'c'"));
  EXPECT_EQ(list[0].severity, Severity::error);
  EXPECT_EQ(list[1].element_id, "cd");
}

TEST(Checks, LengthMismatch) {
  Graph g = clean_graph();
  corridor_named(g, "ab").measured_length = 10.5;  // 5 %: fine
  corridor_named(g, "bc").measured_length = 14.0;  // geometric ~10.8: 30 %, 3.2 m
  corridor_named(g, "bf").measured_length = 21.0;  // geometric ~20.4: 3 %
  g.nodes.push_back(node("g", 30, -5));
  g.corridors.push_back(corridor("fg", "f", "g"));
  corridor_named(g, "fg").measured_length = 1.8;   // 80 % but only 0.8 m: fine
  const auto list = issues(g, "corridor.length_mismatch");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "bc");
}

TEST(Checks, SelfLoop) {
  Graph g = clean_graph();
  Corridor loop = corridor("loop", "f", "f");
  loop.geometry = {{30, -4}, {34, -4}, {34, 0}, {30, -4}};
  g.corridors.push_back(loop);
  const auto list = issues(g, "corridor.self_loop");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "loop");
}

TEST(Checks, DuplicateParallel) {
  Graph g = clean_graph();
  Corridor twin = corridor("ab2", "b", "a");  // reverse orientation, slightly bent: same length within 10 %
  twin.geometry = {{10, 0}, {5, 1.5}, {0, 0}};
  g.corridors.push_back(twin);
  Corridor detour = corridor("ab3", "a", "b");  // much longer: a different corridor
  detour.geometry = {{0, 0}, {5, -6}, {10, 0}};
  g.corridors.push_back(detour);
  const auto list = issues(g, "corridor.duplicate_parallel");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "ab2");
  EXPECT_THAT(list[0].message, HasSubstr("'ab'"));
}

// Corridors with both nodes are grouped by node indices, those with a missing node by ids;
// the reports come in corridor order either way.
TEST(Checks, DuplicateParallelAlsoBetweenMissingNodesInCorridorOrder) {
  Graph g = clean_graph();
  Corridor ghost1 = corridor("g1", "a", "ghost");
  ghost1.measured_length = 10.0;
  Corridor ghost2 = corridor("g2", "ghost", "a");
  ghost2.measured_length = 10.5;
  Corridor other = corridor("g3", "ag", "host");  // "a" + "ghost" spelt alike: another pair
  other.measured_length = 10.0;
  g.corridors.push_back(ghost1);
  g.corridors.push_back(corridor("ab2", "b", "a"));
  g.corridors.push_back(other);
  g.corridors.push_back(ghost2);
  const auto list = issues(g, "corridor.duplicate_parallel");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].element_id, "ab2");
  EXPECT_THAT(list[0].message, HasSubstr("like corridor 'ab'"));
  EXPECT_EQ(list[1].element_id, "g2");
  EXPECT_THAT(list[1].message, HasSubstr("joins 'a' and 'ghost' like corridor 'g1'"));
}

TEST(Checks, UnreachableNodes) {
  Graph g = clean_graph();
  g.nodes.push_back(node("x", 100, 100));  // isolated
  g.nodes.push_back(node("y", 200, 100));
  g.nodes.push_back(node("z", 210, 100));
  g.corridors.push_back(corridor("yz", "y", "z"));
  const auto list = issues(g, "topology.unreachable_node");
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0].element_id, "x");
  EXPECT_THAT(list[0].message, HasSubstr("6 nodes"));
  EXPECT_THAT(list[0].message, HasSubstr("has 1 node"));
  EXPECT_EQ(list[1].element_id, "y");
  EXPECT_THAT(list[1].message, HasSubstr("has 2 nodes"));
}

TEST(Checks, NotStronglyConnected) {
  Graph g = clean_graph();
  corridor_named(g, "bf").oneway = true;  // f: can enter, never leave
  g.nodes.push_back(node("x", 100, 100));  // isolated: its own component
  const auto list = issues(g, "topology.not_strongly_connected");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].element_id, "f");
  EXPECT_THAT(list[0].message, HasSubstr("5 nodes"));
  EXPECT_EQ(list[1].element_id, "x");
  // A one-way loop all the way round is fine.
  Graph loop = clean_graph();
  for (Corridor& c : loop.corridors) c.oneway = c.id != "bf";
  EXPECT_TRUE(issues(loop, "topology.not_strongly_connected").empty());
}

TEST(Checks, NotStronglyConnectedTruncatesLongLists) {
  Graph g = clean_graph();
  std::string previous = "f";
  for (int i = 0; i < 30; ++i) {  // a one-way chain out of f: 30 single-node components
    const std::string id = "t" + std::to_string(i);
    g.nodes.push_back(node(id, 31.0 + i, -4));
    Corridor c = corridor(previous + id, previous, id);
    c.oneway = true;
    g.corridors.push_back(c);
    previous = id;
  }
  // A two-way tail of 10 more nodes keeps the main component (16 nodes) the largest.
  for (int i = 0; i < 10; ++i) {
    const std::string id = "h" + std::to_string(i), from = i ? "h" + std::to_string(i - 1) : "f";
    g.nodes.push_back(node(id, 30, -5.0 - i));
    g.corridors.push_back(corridor(from + id, from, id));
  }
  // A two-way island of 12 nodes reached one way: one component listing 10 ids and "2 more".
  for (int i = 0; i < 12; ++i) {
    const std::string id = "i" + std::to_string(i);
    g.nodes.push_back(node(id, 40.0 + i, 20));
    if (i > 0) g.corridors.push_back(corridor("i" + std::to_string(i - 1) + id, "i" + std::to_string(i - 1), id));
  }
  Corridor entry = corridor("entry", "c", "i0");
  entry.oneway = true;
  g.corridors.push_back(entry);
  const auto list = issues(g, "topology.not_strongly_connected");
  EXPECT_EQ(list.size(), 31u);
  ASSERT_TRUE(has_issue_on(list, "topology.not_strongly_connected", "i0"));
  for (const auto& issue : list)
    if (issue.element_id == "i0") EXPECT_THAT(issue.message, HasSubstr("and 2 more"));
}

TEST(Checks, GeoOrigin) {
  Graph g = clean_graph();
  EXPECT_TRUE(issues(g, "geo.*").empty());
  g.origin = routegraph::model::GeoOrigin{30.39, -97.73, 0};
  EXPECT_TRUE(issues(g, "geo.*").empty());
  g.origin->lat = 91;
  auto list = issues(g, "geo.*");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].check_id, "geo.origin_invalid");
  g.origin->lat = 0;
  g.origin->lon = kNaN;
  EXPECT_EQ(issues(g, "geo.origin_invalid").size(), 1u);
}

TEST(Checks, CrossingWithoutNode) {
  Graph g = clean_graph();
  // Two chords of the loop, d-b and a-c, cross inside it where there is no node.
  g.corridors.push_back(corridor("db", "d", "b"));
  g.corridors.push_back(corridor("ac", "a", "c"));
  const auto list = issues(g, "geometry.crossing_without_node");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "db,ac");
  EXPECT_THAT(list[0].message, HasSubstr("cross at ("));
}

TEST(Checks, CrossingOnDifferentLevelsIsABridge) {
  Graph g = clean_graph();
  for (Node& n : g.nodes) n.level = "0";
  g.nodes.push_back(node("n", 5, 10, "1"));
  g.nodes.push_back(node("s", 5, -10, "1"));
  g.corridors.push_back(corridor("bridge", "n", "s"));  // over a-b
  EXPECT_TRUE(issues(g, "geometry.crossing_without_node").empty());
  g.find_node("s")->level = "0";  // a ramp down to level 0 does meet level-0 corridors
  EXPECT_EQ(issues(g, "geometry.crossing_without_node").size(), 1u);
}

TEST(Checks, TJunctionWithoutNodeIsACrossing) {
  Graph g = clean_graph();
  g.nodes.push_back(node("stem", 5, -6));
  Corridor stem = corridor("stem", "stem", "a");
  stem.geometry = {{5, -6}, {5, 0}, {0, 0}};  // runs up to the middle of a-b, then along it
  g.corridors.push_back(stem);
  const auto list = issues(g, "geometry.crossing_without_node");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "ab,stem");
}

TEST(Checks, CoincidentNodesOnOneSpotAreReportedBoundedly) {
  // An importer that lost coordinates puts everything at (0, 0): at most 10 partners per node.
  Graph g;
  constexpr std::size_t kNodes = 5000;
  for (std::size_t i = 0; i < kNodes; ++i) g.nodes.push_back(node("n" + std::to_string(i), 0, 0));
  const auto list = issues(g, "node.coincident");
  EXPECT_EQ(list.size(), (kNodes - 10) * 10 + 45);
  EXPECT_EQ(list.front().element_id, "n0");
  EXPECT_THAT(list.front().message, HasSubstr("'n1'"));
}
