// build_graph on a line running back and forth along one straight line over *different*
// segments (refs 0 1 0 2 0 3 ... of one OSM way): the pieces it covers, in the directions it
// covers them, as if drawn once (issue #16; noding.cpp, walk_back_and_forth). And on
// different segments overlapping along one straight line that are not consecutive (of
// different lines, or of one line leaving the line between them): noded as one carrier
// (overlaps.cpp), the same as the lines split at every end point.
#include <algorithm>
#include <cmath>
#include <random>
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

/// Every corridor as text: its ends in millimetres (a two-way one's in ascending order), one-way,
/// width, name and provenance; sorted, so that graphs built from different lines compare.
std::vector<std::string> described(const model::Graph& graph) {
  std::vector<std::string> result;
  auto at = [&](const std::string& id) {
    const auto& p = std::find_if(graph.nodes.begin(), graph.nodes.end(), [&](const auto& n) { return n.id == id; })->position;
    return std::tuple(std::lround(p.x() * 1000.0), std::lround(p.y() * 1000.0));
  };
  for (const auto& c : graph.corridors) {
    auto a = at(c.from), b = at(c.to);
    if (!c.oneway && b < a) std::swap(a, b);
    std::string text = std::to_string(std::get<0>(a)) + "," + std::to_string(std::get<1>(a)) + " " + std::to_string(std::get<0>(b)) +
                       "," + std::to_string(std::get<1>(b)) + (c.oneway ? " one-way" : "") +
                       " width " + (c.width ? std::to_string(*c.width) : "-") + " name " + c.name.value_or("-") + " from";
    for (const auto& id : c.provenance) text += " " + id;
    result.push_back(std::move(text));
  }
  std::sort(result.begin(), result.end());
  return result;
}

SourceLine segment(const std::string& id, Vec2 a, Vec2 b) { return make_line(id, {a, b}); }

TEST(BuildGraphOverlaps, WaysFromOnePointAlongOneLineAreOneCorridor) {
  // 8,000 two-point lines from (0, 0) to (0, 1.1 k), their ends up to 1e-9 m off the line (as
  // projected OSM nodes are): each overlaps every shorter one. Before, 8,000 corridors out of
  // one node (2,000 lines: 31 s and 2 GB for the whole import); now one corridor, and a line
  // crossing at y = 2500.55 splits it into two that list the lines covering each.
  std::vector<SourceLine> lines;
  for (int k = 1; k <= 8000; ++k)
    lines.push_back(segment("w" + std::to_string(k), {0, 0}, {1e-10 * ((k * 7919) % 19 - 9), 1.1 * k}));
  const auto [graph, report] = build_graph(lines, keep_all());
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_EQ(graph.nodes.size(), 2u);
  EXPECT_NEAR(model::corridor_length(graph, graph.corridors[0]), 8800.0, 1e-6);
  EXPECT_EQ(graph.corridors[0].provenance.size(), 8000u);
  EXPECT_EQ(report.lines_used, 8000u);

  lines.push_back(segment("cross", {-5, 2500.55}, {5, 2500.55}));
  const auto crossed = build_graph(lines, keep_all()).graph;
  EXPECT_EQ(crossed.nodes.size(), 5u);
  ASSERT_EQ(crossed.corridors.size(), 4u);
  const auto* low = test::corridor_between(crossed, {0, 0}, {0, 2500.55});
  const auto* high = test::corridor_between(crossed, {0, 2500.55}, {0, 8800});
  ASSERT_TRUE(low && high);
  EXPECT_EQ(low->provenance.size(), 8000u);           // every line covers [0, 1.1]
  EXPECT_EQ(high->provenance.size(), 8000u - 2273u);  // w2274 (2501.4 m) and longer
  EXPECT_EQ(high->provenance.front(), "w2274");
  expect_valid(crossed);
}

TEST(BuildGraphOverlaps, ShiftedOneWayLinesAlongOneLineAreOneCorridor) {
  // 8,000 one-way lines from (1.1 k, 0) to (1.1 (k + 8000), 0): every pair overlaps (500 of
  // them as SVG lines took 18 s and 550 MB before). One one-way corridor, 17,598.9 m.
  std::vector<SourceLine> lines;
  for (int k = 0; k < 8000; ++k) {
    lines.push_back(segment("s" + std::to_string(k), {1.1 * k, 0}, {1.1 * (k + 8000), 0}));
    lines.back().oneway = true;
  }
  const auto graph = build_graph(lines, keep_all()).graph;
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_TRUE(graph.corridors[0].oneway);
  ASSERT_NE(test::node_at(graph, {0, 0}), nullptr);
  EXPECT_EQ(graph.corridors[0].from, test::node_at(graph, {0, 0})->id);
  EXPECT_NEAR(model::corridor_length(graph, graph.corridors[0]), 1.1 * 15999, 1e-6);
  EXPECT_EQ(graph.corridors[0].provenance.size(), 8000u);
  expect_valid(graph);
}

