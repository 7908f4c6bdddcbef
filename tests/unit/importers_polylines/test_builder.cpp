// build_graph on small fixtures with known answers, one rule at a time.
#include <cmath>
#include <numbers>

#include "builder_fixture.hpp"
#include "routegraph/error.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;
using test::corridor_between;
using test::degree;
using test::expect_valid;
using test::keep_all;
using test::make_line;
using test::node_at;

TEST(BuildGraph, TwoLinesCrossingWithoutSharedVertexGetACrossingNode) {
  const auto [graph, report] = build_graph({make_line("a", {{-10, 0}, {10, 0}}), make_line("b", {{0, -10}, {0, 10}})}, {});
  EXPECT_EQ(graph.corridors.size(), 4u);
  EXPECT_EQ(graph.nodes.size(), 5u);
  const model::Node* crossing = node_at(graph, {0, 0});
  ASSERT_NE(crossing, nullptr);
  EXPECT_EQ(degree(graph, crossing->id), 4u);
  EXPECT_EQ(report.crossings, 1u);
  EXPECT_EQ(report.lines_in, 2u);
  EXPECT_EQ(report.lines_used, 2u);
  // First-seen order: line a's start, then the crossing, then its end.
  EXPECT_EQ(graph.nodes[0].id, "n1");
  EXPECT_EQ(graph.nodes[0].position, Vec2(-10, 0));
  EXPECT_EQ(graph.nodes[1].position, Vec2(0, 0));
  EXPECT_EQ(graph.corridors[0].id, "c1");
  expect_valid(graph);
}

TEST(BuildGraph, SharedVertexJoinsLines) {
  // b starts exactly on a's inner vertex, and c ends within 1e-10 m of it.
  const auto graph = build_graph({make_line("a", {{0, 0}, {10, 0}, {20, 0}}), make_line("b", {{10, 0}, {10, 10}}),
                                  make_line("c", {{10, -10}, {10, -1e-10}})}).graph;
  const model::Node* junction = node_at(graph, {10, 0});
  ASSERT_NE(junction, nullptr);
  EXPECT_EQ(degree(graph, junction->id), 4u);
  EXPECT_EQ(graph.corridors.size(), 4u);
  expect_valid(graph);
}

TEST(BuildGraph, SelfCrossingLineGetsANode) {
  const auto [graph, report] = build_graph({make_line("loop", {{0, 0}, {10, 0}, {10, 10}, {5, 10}, {5, -5}})}, {});
  const model::Node* crossing = node_at(graph, {5, 0});
  ASSERT_NE(crossing, nullptr);
  EXPECT_EQ(degree(graph, crossing->id), 4u);
  EXPECT_EQ(graph.corridors.size(), 6u);
  EXPECT_EQ(report.crossings, 1u);
  expect_valid(graph);
}

// Issue #16: a line running back and forth over itself (an OSM way whose refs bounce between
// its own nodes) is the same corridors as the line drawn once; its copies of one segment are
// noded once (this took 6 s and 1 GB at 4,000 refs when every pair of copies was noded).
TEST(BuildGraph, LineRunningBackAndForthOverItselfIsTheLineDrawnOnce) {
  SourceLine bouncing = make_line("bounce", {});
  const Vec2 stops[3] = {{0, 0}, {10, 0}, {10, 10}};  // an L, walked 0 1 2 1 0 1 2 1 ...
  for (int k = 0; k < 8000; ++k) bouncing.points.push_back(stops[(k % 4 == 3) ? 1 : k % 4]);
  const SourceLine crossing = make_line("cross", {{5, -5}, {5, 5}});
  const auto [graph, report] = build_graph({bouncing, crossing}, keep_all());
  const auto once = build_graph({make_line("once", {{0, 0}, {10, 0}, {10, 10}}), crossing}, keep_all()).graph;
  ASSERT_EQ(graph.nodes.size(), once.nodes.size());
  ASSERT_EQ(graph.corridors.size(), once.corridors.size());
  for (const auto& c : once.corridors) {
    const auto* from = &*std::find_if(once.nodes.begin(), once.nodes.end(), [&](const auto& n) { return n.id == c.from; });
    const auto* to = &*std::find_if(once.nodes.begin(), once.nodes.end(), [&](const auto& n) { return n.id == c.to; });
    EXPECT_NE(corridor_between(graph, from->position, to->position), nullptr) << c.id;
  }
  EXPECT_EQ(report.crossings, 1u);  // (5, 0), once for all 2,000 copies of the segment
  expect_valid(graph);
}

