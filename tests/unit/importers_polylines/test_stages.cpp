// The stage functions on model::Graph (stages.hpp), one stage at a time on small graphs with
// known answers, and the clean-up pipeline on a build_graph result (on real OSM data:
// tests/unit/importers_osm/test_osm_stages.cpp).
#include <initializer_list>
#include <tuple>

#include "builder_fixture.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/polylines/stages.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;
using test::degree;
using test::make_line;

struct N {
  const char* id;
  double x, y;
};
struct C {
  const char* id;
  const char* from;
  const char* to;
};

model::Graph make_graph(std::initializer_list<N> nodes, std::initializer_list<C> corridors) {
  model::Graph graph;
  graph.name = "fixture";
  for (const N& n : nodes) graph.nodes.push_back({n.id, std::nullopt, Vec2(n.x, n.y), std::nullopt});
  for (const C& c : corridors) {
    model::Corridor corridor;
    corridor.id = c.id;
    corridor.from = c.from;
    corridor.to = c.to;
    corridor.provenance = {std::string("src:") + c.id};
    graph.corridors.push_back(corridor);
  }
  return graph;
}

const model::Corridor* corridor(const model::Graph& graph, const std::string& id) { return graph.find_corridor(id); }

TEST(Stages, KeepLargestComponentKeepsIdsAndDropsTheRest) {
  const model::Graph input = make_graph({{"a", 0, 0}, {"b", 10, 0}, {"c", 20, 0}, {"d", 50, 0}, {"e", 60, 0}, {"lonely", 90, 0}},
                                        {{"ab", "a", "b"}, {"bc", "b", "c"}, {"de", "d", "e"}});
  const model::Graph out = keep_largest_component(input);
  ASSERT_EQ(out.nodes.size(), 3u);
  EXPECT_EQ(out.nodes[0].id, "a");
  EXPECT_EQ(out.nodes[2].id, "c");
  ASSERT_EQ(out.corridors.size(), 2u);
  EXPECT_EQ(out.corridors[0].id, "ab");
  EXPECT_EQ(out.corridors[1].provenance, std::vector<std::string>{"src:bc"});
  EXPECT_EQ(out.name, "fixture");
  EXPECT_EQ(input.nodes.size(), 6u);  // the input is not changed
}

TEST(Stages, DropFragmentsDropsShortDeadEndBranchesOnly) {
  // A 60 m corridor a-b-c-d with a 0.5 m stub at b and a 5 m dead end at the junction c.
  const model::Graph input =
      make_graph({{"a", 0, 0}, {"b", 20, 0}, {"c", 40, 0}, {"d", 60, 0}, {"stub", 20, 0.5}, {"far", 40, 5}},
                 {{"ab", "a", "b"}, {"bc", "b", "c"}, {"cd", "c", "d"}, {"bs", "b", "stub"}, {"cf", "c", "far"}});
  const model::Graph out = drop_fragments(input, {1.0});
  EXPECT_EQ(out.corridors.size(), 4u);
  EXPECT_EQ(corridor(out, "bs"), nullptr);
  EXPECT_EQ(out.find_node("stub"), nullptr);  // left without corridors: removed
  EXPECT_NE(corridor(out, "cf"), nullptr);
  EXPECT_EQ(drop_fragments(input, {0.0}).corridors.size(), 5u);  // 0: off
  const model::Graph longer = drop_fragments(input, {6.0});      // the 5 m dead end too
  EXPECT_EQ(longer.corridors.size(), 3u);
  EXPECT_EQ(corridor(longer, "cf"), nullptr);
  // A tree has no loop to keep: with a long enough minimum every branch goes, round by round.
  EXPECT_TRUE(drop_fragments(input, {41.0}).corridors.empty());
}

