// build_graph on a line running back and forth along one straight line over *different*
// segments (refs 0 1 0 2 0 3 ... of one OSM way): the pieces it covers, in the directions it
// covers them, as if drawn once (issue #16; noding.cpp, walk_back_and_forth).
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "builder_fixture.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;
using test::expect_valid;
using test::keep_all;
using test::make_line;

/// Corridors as (from, to, one-way) with positions in millimetres; a two-way corridor's ends
/// in ascending order, so that graphs built from different lines compare.
std::vector<std::tuple<long, long, long, long, bool>> corridors_of(const model::Graph& graph) {
  std::vector<std::tuple<long, long, long, long, bool>> result;
  auto mm = [](double v) { return std::lround(v * 1000.0); };
  for (const auto& c : graph.corridors) {
    const auto& from = std::find_if(graph.nodes.begin(), graph.nodes.end(), [&](const auto& n) { return n.id == c.from; })->position;
    const auto& to = std::find_if(graph.nodes.begin(), graph.nodes.end(), [&](const auto& n) { return n.id == c.to; })->position;
    auto a = std::tuple(mm(from.x()), mm(from.y())), b = std::tuple(mm(to.x()), mm(to.y()));
    if (!c.oneway && b < a) std::swap(a, b);
    result.emplace_back(std::get<0>(a), std::get<1>(a), std::get<0>(b), std::get<1>(b), c.oneway);
  }
  std::sort(result.begin(), result.end());
  return result;
}

SourceLine line_through(const std::string& id, const std::vector<double>& xs, bool oneway = false) {
  SourceLine line = make_line(id, {});
  for (double x : xs) line.points.push_back({x, 0.0});
  line.oneway = oneway;
  return line;
}

TEST(BuildGraphOverlaps, FanAlongOneLineIsTheLineDrawnOnce) {
  // 0 1 0 2 0 3 ... 0 4000 (metres along x): 8,000 different segments, each overlapping all
  // shorter ones. Noded pairwise that was 32 million meetings; now it is one corridor.
  std::vector<double> xs{0.0};
  for (int k = 1; k <= 4000; ++k) xs.insert(xs.end(), {double(k), 0.0});
  const SourceLine cross = make_line("cross", {{2500.5, -5}, {2500.5, 5}});
  const auto [graph, report] = build_graph({line_through("fan", xs), cross}, keep_all());
  const auto once = build_graph({line_through("once", {0.0, 4000.0}), cross}, keep_all()).graph;
  EXPECT_EQ(corridors_of(graph), corridors_of(once));
  EXPECT_EQ(graph.nodes.size(), 5u);  // the line's ends, the crossing, the cross's ends
  EXPECT_EQ(report.crossings, 1u);
  expect_valid(graph);
}

TEST(BuildGraphOverlaps, OneWayLineKeepsTheDirectionsItWalks) {
  // One-way 0 -> 3 -> 1 -> 4: [0, 1] and [3, 4] are walked forward only, [1, 3] both ways.
  const auto graph = build_graph({line_through("zigzag", {0, 3, 1, 4}, true)}, keep_all()).graph;
  const auto expected = build_graph({line_through("a", {0, 1}, true), line_through("b", {1, 3}),
                                     line_through("c", {3, 4}, true)}, keep_all()).graph;
  EXPECT_EQ(corridors_of(graph), corridors_of(expected));
  // Walked against its way outside [start, end]: 2 -> 0 -> 4 -> 3 makes [0, 2] and [3, 4] two-way.
  const auto out_and_back = build_graph({line_through("out-and-back", {2, 0, 4, 3}, true)}, keep_all()).graph;
  const auto both = build_graph({line_through("a", {0, 2}), line_through("b", {2, 3}, true), line_through("c", {3, 4})},
                                keep_all()).graph;
  EXPECT_EQ(corridors_of(out_and_back), corridors_of(both));
  expect_valid(graph);
}

TEST(BuildGraphOverlaps, OneWayFanIsTwoWayOutsideItsEnds) {
  // One-way 0 1 0 2 ... 0 400 0 5, ending at 5: the fan walks every piece out and back, and
  // [0, 5] once more, so all of [0, 400] is two-way.
  std::vector<double> xs{0.0};
  for (int k = 1; k <= 400; ++k) xs.insert(xs.end(), {double(k), 0.0});
  xs.push_back(5.0);
  const auto graph = build_graph({line_through("fan", xs, true)}, keep_all()).graph;
  const auto expected = build_graph({line_through("a", {0, 5}), line_through("b", {5, 400})}, keep_all()).graph;
  EXPECT_EQ(corridors_of(graph), corridors_of(expected));
}

TEST(BuildGraphOverlaps, RunsEndAtBendsAndTheRestIsUnchanged) {
  // Back and forth along x, then up, then back and forth along y: two runs, joined at (10, 0).
  SourceLine line = make_line("two-runs", {{0, 0}, {10, 0}, {4, 0}, {10, 0}, {10, 8}, {10, 2}, {10, 9}});
  const auto graph = build_graph({line}, keep_all()).graph;
  const auto expected = build_graph({make_line("once", {{0, 0}, {10, 0}, {10, 9}})}, keep_all()).graph;
  EXPECT_EQ(corridors_of(graph), corridors_of(expected));
  expect_valid(graph);
}

}  // namespace
}  // namespace routegraph::importers