TEST(BuildGraph, TNearMissIsSnapped) {
  const auto [graph, report] = build_graph({make_line("bar", {{-10, 0}, {10, 0}}), make_line("stem", {{0, -10}, {0, -0.3}})}, {});
  EXPECT_EQ(report.snapped_ends, 1u);
  EXPECT_EQ(graph.corridors.size(), 3u);
  const model::Node* junction = node_at(graph, {0, 0});
  ASSERT_NE(junction, nullptr);
  EXPECT_EQ(degree(graph, junction->id), 3u);
  expect_valid(graph);
}

TEST(BuildGraph, NearMissBeyondToleranceStaysApart) {
  BuildOptions options = keep_all();
  options.snap_tolerance_m = 0.2;
  const auto [graph, report] = build_graph({make_line("bar", {{-10, 0}, {10, 0}}), make_line("stem", {{0, -10}, {0, -0.3}})}, options);
  EXPECT_EQ(report.snapped_ends, 0u);
  EXPECT_EQ(graph.corridors.size(), 2u);
}

TEST(BuildGraph, OvershootBecomesCrossingAndFragmentIsDropped) {
  const std::vector<SourceLine> lines = {make_line("bar", {{-10, 0}, {10, 0}}), make_line("stem", {{0, -10}, {0, 0.3}})};
  BuildOptions no_snap;
  no_snap.snap_tolerance_m = 0.2;  // below the overshoot: only the fragment rule removes it
  const auto [graph, report] = build_graph(lines, no_snap);
  EXPECT_EQ(report.crossings, 1u);
  EXPECT_EQ(report.snapped_ends, 0u);
  EXPECT_EQ(report.fragments_dropped, 1u);
  EXPECT_EQ(graph.corridors.size(), 3u);
  EXPECT_EQ(node_at(graph, {0, 0.3}), nullptr);
  ASSERT_NE(node_at(graph, {0, 0}), nullptr);
  EXPECT_EQ(degree(graph, node_at(graph, {0, 0})->id), 3u);
  expect_valid(graph);
  // With the default tolerance the overshooting end snaps back onto the crossing instead.
  const BuildResult snapped = build_graph(lines, {});
  EXPECT_EQ(snapped.report.snapped_ends, 1u);
  EXPECT_EQ(snapped.graph.corridors.size(), 3u);
  EXPECT_EQ(node_at(snapped.graph, {0, 0.3}), nullptr);
}

TEST(BuildGraph, FragmentLengthIsMeasuredOverTheWholeDeadEndBranch) {
  // A dead-end branch of two short corridors (a bend in the middle) of 1.2 m in total stays;
  // with min_fragment_m = 1.5 it goes as a whole.
  const std::vector<SourceLine> lines = {make_line("bar", {{-10, 0}, {10, 0}}),
                                         make_line("spur", {{0, 0}, {0, 0.6}, {0.6, 0.6}})};
  const BuildResult kept = build_graph(lines, {});
  EXPECT_EQ(kept.graph.corridors.size(), 4u);
  EXPECT_EQ(kept.report.fragments_dropped, 0u);
  BuildOptions options;
  options.min_fragment_m = 1.5;
  const auto [graph, report] = build_graph(lines, options);
  EXPECT_EQ(report.fragments_dropped, 2u);
  // The bar's middle node is straight now and dissolved: one corridor.
  EXPECT_EQ(graph.corridors.size(), 1u);
  ASSERT_EQ(report.dropped.size(), 1u);
  EXPECT_EQ(report.dropped[0].id, "spur");
}

