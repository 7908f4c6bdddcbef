// Scoring a grown graph: wrong and missed closures, returns, cycle rank, trace reading.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "routegraph/error.hpp"
#include "routegraph/integration/score.hpp"

namespace routegraph::testing {
namespace {

using integration::TraceRow;
using model::Vec2;

model::Graph triangle() {
  model::Graph g;
  for (const char* id : {"a", "b", "c"}) g.nodes.push_back({id, std::nullopt, {0, 0}, std::nullopt});
  g.corridors.push_back({"ab", "a", "b", false, std::nullopt, 10.0, {}, std::nullopt, {}});
  g.corridors.push_back({"bc", "b", "c", false, std::nullopt, 10.0, {}, std::nullopt, {}});
  g.corridors.push_back({"ca", "c", "a", false, std::nullopt, 10.0, {}, std::nullopt, {}});
  return g;
}

// Rows at `node` (or between places, node empty) with the true position of each.
void at(std::vector<TraceRow>& rows, std::vector<Vec2>& truth, const std::string& node, Vec2 p) {
  rows.push_back({static_cast<double>(rows.size()), node, node, "", 0.0});
  truth.push_back(p);
}

TEST(Score, CountsWrongAndMissedClosuresAndReturns) {
  std::vector<TraceRow> rows;
  std::vector<Vec2> truth;
  // a at (0,0); 10 m to b at (10,0); 10 m to c at (10,10) — but c's second visit is truly at
  // (10,20): c merges two real places. Then back at (0,0) as "a" again (a closed return).
  at(rows, truth, "a", {0, 0});
  for (int i = 1; i < 10; ++i) at(rows, truth, "", {static_cast<double>(i), 0});
  at(rows, truth, "b", {10, 0});
  for (int i = 1; i < 10; ++i) at(rows, truth, "", {10, static_cast<double>(i)});
  at(rows, truth, "c", {10, 10});
  for (int i = 1; i < 10; ++i) at(rows, truth, "", {10, 10.0 + i});
  at(rows, truth, "c", {10, 20});
  for (int i = 1; i < 20; ++i) at(rows, truth, "", {10.0 - i * 0.5, 20.0 - i});
  at(rows, truth, "a", {0.5, 0.5});
  const auto s = integration::score(triangle(), rows, truth);
  EXPECT_EQ(s.places, 3u);
  EXPECT_EQ(s.cycle_rank, 1);
  EXPECT_EQ(s.wrong_closures, 1u);  // c
  EXPECT_EQ(s.missed_closures, 0u);
  EXPECT_EQ(s.real_returns, 1u);    // the second a
  EXPECT_EQ(s.closed_returns, 1u);
  EXPECT_EQ(s.traversals, 3u);      // a-b, b-c, c-a (c-c is no corridor)
  EXPECT_NEAR(s.length_error_median_m, 0.0, 1e-9);
}

TEST(Score, MissedClosureIsTwoPlacesAtOneRealPlace) {
  std::vector<TraceRow> rows;
  std::vector<Vec2> truth;
  at(rows, truth, "a", {0, 0});
  at(rows, truth, "", {5, 0});
  at(rows, truth, "b", {10, 0});
  at(rows, truth, "", {5, 0});
  at(rows, truth, "c", {1, 1});
  const auto s = integration::score(triangle(), rows, truth);
  EXPECT_EQ(s.missed_closures, 1u);
  EXPECT_EQ(s.wrong_closures, 0u);
}

TEST(Score, ReadsTracesAndRefusesOtherHeaders) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto good = dir / "rg-integration-trace.csv", bad = dir / "rg-integration-bad.csv";
  std::ofstream(good) << "t,node,corridor_from,corridor_to,offset\n0,p1,p1,,0\n0.5,,p1,p2,0.4\n";
  std::ofstream(bad) << "t,x,y\n0,1,2\n";
  const auto rows = integration::read_trace(good);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].node, "p1");
  EXPECT_EQ(rows[1].to, "p2");
  EXPECT_DOUBLE_EQ(rows[1].offset, 0.4);
  EXPECT_THROW(integration::read_trace(bad), InputError);
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace routegraph::testing
