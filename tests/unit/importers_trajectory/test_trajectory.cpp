// import_trajectory on synthetic drives with known answers, and on the real corrected
// Radish logs (skipped when /work/shared/data is absent).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/trajectory/trajectory.hpp"
#include "routegraph/corners/generalizer.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph {
namespace {

using model::Vec2;

struct DriveSpec {
  double noise_m = 0.0;          // standard deviation of position noise
  double left = 1.0, right = 1.0;// side ranges; <= 0: none
  unsigned seed = 1;
};

// A drive along straight lines between the waypoints, one sample every 0.1 m.
drives::Drive drive_along(const std::vector<Vec2>& waypoints, const DriveSpec& spec = {}) {
  drives::Drive drive;
  drive.source = "synthetic.csv";
  std::mt19937 random(spec.seed);
  std::normal_distribution<double> noise(0.0, spec.noise_m > 0 ? spec.noise_m : 1.0);
  double t = 0.0;
  for (std::size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const Vec2 a = waypoints[k], b = waypoints[k + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.1)));
    for (int i = (k == 0 ? 0 : 1); i <= steps; ++i) {
      Vec2 p = a + (b - a) * (static_cast<double>(i) / steps);
      if (spec.noise_m > 0) p += Vec2(noise(random), noise(random));
      drives::Sample s;
      s.t = t += 0.1;
      s.x = p.x();
      s.y = p.y();
      s.theta = std::atan2((b - a).y(), (b - a).x());
      if (spec.left > 0) s.left = spec.left;
      if (spec.right > 0) s.right = spec.right;
      drive.samples.push_back(s);
    }
  }
  return drive;
}

std::size_t degree(const model::Graph& graph, const std::string& node) {
  return static_cast<std::size_t>(std::count_if(graph.corridors.begin(), graph.corridors.end(), [&](const auto& c) {
    return c.from == node || c.to == node;
  }));
}

// The node nearest to p, and how far it is.
std::pair<const model::Node*, double> nearest_node(const model::Graph& graph, const Vec2& p) {
  const model::Node* best = nullptr;
  double distance = 1e300;
  for (const model::Node& n : graph.nodes)
    if ((n.position - p).norm() < distance) distance = (n.position - p).norm(), best = &n;
  return {best, distance};
}

// The planar builder's corner finder (Douglas-Peucker): the synthetic tests below check the
// planar graph's T-junctions, crossings and contraction, which generalizer corners skip.
importers::TrajectoryOptions simplify() {
  importers::TrajectoryOptions options;
  options.corners = importers::TrajectoryCorners::simplify;
  return options;
}

// No error-level issue, no unreachable node and (unless allowed) no crossing without a node.
void expect_clean(const model::Graph& graph, bool crossings_allowed = false) {
  const validation::Report report = validation::validate(graph);
  for (const validation::Issue& issue : report.issues) {
    EXPECT_NE(issue.severity, validation::Severity::error) << issue.check_id << " " << issue.element_id << ": " << issue.message;
    if (!crossings_allowed)
      EXPECT_NE(issue.check_id, "geometry.crossing_without_node") << issue.element_id << ": " << issue.message;
    EXPECT_NE(issue.check_id, "topology.unreachable_node") << issue.element_id << ": " << issue.message;
  }
}

TEST(GraphFromTrajectory, LDrivenThereAndBackIsThreeNodesTwoCorridors) {
  const auto drive = drive_along({{0, 0}, {20, 0}, {20, 15}, {20, 0}, {0, 0}});
  const auto [graph, report] = importers::import_trajectory(drive, simplify());
  EXPECT_EQ(graph.nodes.size(), 3u);
  ASSERT_EQ(graph.corridors.size(), 2u);
  EXPECT_EQ(report.legs, 4u);
  EXPECT_EQ(report.corners, 3u);
  const auto [corner, off] = nearest_node(graph, {20, 0});
  EXPECT_LT(off, 0.5);
  EXPECT_EQ(degree(graph, corner->id), 2u);
  for (const model::Corridor& c : graph.corridors) {
    EXPECT_FALSE(c.oneway);
    EXPECT_TRUE(c.geometry.empty());  // a 90 degree corner stays a node
  }
  expect_clean(graph);
}

TEST(GraphFromTrajectory, LoopAroundABlockDrivenTwiceIsFourNodesFourCorridors) {
  std::vector<Vec2> loop{{0, 0}, {30, 0}, {30, 20}, {0, 20}, {0, 0}, {30, 0}, {30, 20}, {0, 20}, {0, 0}};
  const model::Graph graph = importers::import_trajectory(drive_along(loop), simplify()).graph;
  EXPECT_EQ(graph.nodes.size(), 4u);
  EXPECT_EQ(graph.corridors.size(), 4u);
  for (const model::Node& n : graph.nodes) EXPECT_EQ(degree(graph, n.id), 2u) << n.id;
  expect_clean(graph);
}