TEST(BuildGraph, RightAngleIsABend) {
  const auto [graph, report] = build_graph({make_line("l", {{0, 0}, {10, 0}, {10, 10}})}, {});
  EXPECT_EQ(graph.corridors.size(), 2u);
  EXPECT_EQ(report.bends, 1u);
  EXPECT_NE(corridor_between(graph, {0, 0}, {10, 0}), nullptr);
  EXPECT_NE(corridor_between(graph, {10, 0}, {10, 10}), nullptr);
}

TEST(BuildGraph, ArcIsSplitIntoStraightCorridorsWithinTolerance) {
  // Quarter circle, radius 30 m, a vertex every degree: every turn is small (1 degree).
  SourceLine arc;
  arc.id = "arc";
  std::vector<Vec2> points;
  for (int k = 0; k <= 90; ++k) {
    const double a = k * std::numbers::pi / 180.0;
    arc.points.emplace_back(30.0 * std::cos(a), 30.0 * std::sin(a));
  }
  const auto [graph, report] = build_graph({arc}, {});
  EXPECT_GE(graph.corridors.size(), 3u);  // the chord of 90 degrees is 8.8 m off the arc
  EXPECT_LE(graph.corridors.size(), 8u);
  EXPECT_EQ(report.bends, graph.corridors.size() - 1);
  // Every corridor is straight, and every arc vertex is within 1 m of some corridor.
  for (const Vec2& p : arc.points) {
    double nearest = 1e9;
    for (const auto& c : graph.corridors) {
      const Vec2 a = graph.find_node(c.from)->position, b = graph.find_node(c.to)->position;
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      nearest = std::min(nearest, (a + t * (b - a) - p).norm());
    }
    EXPECT_LE(nearest, 1.0 + 1e-3);
  }
  // The nodes lie on the arc (they are arc vertices).
  for (const auto& node : graph.nodes) EXPECT_NEAR(node.position.norm(), 30.0, 1e-3);
  expect_valid(graph);
}

TEST(BuildGraph, GentlePolylineIsOneCorridor) {
  const auto [graph, report] = build_graph({make_line("g", {{0, 0}, {10, 0.3}, {20, -0.2}, {30, 0.1}, {40, 0}})}, {});
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_EQ(graph.nodes.size(), 2u);
  EXPECT_EQ(report.bends, 0u);
  EXPECT_TRUE(graph.corridors[0].geometry.empty());
}

TEST(BuildGraph, LinesContinuingEachOtherMergeUnlessTheyDiffer) {
  SourceLine a = make_line("a", {{0, 0}, {10, 0}});
  SourceLine b = make_line("b", {{10, 0}, {20, 0.2}});
  {
    const auto graph = build_graph({a, b}).graph;
    ASSERT_EQ(graph.corridors.size(), 1u);
    EXPECT_EQ(graph.corridors[0].provenance, (std::vector<std::string>{"a", "b"}));
  }
  b.width = 3.0;
  EXPECT_EQ(build_graph({a, b}).graph.corridors.size(), 2u);
  b.width.reset();
  b.oneway = true;
  EXPECT_EQ(build_graph({a, b}).graph.corridors.size(), 2u);
  b.oneway = false;
  b.level = "1";
  EXPECT_EQ(build_graph({a, b}).graph.corridors.size(), 2u);
}

TEST(BuildGraph, RingWithoutJunctionIsSplitAtCorners) {
  const auto graph = build_graph({make_line("square", {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}})}).graph;
  EXPECT_EQ(graph.corridors.size(), 4u);
  EXPECT_EQ(graph.nodes.size(), 4u);
  expect_valid(graph);
}

