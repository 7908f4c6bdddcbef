// build_graph on random and large synthetic inputs: whatever comes in, the result validates
// without errors and without crossings that lack a node.
#include <random>

#include "builder_fixture.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;

void expect_well_formed(const model::Graph& graph, const BuildReport& report, std::size_t lines_in) {
  test::expect_valid(graph);
  EXPECT_EQ(report.lines_in, lines_in);
  EXPECT_EQ(report.lines_used + report.dropped.size(), lines_in);
  for (const auto& c : graph.corridors) EXPECT_FALSE(c.provenance.empty()) << c.id;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) EXPECT_EQ(graph.nodes[i].id, "n" + std::to_string(i + 1));
  for (const auto& node : graph.nodes) EXPECT_GT(test::degree(graph, node.id), 0u) << node.id;
}

TEST(BuildGraphRandom, TwoHundredRandomLinesValidate) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto lines = test::random_lines(seed, 200);
    const auto [graph, report] = build_graph(lines, {});
    expect_well_formed(graph, report, lines.size());
    EXPECT_GT(report.crossings, 100u);  // 200 random lines in 100 m x 100 m cross a lot
  }
}

TEST(BuildGraphRandom, RandomLinesWithConsolidationAndWithoutSnapping) {
  for (unsigned seed = 11; seed <= 14; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto lines = test::random_lines(seed, 200);
    BuildOptions options;
    options.consolidate_tolerance_m = 2.0;
    options.keep_largest_component = false;
    const BuildResult consolidated = build_graph(lines, options);
    expect_well_formed(consolidated.graph, consolidated.report, lines.size());
    EXPECT_GT(consolidated.report.consolidated, 0u);
    options.snap_tolerance_m = 0.0;
    options.min_fragment_m = 0.0;
    options.straighten_tolerance_m = 3.0;
    const BuildResult unsnapped = build_graph(lines, options);
    expect_well_formed(unsnapped.graph, unsnapped.report, lines.size());
  }
}

// A jittered street grid of `side` x `side` lines with `points` vertices each, every line
// reaching 10 m beyond the last crossing.
std::vector<SourceLine> grid_lines(int side, int points) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::vector<SourceLine> lines;
  const double spacing = 20.0, length = spacing * side;
  for (int axis = 0; axis < 2; ++axis)
    for (int i = 0; i < side; ++i) {
      SourceLine line;
      line.id = (axis ? "v" : "h") + std::to_string(i);
      for (int k = 0; k < points; ++k) {
        const double along = -10.0 + (length + 20.0) * k / (points - 1), across = spacing * i + jitter(random);
        line.points.push_back(axis ? Vec2(across, along) : Vec2(along, across));
      }
      lines.push_back(std::move(line));
    }
  return lines;
}

TEST(BuildGraphRandom, JitteredGridIsStraightenedBetweenCrossings) {
  const int side = 30;
  const auto lines = grid_lines(side, 200);
  const auto [graph, report] = build_graph(lines, {});
  expect_well_formed(graph, report, lines.size());
  // Every interior crossing of the grid is a node of degree 4; the jitter is straightened away.
  EXPECT_EQ(report.crossings, std::size_t(side * side));
  std::size_t degree4 = 0;
  for (const auto& node : graph.nodes) degree4 += test::degree(graph, node.id) == 4;
  EXPECT_EQ(degree4, std::size_t(side * side));
  EXPECT_EQ(graph.nodes.size(), std::size_t(side * side + 4 * side));
  EXPECT_EQ(graph.corridors.size(), std::size_t(2 * side * (side + 1)));
}

// 1e6 points; run with --gtest_also_run_disabled_tests to see how long it takes.
TEST(BuildGraphRandom, DISABLED_MillionPoints) {
  const auto lines = grid_lines(500, 1000);
  const auto [graph, report] = build_graph(lines, {});
  EXPECT_GT(graph.corridors.size(), 200000u);
}

}  // namespace
}  // namespace routegraph::importers