TEST(GraphFromTrajectory, TurnInTheMiddleOfAnEarlierCorridorSplitsIt) {
  // Straight along y = 0 first; later back to the middle and off to the south.
  const auto drive = drive_along({{0, 0}, {40, 0}, {20, 0}, {20, -15}});
  const model::Graph graph = importers::import_trajectory(drive, simplify()).graph;
  EXPECT_EQ(graph.nodes.size(), 4u);
  EXPECT_EQ(graph.corridors.size(), 3u);
  const auto [middle, off] = nearest_node(graph, {20, 0});
  EXPECT_LT(off, 0.5);
  EXPECT_EQ(degree(graph, middle->id), 3u);
  const model::Topology topology(graph);
  EXPECT_EQ(topology.junction_count(), 6u);  // the T: 3 * 2; dead ends have none
  expect_clean(graph);
}

TEST(GraphFromTrajectory, StraightAcrossAnEarlierCorridorMakesACrossing) {
  const auto drive = drive_along({{0, 0}, {40, 0}, {40, 20}, {20, 20}, {20, -20}});
  const model::Graph graph = importers::import_trajectory(drive, simplify()).graph;
  const auto [crossing, off] = nearest_node(graph, {20, 0});
  EXPECT_LT(off, 0.5);
  EXPECT_EQ(degree(graph, crossing->id), 4u);
  EXPECT_EQ(graph.nodes.size(), 6u);
  EXPECT_EQ(graph.corridors.size(), 6u);
  expect_clean(graph);
}

TEST(GraphFromTrajectory, NoisyPosesGiveTheSameBlock) {
  std::vector<Vec2> loop{{0, 0}, {30, 0}, {30, 20}, {0, 20}, {0, 0}, {30, 0}, {30, 20}, {0, 20}, {0, 0}};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const model::Graph graph = importers::import_trajectory(drive_along(loop, {0.15, 1.0, 1.0, seed}), simplify()).graph;
    EXPECT_EQ(graph.nodes.size(), 4u) << "seed " << seed;
    EXPECT_EQ(graph.corridors.size(), 4u) << "seed " << seed;
    // Nodes stay where they were first seen (no averaging): within the merge radius.
    for (const Vec2 corner : {Vec2(0, 0), Vec2(30, 0), Vec2(30, 20), Vec2(0, 20)})
      EXPECT_LT(nearest_node(graph, corner).second, 2.5) << "seed " << seed;
    expect_clean(graph);
  }
}

TEST(GraphFromTrajectory, GentleBendsAreGeometryNotNodes) {
  // A 10 degree bend halfway: one corridor with three geometry points.
  const Vec2 bend(25, 0);
  const Vec2 end = bend + 25.0 * Vec2(std::cos(10 * M_PI / 180), std::sin(10 * M_PI / 180));
  const auto drive = drive_along({{0, 0}, bend, end}, {});
  importers::TrajectoryOptions options = simplify();
  options.max_leg_deviation_m = 0.5;  // keep the bend as a vertex of the path
  options.simplify_tolerance_m = 0.3;
  const model::Graph graph = importers::import_trajectory(drive, options).graph;
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_EQ(graph.nodes.size(), 2u);
  EXPECT_EQ(graph.corridors[0].geometry.size(), 3u);
  expect_clean(graph);
}

TEST(GraphFromTrajectory, ShortDeadEndsAreDropped) {
  // A 1.5 m dip into a door on the way: no stub corridor, one straight corridor.
  const auto drive = drive_along({{0, 0}, {15, 0}, {15, 1.5}, {15, 0}, {30, 0}});
  const model::Graph graph = importers::import_trajectory(drive, simplify()).graph;
  for (const model::Corridor& c : graph.corridors) EXPECT_GE(model::corridor_length(graph, c), 3.0) << c.id;
  EXPECT_LE(graph.nodes.size(), 3u);
  expect_clean(graph);
}

TEST(GraphFromTrajectory, WidthsFromSideRangesElseTheDefault) {
  const std::vector<Vec2> l{{0, 0}, {20, 0}, {20, 15}};
  const model::Graph measured = importers::import_trajectory(drive_along(l, {0.0, 0.7, 1.1, 1}), simplify()).graph;
  for (const model::Corridor& c : measured.corridors) EXPECT_NEAR(*c.width, 1.8, 1e-9) << c.id;

  importers::TrajectoryOptions options = simplify();
  options.default_width_m = 2.4;
  const auto [blind, report] = importers::import_trajectory(drive_along(l, {0.0, 0.0, 0.0, 1}), options);
  for (const model::Corridor& c : blind.corridors) EXPECT_DOUBLE_EQ(*c.width, 2.4) << c.id;
  EXPECT_EQ(report.measured_widths, 0u);

  // Sums above max_side_sum_m (a hall) are not corridor widths.
  const model::Graph hall = importers::import_trajectory(drive_along(l, {0.0, 5.0, 5.0, 1}), options).graph;
  for (const model::Corridor& c : hall.corridors) EXPECT_DOUBLE_EQ(*c.width, 2.4) << c.id;
}

