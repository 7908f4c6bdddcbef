// build_graph's clean-up runs the stage functions' passes on one working graph
// (detail::StagedGraph), without converting to model::Graph and back around every pass. These
// tests run each stage both ways on the same straight corridors (build_graph's, from random
// lines with levels, layers, names, one-ways and widths) and compare the graphs after every
// stage: node ids, positions, levels; corridor ends, directions, widths, names, provenance and
// geometry.
#include <gtest/gtest.h>

#include <set>
#include <unordered_set>

#include "builder_fixture.hpp"
#include "internal.hpp"
#include "routegraph/importers/polylines/stages.hpp"

namespace routegraph::importers {
namespace {

using detail::CleanLine;
using detail::StagedGraph;
using detail::StringTable;
using detail::WorkGraph;

// Random lines with levels, layers and names on some of them, cleaned as build_graph does it
// (the random lines have no non-finite points; repeated points are merged).
std::vector<CleanLine> clean_lines(unsigned seed, int count, StringTable& strings) {
  const std::vector<SourceLine> lines = test::random_lines(seed, count);
  std::vector<CleanLine> clean;
  for (std::uint32_t i = 0; i < lines.size(); ++i) {
    CleanLine line;
    line.input = i;
    for (const model::Vec2& p : lines[i].points)
      if (line.points.empty() || (p - line.points.back()).norm() > 1e-9) line.points.push_back(p);
    line.width = lines[i].width;
    line.oneway = lines[i].oneway;
    if (i % 7 == 3) line.level = strings.intern(std::string(i % 2 ? "1" : "0"));
    if (i % 5 == 1) line.name = strings.intern("street " + std::to_string(i % 3));
    if (i % 11 == 4) line.layer = 1;
    clean.push_back(std::move(line));
  }
  return clean;
}

// build_graph's straight corridors as the model::Graph it gave the stage functions before it
// kept a StagedGraph: nodes of alive corridors in first-seen order "n1", ...; corridors stored
// in a direction they may be driven in, their shape as geometry, their clean lines as
// provenance; with the hints that say each corridor's level and layer and the corners.
struct ModelRoute {
  model::Graph graph;
  std::unordered_set<std::string> corners;
  StageHints hints;
};

void model_route(const WorkGraph& work, const std::vector<CleanLine>& lines, const StringTable& strings, ModelRoute& route) {
  std::vector<char> used(work.nodes.size(), 0);
  for (const auto& c : work.corridors)
    if (c.alive) used[c.from] = used[c.to] = 1;
  std::vector<std::uint32_t> order;
  for (std::uint32_t n = 0; n < work.nodes.size(); ++n)
    if (used[n]) order.push_back(n);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return work.nodes[a].rank < work.nodes[b].rank; });
  std::vector<std::string> id(work.nodes.size());
  for (std::uint32_t n : order) {
    model::Node node;
    node.id = id[n] = "n" + std::to_string(route.graph.nodes.size() + 1);
    node.position = work.nodes[n].position;
    if (work.nodes[n].level) node.level = strings.text(work.nodes[n].level);
    if (work.nodes[n].bend) route.corners.insert(node.id);
    route.graph.nodes.push_back(node);
  }
  for (const auto& c : work.corridors) {
    if (!c.alive) continue;
    model::Corridor out;
    out.id = "c" + std::to_string(route.graph.corridors.size() + 1);
    const bool reverse = !c.attributes.forward;
    out.from = id[reverse ? c.to : c.from];
    out.to = id[reverse ? c.from : c.to];
    out.oneway = !(c.attributes.forward && c.attributes.backward);
    out.width = c.attributes.width;
    if (c.attributes.name) out.name = strings.text(c.attributes.name);
    for (std::uint32_t l : c.lines) out.provenance.push_back(std::to_string(l));
    if (!c.shape.empty()) out.geometry = detail::polyline_of(work, c, reverse);
    route.graph.corridors.push_back(out);
  }
  route.hints.plane = [&lines, &strings](const model::Corridor& corridor) {
    std::uint32_t first_level = 0xffffffffu, last = 0;
    for (const std::string& text : corridor.provenance) {
      const auto l = static_cast<std::uint32_t>(std::stoul(text));
      if (lines[l].level && l < first_level) first_level = l;
      last = std::max(last, l);
    }
    StageHints::Plane plane;
    if (first_level != 0xffffffffu) plane.level = strings.text(lines[first_level].level);
    plane.layer = lines[last].layer;
    return plane;
  };
  route.hints.corner = [&route](const model::Node& node) { return route.corners.count(node.id) > 0; };
}