TEST(BuildGraphOverlaps, LineLeavingTheLineBetweenOverlapsIsNodedOnce) {
  // One line 0 1 X 0 2 X ... 0 2667 X along x (points 1.1 m apart, X at (0, 30)): 8,001
  // segments, of which 0 -> k overlap each other without being consecutive. Before, 500
  // repetitions took 28 s for the import. Now: the line's pieces [k, k + 1] once, each a
  // corridor (every point k is a junction with X - k), and the 2,668 corridors to X.
  const int n = 2667;
  std::vector<Vec2> points;
  for (int k = 1; k <= n; ++k) points.insert(points.end(), {{0, 0}, {1.1 * k, 0}, {0, 30}});
  points.push_back({0, 0});
  SourceLine line = make_line("detour", {});
  line.points = points;
  const auto [graph, report] = build_graph({line}, keep_all());
  EXPECT_EQ(graph.nodes.size(), std::size_t(n + 2));
  EXPECT_EQ(graph.corridors.size(), std::size_t(2 * n + 1));
  const model::Node* x = test::node_at(graph, {0, 30});
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(test::degree(graph, x->id), std::size_t(n + 1));
  double along = 0.0;
  std::size_t pieces = 0;
  for (const auto& c : graph.corridors)
    if (c.from != x->id && c.to != x->id) {
      along += model::corridor_length(graph, c);
      ++pieces;
      EXPECT_NEAR(model::corridor_length(graph, c), 1.1, 1e-9);
    }
  EXPECT_EQ(pieces, std::size_t(n));
  EXPECT_NEAR(along, 1.1 * n, 1e-6);
  EXPECT_EQ(report.crossings, 0u);
}

TEST(BuildGraphOverlaps, OverlapsCombineLikeTheLinesSplitAtEveryEnd) {
  // a: 0 -> 10 one-way, b: 14 -> 4 one-way (against a), c: 2 - 6 two-way, 3 m wide, named, and d
  // crossing at x = 8: the same corridors, directions, widths, names and provenance as the
  // lines cut at each other's ends (shared pieces, which the builder merges as one edge).
  auto one_way = [](SourceLine line) {
    line.oneway = true;
    return line;
  };
  SourceLine c = segment("c", {2, 0}, {6, 0});
  c.width = 3.0;
  c.name = "hall";
  const SourceLine d = segment("d", {8, -5}, {8, 5});
  const auto graph = build_graph({one_way(segment("a", {0, 0}, {10, 0})), one_way(segment("b", {14, 0}, {4, 0})), c, d},
                                 keep_all()).graph;
  std::vector<SourceLine> split{one_way(make_line("a", {{0, 0}, {2, 0}, {4, 0}, {6, 0}, {8, 0}, {10, 0}})),
                                one_way(make_line("b", {{14, 0}, {10, 0}, {8, 0}, {6, 0}, {4, 0}})),
                                make_line("c", {{2, 0}, {4, 0}, {6, 0}}), d};
  split[2].width = 3.0;
  split[2].name = "hall";
  const auto expected = build_graph(split, keep_all()).graph;
  EXPECT_EQ(described(graph), described(expected));
  EXPECT_EQ(described(graph).size(), 7u);  // [0,2] [2,4] [4,6] [6,8] [8,10] [10,14], d's two halves
  expect_valid(graph);
}

TEST(BuildGraphOverlaps, EndsSnapOntoTheOverlapOnce) {
  // a: 0 - 10 and b: 4 - 14 overlap on [4, 10]; c ends 0.3 m off it at x = 8.5 and snaps onto
  // it, splitting the shared piece for both lines (not one line's copy of it).
  const auto [graph, report] = build_graph({segment("a", {0, 0}, {10, 0}), segment("b", {4, 0}, {14, 0}), segment("c", {8.5, 3}, {8.5, 0.3})},
                                           keep_all());
  EXPECT_EQ(report.snapped_ends, 1u);
  // [0, 8.5], [8.5, 14] (the straight nodes at 4 and 10 dissolved) and c.
  ASSERT_EQ(graph.corridors.size(), 3u);
  ASSERT_NE(test::node_at(graph, {8.5, 0}), nullptr);
  EXPECT_EQ(test::degree(graph, test::node_at(graph, {8.5, 0})->id), 3u);
  for (const auto& [from, to, lines] : std::vector<std::tuple<Vec2, Vec2, std::vector<std::string>>>{
           {{0, 0}, {8.5, 0}, {"a", "b"}}, {{8.5, 0}, {14, 0}, {"a", "b"}}, {{8.5, 0}, {8.5, 3}, {"c"}}}) {
    const auto* corridor = test::corridor_between(graph, from, to);
    ASSERT_NE(corridor, nullptr) << from.x() << " " << to.x();
    EXPECT_EQ(corridor->provenance, lines);
  }
  expect_valid(graph);
}