TEST(Stages, StraightenDissolvesStraightNodesAndKeepsCorners) {
  // a -> b -> c straight (1 degree), c -> d a right angle.
  model::Graph input = make_graph({{"a", 0, 0}, {"b", 10, 0}, {"c", 20, 0.17}, {"d", 20, 10}},
                                  {{"ab", "a", "b"}, {"bc", "b", "c"}, {"cd", "c", "d"}});
  input.corridors[0].width = input.corridors[1].width = input.corridors[2].width = 2.0;
  const model::Graph out = straighten(input, {20.0, 1.0, false});
  ASSERT_EQ(out.corridors.size(), 2u);
  EXPECT_EQ(out.find_node("b"), nullptr);
  const model::Corridor* merged = corridor(out, "ab");
  ASSERT_NE(merged, nullptr);
  EXPECT_EQ(merged->from, "a");
  EXPECT_EQ(merged->to, "c");
  EXPECT_TRUE(merged->geometry.empty());
  EXPECT_EQ(merged->provenance, (std::vector<std::string>{"src:ab", "src:bc"}));
  EXPECT_EQ(merged->width, 2.0);
  // keep_geometry: the polyline through the dissolved node.
  const model::Graph bent = straighten(input, {20.0, 1.0, true});
  ASSERT_EQ(corridor(bent, "ab")->geometry.size(), 3u);
  EXPECT_EQ(corridor(bent, "ab")->geometry[1], Vec2(10, 0));
  // A tolerance below b's distance from the chord a-c keeps b.
  EXPECT_EQ(straighten(input, {20.0, 0.01, false}).corridors.size(), 3u);
  // Different widths: not one corridor.
  input.corridors[1].width = 3.0;
  EXPECT_EQ(straighten(input).corridors.size(), 3u);
}

TEST(Stages, StraightenNeverDissolvesIntoAVerticalLink) {
  model::Graph input = make_graph({{"a", 0, 0}, {"b", 10, 0}, {"c", 20, 0}}, {{"ab", "a", "b"}, {"bc", "b", "c"}});
  input.corridors[1].vertical = model::VerticalLink{model::VerticalKind::lift, "L1"};
  const model::Graph out = straighten(input);
  ASSERT_EQ(out.corridors.size(), 2u);
  ASSERT_TRUE(out.corridors[1].vertical);
  EXPECT_EQ(out.corridors[1].vertical->shaft, "L1");
}

TEST(Stages, NodeCrossingsSplitsBothCorridorsAtANewNode) {
  const model::Graph input = make_graph({{"n1", -10, 0}, {"n2", 10, 0}, {"n3", 0, -10}, {"n4", 0, 10}},
                                        {{"h", "n1", "n2"}, {"v", "n3", "n4"}});
  const model::Graph out = node_crossings(input);
  ASSERT_EQ(out.nodes.size(), 5u);
  EXPECT_EQ(out.nodes[4].id, "n5");  // the lowest free "n<k>"
  EXPECT_EQ(out.nodes[4].position, Vec2(0, 0));
  ASSERT_EQ(out.corridors.size(), 4u);
  for (const char* id : {"h", "h-2", "v", "v-2"}) EXPECT_NE(corridor(out, id), nullptr) << id;
  EXPECT_EQ(degree(out, "n5"), 4u);
  EXPECT_EQ(corridor(out, "h-2")->provenance, std::vector<std::string>{"src:h"});
  // Different levels: a bridge, no node.
  model::Graph bridge = input;
  bridge.nodes[0].level = bridge.nodes[1].level = "0";
  bridge.nodes[2].level = bridge.nodes[3].level = "1";
  EXPECT_EQ(node_crossings(bridge).nodes.size(), 4u);
}