TEST(GraphFromTrajectory, ProvenanceNamesTheLogAndSampleRanges) {
  const auto drive = drive_along({{0, 0}, {20, 0}, {20, 15}, {20, 0}, {0, 0}});
  importers::TrajectoryOptions options = simplify();
  options.source_label = "test-log";
  const model::Graph graph = importers::import_trajectory(drive, options).graph;
  const std::regex form(R"(test-log:samples:(\d+)-(\d+))");
  const auto [start, off] = nearest_node(graph, {0, 0});
  for (const model::Corridor& c : graph.corridors) {
    // The first leg was driven at the start and at the end: two runs; the dead end up and
    // back in one go: one run.
    const bool first_leg = c.from == start->id || c.to == start->id;
    EXPECT_EQ(c.provenance.size(), first_leg ? 2u : 1u) << c.id;
    for (const std::string& entry : c.provenance) {
      std::smatch match;
      ASSERT_TRUE(std::regex_match(entry, match, form)) << entry;
      const std::size_t first = std::stoul(match[1]), last = std::stoul(match[2]);
      EXPECT_LT(first, last);
      EXPECT_LT(last, drive.samples.size());
    }
  }
}

TEST(GraphFromTrajectory, RefusesBadOptionsAndDrivesThatDoNotMove) {
  const auto drive = drive_along({{0, 0}, {20, 0}});
  importers::TrajectoryOptions bad;
  bad.merge_radius_m = 0.0;
  EXPECT_THROW(importers::import_trajectory(drive, bad), ContractError);
  bad = {};
  bad.min_corner_deg = 180.0;
  EXPECT_THROW(importers::import_trajectory(drive, bad), ContractError);

  EXPECT_THROW(importers::import_trajectory(drive_along({{0, 0}, {1.5, 0}}), simplify()), InputError);
  drives::Drive nan = drive;
  nan.samples[3].x = std::nan("");
  EXPECT_THROW(importers::import_trajectory(nan, simplify()), InputError);
}

// --- generalizer corners (the default) ------------------------------------------------------

TEST(GeneralizerCorners, LDrivenThereAndBackIsThreeNodesTwoCorridors) {
  const auto drive = drive_along({{0, 0}, {20, 0}, {20, 15}, {20, 0}, {0, 0}});
  const auto [graph, report] = importers::import_trajectory(drive, {});
  EXPECT_EQ(graph.nodes.size(), 3u);
  ASSERT_EQ(graph.corridors.size(), 2u);
  EXPECT_EQ(report.corners, 3u);  // the last one is the generalizer's volatile corner at the end
  for (const Vec2 corner : {Vec2(0, 0), Vec2(20, 0), Vec2(20, 15)})
    EXPECT_LT(nearest_node(graph, corner).second, 0.5);
  expect_clean(graph);
}

TEST(GeneralizerCorners, NoisyLoopDrivenTwiceIsFourNodesAtTheMeansOfItsCorners) {
  std::vector<Vec2> loop{{0, 0}, {30, 0}, {30, 20}, {0, 20}, {0, 0}, {30, 0}, {30, 20}, {0, 20}, {0, 0}};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    // 8 cm of jitter on every pose: more makes the generalizer see swerves as corners, as it
    // would on the robot.
    const model::Graph graph = importers::import_trajectory(drive_along(loop, {0.08, 1.0, 1.0, seed})).graph;
    EXPECT_EQ(graph.nodes.size(), 4u) << "seed " << seed;
    EXPECT_EQ(graph.corridors.size(), 4u) << "seed " << seed;
    // Means of two or three passes: closer to the true corners than one noisy pass would be.
    for (const Vec2 corner : {Vec2(30, 0), Vec2(30, 20), Vec2(0, 20)})
      EXPECT_LT(nearest_node(graph, corner).second, 1.0) << "seed " << seed;
    expect_clean(graph);
  }
}