TEST(BuildGraph, DualCarriagewayCrossingIsConsolidated) {
  // Two roads of two carriageways each, 6 m apart: four crossing nodes around (3, 3).
  const std::vector<SourceLine> lines = {
      make_line("h1", {{-30, 0}, {36, 0}}), make_line("h2", {{-30, 6}, {36, 6}}),
      make_line("v1", {{0, -30}, {0, 36}}), make_line("v2", {{6, -30}, {6, 36}})};
  {
    const auto graph = build_graph(lines).graph;
    EXPECT_EQ(graph.nodes.size(), 12u);
    EXPECT_EQ(graph.corridors.size(), 12u);
  }
  BuildOptions options;
  options.consolidate_tolerance_m = 10.0;
  const auto [graph, report] = build_graph(lines, options);
  EXPECT_EQ(report.consolidated, 3u);
  const model::Node* centre = node_at(graph, {3, 3});
  ASSERT_NE(centre, nullptr);
  EXPECT_EQ(degree(graph, centre->id), 8u);
  EXPECT_EQ(graph.nodes.size(), 9u);
  EXPECT_EQ(graph.corridors.size(), 8u);
  expect_valid(graph);
}

TEST(BuildGraph, OnewayIsKeptInDrivingDirection) {
  SourceLine line = make_line("o", {{10, 0}, {0, 0}});
  line.oneway = true;
  const auto graph = build_graph({line}).graph;
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_TRUE(graph.corridors[0].oneway);
  EXPECT_EQ(graph.find_node(graph.corridors[0].from)->position, Vec2(10, 0));
  EXPECT_EQ(graph.find_node(graph.corridors[0].to)->position, Vec2(0, 0));
}

TEST(BuildGraph, DuplicateOppositeOnewaysBecomeTwoWay) {
  SourceLine there = make_line("there", {{0, 0}, {10, 0}});
  SourceLine back = make_line("back", {{10, 0}, {0, 0}});
  there.oneway = back.oneway = true;
  {
    const auto graph = build_graph({there, back}).graph;
    ASSERT_EQ(graph.corridors.size(), 1u);
    EXPECT_FALSE(graph.corridors[0].oneway);
    EXPECT_EQ(graph.corridors[0].provenance, (std::vector<std::string>{"there", "back"}));
  }
  SourceLine again = there;
  again.id = "again";
  const auto graph = build_graph({there, again}).graph;
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_TRUE(graph.corridors[0].oneway);
}

TEST(BuildGraph, DuplicatePathsBetweenTheSameNodesAreMerged) {
  // Two different lines between the same junctions that straighten to the same corridor.
  const auto graph = build_graph({make_line("a", {{0, 0}, {10, 0}}), make_line("b", {{0, 0}, {5, 0.4}, {10, 0}}),
                                  make_line("c", {{0, 0}, {-10, 0}}), make_line("d", {{10, 0}, {20, 0}})}).graph;
  ASSERT_NE(corridor_between(graph, {0, 0}, {10, 0}), nullptr);
  EXPECT_EQ(graph.corridors.size(), 3u);
  EXPECT_EQ(corridor_between(graph, {0, 0}, {10, 0})->provenance, (std::vector<std::string>{"a", "b"}));
  expect_valid(graph);
}

TEST(BuildGraph, ProvenanceOfOverlappingLinesIsMerged) {
  const auto graph = build_graph({make_line("osm:way/1", {{0, 0}, {10, 0}}), make_line("osm:way/2", {{0, 0}, {10, 0}})}).graph;
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_EQ(graph.corridors[0].provenance, (std::vector<std::string>{"osm:way/1", "osm:way/2"}));
}