// The two graphs agree in everything the stages keep (corridor ids aside: build_graph
// renumbers them).
void expect_same(const StagedGraph& staged, const StringTable& strings, const model::Graph& graph) {
  const WorkGraph& work = staged.work();
  ASSERT_EQ(work.nodes.size(), graph.nodes.size());
  for (std::size_t n = 0; n < graph.nodes.size(); ++n) {
    const model::Node& node = graph.nodes[n];
    EXPECT_EQ("n" + std::to_string(staged.node_ids()[n]), node.id);
    EXPECT_EQ(work.nodes[n].position, node.position) << node.id;
    EXPECT_EQ(work.nodes[n].level ? std::optional(strings.text(work.nodes[n].level)) : std::nullopt, node.level) << node.id;
  }
  ASSERT_EQ(work.corridors.size(), graph.corridors.size());
  for (std::size_t i = 0; i < graph.corridors.size(); ++i) {
    const model::Corridor& c = graph.corridors[i];
    const detail::WorkCorridor& w = work.corridors[i];
    EXPECT_EQ(graph.nodes[w.from].id, c.from) << c.id;
    EXPECT_EQ(graph.nodes[w.to].id, c.to) << c.id;
    EXPECT_TRUE(w.attributes.forward) << c.id;
    EXPECT_EQ(!w.attributes.backward, c.oneway) << c.id;
    EXPECT_EQ(w.attributes.width, c.width) << c.id;
    EXPECT_EQ(w.attributes.name ? std::optional(strings.text(w.attributes.name)) : std::nullopt, c.name) << c.id;
    std::set<std::uint32_t> provenance;
    for (const std::string& text : c.provenance) provenance.insert(static_cast<std::uint32_t>(std::stoul(text)));
    EXPECT_EQ(std::vector<std::uint32_t>(provenance.begin(), provenance.end()), staged.provenance()[i]) << c.id;
    const std::vector<model::Vec2> inner = c.geometry.size() > 2 ? std::vector<model::Vec2>(c.geometry.begin() + 1, c.geometry.end() - 1)
                                                                  : std::vector<model::Vec2>{};
    EXPECT_EQ(inner, w.shape) << c.id;
  }
}

// Every stage of the clean-up both ways, compared after each; returns how many stages changed
// the graph (so that a test sees that the stages did something).
std::size_t compare_routes(unsigned seed, const BuildOptions& options, bool node_crossings) {
  StringTable strings;
  const std::vector<CleanLine> lines = clean_lines(seed, 200, strings);
  const detail::Noded noded = detail::node_lines(lines, options.snap_tolerance_m);
  std::size_t bends = 0;
  bool crossings_left = false;
  WorkGraph work = detail::build_corridors(lines, noded, options, bends, crossings_left);
  ModelRoute route;
  model_route(work, lines, strings, route);
  StagedGraph staged(std::move(work), lines);
  detail::CleanupCounts counts;
  std::size_t changed = 0;
  for (const detail::PassStage& stage : detail::cleanup_pass_stages(options, node_crossings, &counts)) {
    SCOPED_TRACE(stage.name);
    const std::size_t corridors_before = route.graph.corridors.size();
    stage.run(staged);
    route.graph = detail::run_on_model(route.graph, route.hints, stage);
    changed += route.graph.corridors.size() != corridors_before;
    expect_same(staged, strings, route.graph);
    if (testing::Test::HasFailure()) break;
  }
  return changed;
}

TEST(StagedGraph, EveryStageGivesWhatTheStageFunctionsGive) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GE(compare_routes(seed, {}, false), 2u);
  }
}

TEST(StagedGraph, ConsolidationAndNodeCrossingsAgree) {
  // Consolidation merges and moves junctions and makes nodes where corridors then cross: their
  // ids are the lowest free ones, as the stage functions choose them. node_crossings runs
  // after it (build_graph adds it when a snapped end left corridors crossing).
  for (unsigned seed = 21; seed <= 24; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    BuildOptions options;
    options.consolidate_tolerance_m = 3.0;
    options.keep_largest_component = false;
    EXPECT_GE(compare_routes(seed, options, true), 2u);
    options.snap_tolerance_m = 0.0;
    options.min_fragment_m = 4.0;
    options.straighten_tolerance_m = 3.0;
    EXPECT_GE(compare_routes(seed, options, true), 2u);
  }
}

}  // namespace
}  // namespace routegraph::importers