TEST(Stages, ConsolidateJunctionsJoinsCloseJunctionsAtTheirCentroid) {
  // Two T-junctions 2 m apart on one street.
  const model::Graph input =
      make_graph({{"w", -20, 0}, {"j1", 0, 0}, {"j2", 2, 0}, {"e", 20, 0}, {"s", 0, -20}, {"n", 2, 20}},
                 {{"wj1", "w", "j1"}, {"j1j2", "j1", "j2"}, {"j2e", "j2", "e"}, {"j1s", "j1", "s"}, {"j2n", "j2", "n"}});
  const model::Graph out = consolidate_junctions(input, {3.0});
  ASSERT_EQ(out.nodes.size(), 5u);
  ASSERT_NE(out.find_node("j1"), nullptr);
  EXPECT_EQ(out.find_node("j2"), nullptr);
  EXPECT_EQ(out.find_node("j1")->position, Vec2(1, 0));
  EXPECT_EQ(corridor(out, "j1j2"), nullptr);
  EXPECT_EQ(degree(out, "j1"), 4u);
  EXPECT_EQ(consolidate_junctions(input, {1.0}).nodes.size(), 6u);
}

TEST(Stages, MergeDuplicateCorridorsUnitesDirectionsWidthsAndProvenance) {
  model::Graph input = make_graph({{"a", 0, 0}, {"b", 10, 0}}, {{"ab", "a", "b"}, {"ba", "b", "a"}});
  input.corridors[0].oneway = input.corridors[1].oneway = true;
  input.corridors[0].width = 1.0;
  input.corridors[1].width = 2.5;
  const model::Graph out = merge_duplicate_corridors(input);
  ASSERT_EQ(out.corridors.size(), 1u);
  EXPECT_FALSE(out.corridors[0].oneway);
  EXPECT_EQ(out.corridors[0].width, 2.5);
  EXPECT_EQ(out.corridors[0].provenance, (std::vector<std::string>{"src:ab", "src:ba"}));
}

TEST(Stages, AOneWayCorridorKeepsItsDrivingDirection) {
  model::Graph input = make_graph({{"a", 0, 0}, {"b", 10, 0}, {"c", 20, 0}}, {{"ba", "b", "a"}, {"cb", "c", "b"}});
  input.corridors[0].oneway = input.corridors[1].oneway = true;  // c -> b -> a
  const model::Graph out = straighten(input);
  ASSERT_EQ(out.corridors.size(), 1u);
  EXPECT_TRUE(out.corridors[0].oneway);
  EXPECT_EQ(out.corridors[0].from, "c");
  EXPECT_EQ(out.corridors[0].to, "a");
}

TEST(Stages, HintsKeepABridgeApartAndACornerStanding) {
  // A bridge ab (layer 1) over the road cd: no crossing node with the hint, one without.
  const model::Graph crossing = make_graph({{"a", 0, 0}, {"b", 10, 0}, {"c", 5, -5}, {"d", 5, 5}}, {{"ab", "a", "b"}, {"cd", "c", "d"}});
  StageHints bridge;
  bridge.plane = [](const model::Corridor& c) { return StageHints::Plane{std::nullopt, c.id == "ab" ? 1 : 0}; };
  EXPECT_EQ(node_crossings(crossing, bridge).nodes.size(), 4u);
  EXPECT_EQ(node_crossings(crossing).nodes.size(), 5u);
  // A straight node stays if it is a corner; on different layers two corridors never merge.
  const model::Graph line = make_graph({{"a", 0, 0}, {"b", 10, 0}, {"c", 20, 0}}, {{"ab", "a", "b"}, {"bc", "b", "c"}});
  StageHints corner;
  corner.corner = [](const model::Node& n) { return n.id == "b"; };
  EXPECT_EQ(straighten(line, {}, corner).corridors.size(), 2u);
  EXPECT_EQ(straighten(line, {}, bridge).corridors.size(), 2u);
  EXPECT_EQ(straighten(line).corridors.size(), 1u);
}