TEST(BuildGraph, ShortIsolatedLineIsDroppedAsFragment) {
  const auto [graph, report] = build_graph({make_line("long", {{0, 0}, {10, 0}}), make_line("tiny", {{50, 50}, {50.5, 50}})}, keep_all());
  EXPECT_EQ(graph.corridors.size(), 1u);
  EXPECT_EQ(report.fragments_dropped, 1u);
  ASSERT_EQ(report.dropped.size(), 1u);
  EXPECT_EQ(report.dropped[0].id, "tiny");
  EXPECT_NE(report.dropped[0].reason.find("fragment"), std::string::npos);
  EXPECT_EQ(report.lines_used, 1u);
}

TEST(BuildGraph, DegenerateLinesAreDroppedWithReason) {
  const double nan = std::nan("");
  const auto [graph, report] = build_graph({make_line("one", {{0, 0}}), make_line("same", {{1, 1}, {1, 1}, {1, 1 + 1e-12}}),
                                  make_line("nan", {{0, 0}, {nan, 1}}), make_line("far", {{0, 0}, {2e7, 0}}),
                                  make_line("good", {{0, 0}, {10, 0}})});
  EXPECT_EQ(graph.corridors.size(), 1u);
  EXPECT_EQ(report.lines_in, 5u);
  EXPECT_EQ(report.lines_used, 1u);
  ASSERT_EQ(report.dropped.size(), 4u);
  EXPECT_EQ(report.dropped[0].id, "one");
  EXPECT_EQ(report.dropped[0].reason, "fewer than 2 distinct points");
  EXPECT_EQ(report.dropped[1].id, "same");
  EXPECT_EQ(report.dropped[1].reason, "fewer than 2 distinct points");
  EXPECT_EQ(report.dropped[2].id, "nan");
  EXPECT_EQ(report.dropped[2].reason, "not finite");
  EXPECT_EQ(report.dropped[3].id, "far");
}

TEST(BuildGraph, SmallerComponentIsDropped) {
  const auto [graph, report] = build_graph({make_line("a", {{-10, 0}, {10, 0}}), make_line("b", {{0, -10}, {0, 10}}),
                                  make_line("island", {{100, 100}, {120, 100}})},
                                 {});
  EXPECT_EQ(graph.corridors.size(), 4u);
  EXPECT_EQ(report.nodes_in_smaller_components, 2u);
  ASSERT_EQ(report.dropped.size(), 1u);
  EXPECT_EQ(report.dropped[0].id, "island");
  EXPECT_EQ(report.dropped[0].reason, "in a smaller connected component");
  EXPECT_EQ(report.lines_used, 2u);
  EXPECT_EQ(build_graph({make_line("a", {{-10, 0}, {10, 0}}), make_line("island", {{100, 100}, {120, 100}})}, keep_all()).graph
                .corridors.size(),
            2u);
}

TEST(BuildGraph, LevelIsKeptAndDifferentLevelsDoNotCross) {
  SourceLine upper = make_line("upper", {{-10, 0}, {10, 0}});
  SourceLine lower = make_line("lower", {{0, -10}, {0, 10}});
  upper.level = "2";
  lower.level = "1";
  const auto [graph, report] = build_graph({upper, lower}, keep_all());
  EXPECT_EQ(report.crossings, 0u);
  EXPECT_EQ(graph.corridors.size(), 2u);
  ASSERT_NE(node_at(graph, {-10, 0}), nullptr);
  EXPECT_EQ(node_at(graph, {-10, 0})->level, "2");
  EXPECT_EQ(node_at(graph, {0, -10})->level, "1");
  expect_valid(graph);
  // Same level: they cross.
  lower.level = "2";
  EXPECT_EQ(build_graph({upper, lower}).graph.corridors.size(), 4u);
}