TEST(BuildGraphOverlaps, RandomOverlapsMatchTheLinesSplitAtEveryEnd) {
  // Random axis-parallel lines on a small integer grid (many collinear overlaps, exact): the
  // same corridors as the lines cut at every end point of every segment lying inside one of
  // their segments, where the builder shares the pieces as edges.
  std::mt19937 random(16);
  for (int round = 0; round < 300; ++round) {
    std::vector<SourceLine> lines;
    const int count = 2 + int(random() % 8);
    for (int l = 0; l < count; ++l) {
      SourceLine line = make_line("l" + std::to_string(l), {{double(random() % 6), double(random() % 6)}});
      const int points = 1 + int(random() % 3);
      for (int k = 0; k < points; ++k) {
        Vec2 next = line.points.back();
        const double step = double(1 + random() % 5) * (random() % 2 ? 1.0 : -1.0);
        (random() % 2 ? next.x() : next.y()) += step;
        line.points.push_back(next);
      }
      line.oneway = random() % 3 == 0;
      if (random() % 3 == 0) line.width = double(1 + random() % 3);
      if (random() % 3 == 0) line.name = "n" + std::to_string(random() % 2);
      lines.push_back(std::move(line));
    }
    std::vector<Vec2> ends;
    for (const auto& line : lines) ends.insert(ends.end(), line.points.begin(), line.points.end());
    std::vector<SourceLine> split = lines;
    for (auto& line : split) {
      std::vector<Vec2> points{line.points.front()};
      for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
        const Vec2 a = line.points[k], b = line.points[k + 1];
        std::vector<std::pair<double, Vec2>> inside;
        for (const Vec2& p : ends) {
          const double t = model::project_param(p, a, b);
          if (t > 0.0 && t < 1.0 && (a + t * (b - a) - p).norm() == 0.0) inside.emplace_back(t, p);
        }
        std::sort(inside.begin(), inside.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        for (const auto& [t, p] : inside)
          if (!(p == points.back())) points.push_back(p);
        points.push_back(b);
      }
      line.points = points;
    }
    const auto graph = build_graph(lines, keep_all()).graph;
    const auto expected = build_graph(split, keep_all()).graph;
    ASSERT_EQ(described(graph), described(expected)) << "round " << round;
  }
}

TEST(BuildGraphOverlaps, NoisyOverlapsAlongAnyDirectionValidate) {
  // Lines along a few straight lines in random directions (ends up to 1e-9 m off them, as
  // projected coordinates are), overlapping and crossing each other, some one-way: the result
  // validates (no crossing without a node). Noded pairwise at midpoints (before), it did not.
  std::mt19937 random(1616);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int round = 0; round < 100; ++round) {
    std::vector<std::pair<Vec2, Vec2>> carriers;  // (point, direction)
    for (int c = 0; c < 3; ++c) {
      const double angle = unit(random) * 3.14159265358979;
      carriers.push_back({{unit(random) * 50, unit(random) * 50}, {std::cos(angle), std::sin(angle)}});
    }
    std::vector<SourceLine> lines;
    for (int l = 0; l < 20; ++l) {
      const auto& [origin, direction] = carriers[random() % carriers.size()];
      auto at = [&](double t) {
        return Vec2(origin + t * direction + Vec2((unit(random) - 0.5) * 2e-9, (unit(random) - 0.5) * 2e-9));
      };
      SourceLine line = make_line("l" + std::to_string(l), {at(unit(random) * 40 - 20), at(unit(random) * 40 - 20)});
      if (random() % 3 == 0) line.points.push_back(at(unit(random) * 40 - 20));  // back or on along the line
      line.oneway = random() % 4 == 0;
      lines.push_back(std::move(line));
    }
    const auto [graph, report] = build_graph(lines, keep_all());
    expect_valid(graph);
    if (::testing::Test::HasFailure()) FAIL() << "round " << round;
  }
}

}  // namespace
}  // namespace routegraph::importers
