// simulate(), route_through() and random_walk() on a small graph with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "routegraph/error.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace routegraph::simulation {
namespace {

// An L of two corridors: a (0, 0) -> b (20, 0) -> c (20, 10), 2 m wide.
model::Graph l_graph() {
  model::Graph graph;
  graph.nodes = {{"a", std::nullopt, {0, 0}, std::nullopt}, {"b", std::nullopt, {20, 0}, std::nullopt},
                 {"c", std::nullopt, {20, 10}, std::nullopt}};
  model::Corridor ab, bc;
  ab.id = "ab", ab.from = "a", ab.to = "b", ab.width = 2.0;
  bc.id = "bc", bc.from = "b", bc.to = "c", bc.width = 2.0;
  graph.corridors = {ab, bc};
  return graph;
}

TEST(Simulate, ExactOdometryFollowsTheRouteAndItsTruth) {
  const model::Topology topology(l_graph());
  const std::vector<Leg> legs = route_through(topology, {"a", "b", "c"});
  ASSERT_EQ(legs.size(), 2u);
  RobotOptions robot;
  robot.range_noise_m = 0.0;
  const SimulatedDrive run = simulate(topology, legs, robot, OdometryError::exact(), 1);
  ASSERT_EQ(run.drive.samples.size(), run.truth.size());
  ASSERT_GT(run.truth.size(), 100u);  // 30 m at 0.8 m/s, a sample every 32 ms
  // With exact odometry the drive is its truth; it ends at c, about 30 m driven.
  const auto& last = run.truth.back();
  EXPECT_NEAR(last.x, 20.0, 0.05);
  EXPECT_NEAR(last.y, 10.0, 0.05);
  EXPECT_NEAR(last.t, 30.0 / robot.speed_mps, 0.5);
  // Along the first corridor the odometry is the truth; the turn at b is driven round (the
  // truth stays on the graph), so the end is within a few tenths of a metre.
  for (std::size_t i = 0; i < run.truth.size() && run.truth[i].x < 18.0; i += 20) {
    EXPECT_NEAR(run.drive.samples[i].x - run.drive.samples[0].x, run.truth[i].x - run.truth[0].x, 1e-6);
    EXPECT_NEAR(run.drive.samples[i].y - run.drive.samples[0].y, run.truth[i].y - run.truth[0].y, 1e-6);
  }
  EXPECT_NEAR(run.drive.samples.back().x - run.drive.samples[0].x, 20.0, 0.5);
  EXPECT_NEAR(run.drive.samples.back().y - run.drive.samples[0].y, 10.0, 0.5);
}

TEST(Simulate, SameSeedSameDriveAndOdometryErrorDrifts) {
  const model::Topology topology(l_graph());
  const std::vector<Leg> legs = route_through(topology, {"a", "b", "c"});
  const SimulatedDrive one = simulate(topology, legs, {}, {}, 7);
  const SimulatedDrive again = simulate(topology, legs, {}, {}, 7);
  const SimulatedDrive other = simulate(topology, legs, {}, {}, 8);
  ASSERT_EQ(one.drive.samples.size(), again.drive.samples.size());
  EXPECT_EQ(one.drive.samples.back().x, again.drive.samples.back().x);
  EXPECT_NE(one.drive.samples.back().x, other.drive.samples.back().x);
  EXPECT_EQ(one.truth.back().x, other.truth.back().x);  // the truth does not depend on the error
}

TEST(Simulate, RandomWalkAndBadRoutes) {
  const model::Topology topology(l_graph());
  const std::vector<Leg> walk = random_walk(topology, 100.0, 3);
  double driven = 0.0;
  for (const Leg& leg : walk) driven += leg.to - leg.from;
  EXPECT_NEAR(driven, 100.0, 20.0);  // about the asked distance, turning at the dead ends
  EXPECT_EQ(random_walk(topology, 100.0, 3).size(), walk.size());
  EXPECT_THROW(route_through(topology, {"a", "c"}), ContractError);  // not adjacent
  EXPECT_THROW(simulate(topology, {}, {}, {}, 1), ContractError);
}

}  // namespace
}  // namespace routegraph::simulation