TEST(Stages, SnapToGridMergesNodesOnOneGridPoint) {
  const model::Graph input = make_graph({{"a", 0, 0}, {"b", 10.0002, 0}, {"b2", 10.0004, 0.0001}, {"c", 20, 0}},
                                        {{"ab", "a", "b"}, {"b2c", "b2", "c"}});
  const model::Graph out = snap_to_grid(input);
  ASSERT_EQ(out.nodes.size(), 3u);
  EXPECT_EQ(out.nodes[1].id, "b");
  EXPECT_EQ(out.nodes[1].position, Vec2(10.0, 0.0));
  EXPECT_EQ(corridor(out, "b2c")->from, "b");
  EXPECT_EQ(snap_to_grid(input, {1.0}).nodes[1].position, Vec2(10.0, 0.0));
  EXPECT_THROW(snap_to_grid(input, {0.0}), ContractError);
}

TEST(Stages, BadOptionsAndDanglingReferencesAreContractErrors) {
  const model::Graph input = make_graph({{"a", 0, 0}, {"b", 10, 0}}, {{"ab", "a", "b"}});
  EXPECT_THROW(drop_fragments(input, {-1.0}), ContractError);
  EXPECT_THROW(consolidate_junctions(input, {std::nan("")}), ContractError);
  EXPECT_THROW(straighten(input, {180.0, 1.0, false}), ContractError);
  model::Graph dangling = input;
  dangling.corridors[0].to = "nowhere";
  EXPECT_THROW(keep_largest_component(dangling), ContractError);
}

TEST(Stages, RunPipelineRecordsEveryStage) {
  const model::Graph input = make_graph({{"a", 0, 0}, {"b", 10, 0}, {"c", 50, 0}, {"d", 60, 0}, {"e", 70, 0}},
                                        {{"ab", "a", "b"}, {"cd", "c", "d"}, {"de", "d", "e"}});
  BuildOptions options;
  const auto [out, records] = run_pipeline(input, cleanup_pipeline(options));
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[0].name, "snap_to_grid");  // consolidate_junctions only with a tolerance
  EXPECT_EQ(records[3].name, "keep_largest_component");
  EXPECT_EQ(records[1].corridors_after, 2u);  // c-d-e straightened into one
  EXPECT_EQ(records[3].nodes_after, 2u);      // a tie of two nodes each: the first component wins
  EXPECT_EQ(out.corridors.size(), 1u);
  EXPECT_EQ(out.corridors[0].id, "ab");
  options.keep_largest_component = false;
  EXPECT_EQ(cleanup_pipeline(options).size(), 3u);
  EXPECT_EQ(run_pipeline(input, {}).graph.corridors.size(), 3u);
  options.consolidate_tolerance_m = 2.0;
  EXPECT_EQ(cleanup_pipeline(options).front().name, "consolidate_junctions");
}

// build_graph's result is clean: its own clean-up stages change nothing in it.
TEST(Stages, CleanupPipelineLeavesABuildGraphResultUnchanged) {
  BuildOptions options;
  options.consolidate_tolerance_m = 3.0;
  const model::Graph built = build_graph({make_line("a", {{0, 0}, {30, 0}, {30, 20}}), make_line("b", {{10, -10}, {10, 10}}),
                                          make_line("c", {{29.6, 5}, {40, 5}}), make_line("d", {{100, 0}, {110, 0}})},
                                         options).graph;
  const model::Graph again = run_pipeline(built, cleanup_pipeline(options)).graph;
  ASSERT_EQ(again.nodes.size(), built.nodes.size());
  ASSERT_EQ(again.corridors.size(), built.corridors.size());
  for (std::size_t i = 0; i < built.nodes.size(); ++i) {
    EXPECT_EQ(again.nodes[i].id, built.nodes[i].id);
    EXPECT_EQ(again.nodes[i].position, built.nodes[i].position);
  }
  for (std::size_t i = 0; i < built.corridors.size(); ++i) {
    const auto key = [](const model::Corridor& c) { return std::tie(c.id, c.from, c.to, c.oneway, c.width, c.provenance); };
    EXPECT_EQ(key(again.corridors[i]), key(built.corridors[i]));
  }
}

}  // namespace
}  // namespace routegraph::importers