TEST(BuildGraph, FloorsDrawnOnTopOfEachOtherShareNoVertexSnapOrCluster) {
  // Two floors with the same 40 x 20 m corridor loop, exactly on top of each other; a stem
  // from the top side on each floor (T junctions 2 m apart in plan), and on the upper floor a
  // spur ending 0.3 m from the lower floor's stem: nothing joins across levels.
  std::vector<SourceLine> lines;
  for (const char* level : {"0", "1"}) {
    SourceLine loop = make_line(std::string("loop-") + level, {{0, 0}, {40, 0}, {40, 20}, {0, 20}, {0, 0}});
    loop.level = level;
    lines.push_back(loop);
  }
  SourceLine stem0 = make_line("stem-0", {{20, 10}, {20, 20}});
  SourceLine stem1 = make_line("stem-1", {{22, 12}, {22, 20}});
  SourceLine spur = make_line("spur-1", {{10, 10}, {19.7, 10}});
  stem0.level = "0";
  stem1.level = spur.level = "1";
  lines.insert(lines.end(), {stem0, stem1, spur});
  BuildOptions options = keep_all();
  options.consolidate_tolerance_m = 5.0;
  const auto [graph, report] = build_graph(lines, options);
  EXPECT_EQ(report.snapped_ends, 0u);
  EXPECT_EQ(report.crossings, 2u) << "the two Ts, one per floor";
  EXPECT_EQ(report.consolidated, 0u);
  // Floor 0: 4 corners, the stem's T and end; floor 1: the same and the spur's two ends.
  EXPECT_EQ(graph.nodes.size(), 6u + 8u);
  std::size_t at_origin = 0;
  for (const auto& node : graph.nodes) {
    ASSERT_TRUE(node.level) << node.id;
    if (node.position.norm() < 1e-9) ++at_origin;
  }
  EXPECT_EQ(at_origin, 2u) << "one corner node per level at (0, 0)";
  for (const auto& c : graph.corridors)
    EXPECT_EQ(graph.find_node(c.from)->level, graph.find_node(c.to)->level) << c.id << " joins two levels";
  expect_valid(graph);
}

TEST(BuildGraph, ACurvedBridgeIsStraightenedLikeAnyLine) {
  // A bridge (layer 1) with a 5 cm wobble over a footway: straightening must not take the
  // bridge-over-footway overlap for a crossing it creates, so the wobble is removed and the
  // bridge stays one corridor between its two ends (no bend nodes).
  SourceLine footway = make_line("footway", {{0, -10}, {0, 10}});
  SourceLine bridge = make_line("bridge", {{-10, 0}, {-5, 0.05}, {0, 0}, {5, -0.05}, {10, 0}});
  bridge.layer = 1;
  const auto [graph, report] = build_graph({footway, bridge}, keep_all());
  EXPECT_EQ(report.crossings, 0u);
  EXPECT_EQ(graph.nodes.size(), 4u);
  EXPECT_EQ(graph.corridors.size(), 2u);
}

TEST(BuildGraph, LinesOnDifferentLayersCrossWithoutMeetingButJoinAtSharedVertices) {
  // A road bridge (layer 1) over a footway (layer 0): no crossing node, no snap; its ramps
  // (layer 0) share the bridge's end vertices and join it there.
  SourceLine footway = make_line("footway", {{0, -10}, {0, 10}});
  SourceLine bridge = make_line("bridge", {{-10, 0}, {10, 0}});
  bridge.layer = 1;
  SourceLine ramp = make_line("ramp", {{10, 0}, {20, 0.2}});
  const auto [graph, report] = build_graph({footway, bridge, ramp}, keep_all());
  EXPECT_EQ(report.crossings, 0u);
  EXPECT_EQ(node_at(graph, {0, 0}), nullptr);
  EXPECT_EQ(graph.corridors.size(), 3u);  // footway, bridge, ramp (joined at (10, 0))
  ASSERT_NE(node_at(graph, {10, 0}), nullptr);
  EXPECT_EQ(degree(graph, node_at(graph, {10, 0})->id), 2u);
  // A tunnel end 0.3 m from the bridge does not snap onto it either.
  SourceLine tunnel = make_line("tunnel", {{5, -10}, {5, -0.3}});
  tunnel.layer = -1;
  EXPECT_EQ(build_graph({footway, bridge, tunnel}, keep_all()).report.snapped_ends, 0u);
  // The same lines on one layer meet.
  bridge.layer = 0;
  EXPECT_EQ(build_graph({footway, bridge}).graph.corridors.size(), 4u);
}