TEST(GeneralizerCorners, EveryCornerTheLocalizerDetectsIsANode) {
  const auto drive = drive_along({{0, 0}, {25, 0}, {25, 12}, {10, 12}, {10, 30}, {-5, 30}}, {0.05, 1.0, 1.0, 3});
  const model::Graph graph = importers::import_trajectory(drive).graph;
  corners::RouteGeneralizer generalizer;
  for (const drives::Sample& s : drive.samples) generalizer.add(s);
  auto corners = generalizer.corners();
  corners.push_back(*generalizer.current());
  ASSERT_EQ(corners.size(), 5u);  // the start and four turns
  // Each corner became the first resampled pose at or after it (poses are 0.1 m apart).
  for (const corners::Corner& c : corners)
    EXPECT_LT(nearest_node(graph, {c.x, c.y}).second, 0.25) << "corner at " << c.x << ", " << c.y;
  EXPECT_EQ(graph.nodes.size(), 6u);
  EXPECT_EQ(graph.corridors.size(), 5u);
}

TEST(GeneralizerCorners, LegsAreKeptAsDrivenWithoutTJunctionSplits) {
  // Straight along y = 0, back to the middle and off to the south: the first leg stays one
  // 40 m corridor (as driven), the middle is a node of the later legs only.
  const auto drive = drive_along({{0, 0}, {40, 0}, {20, 0}, {20, -15}});
  const model::Graph graph = importers::import_trajectory(drive).graph;
  EXPECT_EQ(graph.nodes.size(), 4u);
  ASSERT_EQ(graph.corridors.size(), 3u);
  const auto [middle, off] = nearest_node(graph, {20, 0});
  EXPECT_LT(off, 0.5);
  EXPECT_EQ(degree(graph, middle->id), 2u);
}

TEST(GeneralizerCorners, ShortDeadEndsAreDroppedAndStillDrivesThatDoNotMoveRefused) {
  const auto drive = drive_along({{0, 0}, {15, 0}, {15, 1.5}, {15, 0}, {30, 0}});
  const model::Graph graph = importers::import_trajectory(drive).graph;
  for (const model::Corridor& c : graph.corridors) EXPECT_GE(model::corridor_length(graph, c), 3.0) << c.id;
  EXPECT_THROW(importers::import_trajectory(drive_along({{0, 0}, {1.5, 0}})), InputError);
  importers::TrajectoryOptions bad;
  bad.merge_radius_m = -1.0;
  EXPECT_THROW(importers::import_trajectory(drive, bad), ContractError);
  EXPECT_DOUBLE_EQ(importers::merge_radius({}), 1.5);
  EXPECT_DOUBLE_EQ(importers::merge_radius(simplify()), 2.5);
}

// --- the real corrected logs ------------------------------------------------------------------

class RealLog : public ::testing::TestWithParam<const char*> {};

void expect_plausible_building(const drives::Drive& drive, const importers::TrajectoryOptions& options,
                               double min_length) {
  const auto [graph, report] = importers::import_trajectory(drive, options);
  EXPECT_GE(graph.nodes.size(), 8u);
  EXPECT_GT(report.measured_widths, graph.corridors.size() / 3);  // the logs have side readings
  // Most of what was driven is in the graph (repeated passes count once).
  EXPECT_GT(report.total_length_m, 0.2 * drive.driven_distance());
  EXPECT_LT(report.total_length_m, drive.driven_distance());
  for (const model::Corridor& c : graph.corridors) {
    const double length = model::corridor_length(graph, c);
    EXPECT_GE(length, min_length) << c.id;
    EXPECT_LE(length, 120.0) << c.id;
    EXPECT_GE(*c.width, 0.4) << c.id;
    EXPECT_LE(*c.width, 8.0) << c.id;
    EXPECT_FALSE(c.provenance.empty()) << c.id;
  }
  // Generalizer corners keep legs as driven: where two cross, there is no node.
  expect_clean(graph, options.corners == importers::TrajectoryCorners::generalizer);
}

TEST_P(RealLog, GivesACleanConnectedRouteGraph) {
  const std::filesystem::path path = std::string(ROUTEGRAPH_SHARED_DATA) + "/drives/" + GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const drives::Drive drive = drives::read_drive(path);
  SCOPED_TRACE(GetParam());
  {
    SCOPED_TRACE("generalizer corners");
    // Legs between two generalizer corners are at least its minimum segment length.
    expect_plausible_building(drive, {}, importers::TrajectoryOptions{}.generalizer.min_segment_length_m);
  }
  {
    SCOPED_TRACE("simplify corners");
    expect_plausible_building(drive, simplify(), 3.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Radish, RealLog,
                         ::testing::Values("csail-corrected.log.gz", "intel-corrected.log.gz",
                                           "aces-corrected.log.gz", "freiburg-101-corrected.log.gz"),
                         [](const auto& info) {
                           std::string name = info.param;
                           name = name.substr(0, name.find("-corrected"));
                           std::erase(name, '-');
                           return name;
                         });

}  // namespace
}  // namespace routegraph
