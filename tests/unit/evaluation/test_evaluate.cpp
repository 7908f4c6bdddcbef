// Evaluation metrics on synthetic traces with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "routegraph/error.hpp"
#include "routegraph/evaluation/evaluate.hpp"

namespace routegraph::evaluation {
namespace {

// An L: a (0,0) -> b (50,0) -> c (50,40), corridors 2 m wide, two-way.
model::Graph l_graph() {
  model::Graph g;
  g.nodes = {{"a", {}, {0.0, 0.0}, {}}, {"b", {}, {50.0, 0.0}, {}}, {"c", {}, {50.0, 40.0}, {}}};
  model::Corridor ab;
  ab.id = "ab", ab.from = "a", ab.to = "b", ab.width = 2.0;
  model::Corridor bc;
  bc.id = "bc", bc.from = "b", bc.to = "c", bc.width = 2.0;
  g.corridors = {ab, bc};
  return g;
}

// The truth drives a -> b -> c at 1 m/s, one pose per second, t from 100 s.
struct Fixture {
  model::Graph graph = l_graph();
  model::Topology topology{graph};
  model::DirectedIndex ab = *topology.find_corridor("ab");
  model::DirectedIndex ba = *topology.find_corridor("ab~");
  model::DirectedIndex bc = *topology.find_corridor("bc");
  drives::Drive truth;
  Fixture() {
    for (int s = 0; s <= 90; ++s) {
      const bool first_leg = s <= 50;
      const double x = first_leg ? s : 50.0, y = first_leg ? 0.0 : s - 50.0;
      truth.samples.push_back({100.0 + s, x, y, first_leg ? 0.0 : std::numbers::pi / 2, 1.0, 1.0});
    }
    truth.source = "l-truth";
  }
  // A trace with one row per truth sample; `estimate_of(s)` gives the row's estimate.
  template <typename F>
  localization::Trace trace(F estimate_of) const {
    localization::Trace t;
    for (std::size_t s = 0; s < truth.samples.size(); ++s) {
      localization::TraceRow row{s, truth.samples[s].t, static_cast<double>(s), estimate_of(s), false};
      row.localized = row.estimate && row.estimate->confidence >= 0.5;
      t.rows.push_back(row);
    }
    t.samples = truth.samples.size();
    return t;
  }
  localization::Estimate on(model::DirectedIndex c, double offset) const {
    localization::Estimate e;
    e.corridor = c;
    e.offset = offset;
    e.position = topology.point_at(c, offset);
    e.confidence = 0.9;
    return e;
  }
  localization::Estimate truthful(std::size_t s) const { return s <= 50 ? on(ab, s) : on(bc, s - 50.0); }
};

TEST(Evaluate, PerfectTraceIsRightFromTheStartWithZeroError) {
  const Fixture f;
  const auto trace = f.trace([&](std::size_t s) { return std::optional(f.truthful(s)); });
  const Evaluation e = evaluate(f.topology, trace, f.truth);
  ASSERT_EQ(e.rows.size(), 91u);
  EXPECT_EQ(e.unscored_rows, 0u);
  ASSERT_TRUE(e.converged);
  EXPECT_EQ(*e.converged, 0u);
  EXPECT_DOUBLE_EQ(e.time_to_converge_s, 0.0);
  EXPECT_DOUBLE_EQ(e.distance_to_converge_m, 0.0);
  EXPECT_DOUBLE_EQ(e.share_right_after, 1.0);
  EXPECT_DOUBLE_EQ(e.share_right, 1.0);
  EXPECT_DOUBLE_EQ(e.share_confident_wrong, 0.0);
  EXPECT_EQ(e.along.count, 91u);
  EXPECT_NEAR(e.along.max, 0.0, 1e-9);
  EXPECT_NEAR(e.across.max, 0.0, 1e-9);
  EXPECT_EQ(e.rows[10].truth_corridor, f.ab);
  EXPECT_EQ(e.rows[70].truth_corridor, f.bc);
}

TEST(Evaluate, TraceWrongForTheFirstHalfConvergesAtTheMiddle) {
  const Fixture f;
  // First 45 rows: confident on the reverse corridor, 30 m away from the truth.
  const auto trace = f.trace([&](std::size_t s) {
    if (s < 45) return std::optional(f.on(f.ba, s < 20 ? 20.0 - s + 10.0 : 0.0));
    return std::optional(f.truthful(s));
  });
  const Evaluation e = evaluate(f.topology, trace, f.truth);
  ASSERT_TRUE(e.converged);
  EXPECT_EQ(*e.converged, 45u);
  EXPECT_DOUBLE_EQ(e.time_to_converge_s, 45.0);
  EXPECT_NEAR(e.distance_to_converge_m, 45.0, 1e-9);
  EXPECT_DOUBLE_EQ(e.share_right_after, 1.0);
  EXPECT_NEAR(e.share_right, 46.0 / 91.0, 1e-12);
  EXPECT_NEAR(e.share_confident_wrong, 45.0 / 91.0, 1e-12);
  EXPECT_EQ(e.along.count, 46u);  // only rows from convergence on
}

TEST(Evaluate, ConstantAlongOffsetGivesAlongTwoAcrossZero) {
  const Fixture f;
  // Two metres ahead on the first corridor; the rows of the second are left without estimate.
  const auto trace = f.trace([&](std::size_t s) {
    return s <= 45 ? std::optional(f.on(f.ab, s + 2.0)) : std::optional<localization::Estimate>();
  });
  const Evaluation e = evaluate(f.topology, trace, f.truth);
  ASSERT_TRUE(e.converged);
  EXPECT_EQ(*e.converged, 0u);
  EXPECT_EQ(e.along.count, 46u);
  EXPECT_NEAR(e.along.median, 2.0, 1e-9);
  EXPECT_NEAR(e.along.p95, 2.0, 1e-9);
  EXPECT_NEAR(e.along.max, 2.0, 1e-9);
  EXPECT_NEAR(e.across.max, 0.0, 1e-9);
  EXPECT_GT(e.rows[3].along, 0.0);  // signed: ahead of the truth
  EXPECT_NEAR(e.share_right_after, 46.0 / 91.0, 1e-12);
}

TEST(Evaluate, LowConfidenceIsNotRightAndNotConfidentWrong) {
  const Fixture f;
  const auto trace = f.trace([&](std::size_t s) {
    auto e = f.truthful(s);
    e.confidence = 0.2;
    return std::optional(e);
  });
  const Evaluation e = evaluate(f.topology, trace, f.truth);
  EXPECT_FALSE(e.converged);
  EXPECT_TRUE(std::isnan(e.time_to_converge_s));
  EXPECT_DOUBLE_EQ(e.share_right, 0.0);
  EXPECT_DOUBLE_EQ(e.share_confident_wrong, 0.0);
  EXPECT_EQ(e.along.count, 0u);
}

TEST(Evaluate, TruthInterpolatedByTime) {
  const Fixture f;
  const TruthPose p = truth_at(f.truth, 110.25);
  EXPECT_NEAR(p.x, 10.25, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_THROW(truth_at(f.truth, 99.0), ContractError);
}

TEST(Evaluate, TruthNotOverlappingTheDriveInTimeIsAClearError) {
  Fixture f;
  const auto trace = f.trace([&](std::size_t s) { return std::optional(f.truthful(s)); });
  for (auto& s : f.truth.samples) s.t += 1000.0;
  try {
    evaluate(f.topology, trace, f.truth);
    FAIL() << "expected a ContractError";
  } catch (const ContractError& e) {
    EXPECT_NE(std::string(e.what()).find("does not overlap the drive in time"), std::string::npos) << e.what();
  }
  // Rounded timestamps (all equal) cannot be paired by time.
  for (auto& s : f.truth.samples) s.t = 5.0;
  EXPECT_THROW(evaluate(f.topology, trace, f.truth), ContractError);
}

TEST(Evaluate, PartialOverlapScoresOnlyTheCoveredRows) {
  Fixture f;
  const auto trace = f.trace([&](std::size_t s) { return std::optional(f.truthful(s)); });
  f.truth.samples.erase(f.truth.samples.begin(), f.truth.samples.begin() + 10);  // from t = 110
  const Evaluation e = evaluate(f.topology, trace, f.truth);
  EXPECT_EQ(e.unscored_rows, 10u);
  EXPECT_EQ(e.rows.size(), 81u);
}

TEST(Evaluate, PerSampleTruth) {
  const Fixture f;
  const auto trace = f.trace([&](std::size_t s) { return std::optional(f.truthful(s)); });
  const auto poses = truth_poses(f.truth);
  const Evaluation e = evaluate(f.topology, trace, std::span<const TruthPose>(poses));
  EXPECT_DOUBLE_EQ(e.share_right, 1.0);
  const std::vector<TruthPose> short_truth(poses.begin(), poses.begin() + 5);
  EXPECT_THROW(evaluate(f.topology, trace, std::span<const TruthPose>(short_truth)), ContractError);
}

TEST(Evaluate, TruthCorridorFollowsTheHeading) {
  const Fixture f;
  EXPECT_EQ(truth_corridor(f.topology, {0.0, 20.0, 0.3, 0.0})->corridor, f.ab);
  EXPECT_EQ(truth_corridor(f.topology, {0.0, 20.0, 0.3, std::numbers::pi})->corridor, f.ba);
  EXPECT_FALSE(truth_corridor(f.topology, {0.0, 20.0, 0.3, std::numbers::pi / 2}));  // across it
  EXPECT_FALSE(truth_corridor(f.topology, {0.0, 20.0, 9.0, 0.0}));                   // far off it
}

TEST(Evaluate, ErrorStatsUseAbsoluteValues) {
  const std::vector<double> values = {-1.0, 2.0, NAN, 3.0, -4.0, 5.0};
  const ErrorStats s = error_stats(values);
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_NEAR(s.p95, 4.8, 1e-12);
}

TEST(Evaluate, RoundedTimestampsGiveADistanceButNoTimeToConverge) {
  Fixture f;
  for (auto& s : f.truth.samples) s.t = 100.0 + 30.0 * std::floor((s.t - 100.0) / 30.0);  // 4 distinct stamps
  const auto trace = f.trace([&](std::size_t s) {
    if (s < 45) return std::optional(f.on(f.ba, 0.0));
    return std::optional(f.truthful(s));
  });
  const auto poses = truth_poses(f.truth);
  const Evaluation e = evaluate(f.topology, trace, std::span<const TruthPose>(poses));
  EXPECT_TRUE(e.timestamps_rounded);
  ASSERT_TRUE(e.converged);
  EXPECT_NEAR(e.distance_to_converge_m, 45.0, 1e-9);
  EXPECT_TRUE(std::isnan(e.time_to_converge_s));

  const Fixture g;  // one stamp a second: a real time
  const Evaluation h = evaluate(g.topology, g.trace([&](std::size_t s) { return std::optional(g.truthful(s)); }), g.truth);
  EXPECT_FALSE(h.timestamps_rounded);
  EXPECT_DOUBLE_EQ(h.time_to_converge_s, 0.0);
}

}  // namespace
}  // namespace routegraph::evaluation