TEST(BuildGraph, WidthsNamesAndDefaultWidth) {
  SourceLine wide = make_line("wide", {{0, 0}, {10, 0}});
  wide.width = 2.5;
  wide.name = "Main hall";
  SourceLine plain = make_line("plain", {{10, 0}, {10, 10}});
  {
    const auto graph = build_graph({wide, plain}).graph;
    EXPECT_EQ(corridor_between(graph, {0, 0}, {10, 0})->width, 2.5);
    EXPECT_EQ(corridor_between(graph, {0, 0}, {10, 0})->name, "Main hall");
    EXPECT_FALSE(corridor_between(graph, {10, 0}, {10, 10})->width.has_value());
    EXPECT_FALSE(corridor_between(graph, {10, 0}, {10, 10})->name.has_value());
  }
  BuildOptions options;
  options.default_width_m = 1.2;
  plain.width = -1.0;  // invalid: treated as absent
  const auto graph = build_graph({wide, plain}, options).graph;
  EXPECT_EQ(corridor_between(graph, {0, 0}, {10, 0})->width, 2.5);
  EXPECT_EQ(corridor_between(graph, {10, 0}, {10, 10})->width, 1.2);
}

TEST(BuildGraph, CoordinatesAreRoundedToMillimetres) {
  const auto graph = build_graph({make_line("a", {{0.00049, 0.1234567}, {10.0006, 0}})}).graph;
  ASSERT_EQ(graph.nodes.size(), 2u);
  EXPECT_EQ(graph.nodes[0].position, Vec2(0.0, 0.123));
  EXPECT_EQ(graph.nodes[1].position, Vec2(10.001, 0.0));
}

TEST(BuildGraph, OptionsOutOfRangeAreContractErrors) {
  const std::vector<SourceLine> lines = {make_line("a", {{0, 0}, {10, 0}})};
  auto with = [&](auto change) {
    BuildOptions options;
    change(options);
    return options;
  };
  EXPECT_THROW(build_graph(lines, with([](BuildOptions& o) { o.snap_tolerance_m = -1; })).graph, ContractError);
  EXPECT_THROW(build_graph(lines, with([](BuildOptions& o) { o.consolidate_tolerance_m = std::nan(""); })).graph, ContractError);
  EXPECT_THROW(build_graph(lines, with([](BuildOptions& o) { o.straighten_tolerance_m = -0.1; })).graph, ContractError);
  EXPECT_THROW(build_graph(lines, with([](BuildOptions& o) { o.min_fragment_m = INFINITY; })).graph, ContractError);
  EXPECT_THROW(build_graph(lines, with([](BuildOptions& o) { o.bend_threshold_deg = 0; })).graph, ContractError);
  EXPECT_THROW(build_graph(lines, with([](BuildOptions& o) { o.bend_threshold_deg = 180; })).graph, ContractError);
  EXPECT_THROW(build_graph(lines, with([](BuildOptions& o) { o.default_width_m = 0.0; })).graph, ContractError);
  EXPECT_NO_THROW(build_graph(lines, with([](BuildOptions& o) { o.snap_tolerance_m = o.min_fragment_m = 0; })).graph);
}

TEST(BuildGraph, NothingLeftIsAnInputError) {
  EXPECT_THROW(build_graph({}).graph, InputError);
  EXPECT_THROW(build_graph({make_line("one", {{0, 0}})}).graph, InputError);
  EXPECT_THROW(build_graph({make_line("tiny", {{0, 0}, {0.5, 0}})}).graph, InputError);
  try {
    build_graph({make_line("one", {{0, 0}})}).graph;
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "lines");
  }
}

}  // namespace
}  // namespace routegraph::importers
