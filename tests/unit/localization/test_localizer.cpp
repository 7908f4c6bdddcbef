#include <gtest/gtest.h>

#include "localization_fixture.hpp"
#include "routegraph/error.hpp"

using namespace routegraph;
using routegraph::testing::reference_graph;
using routegraph::testing::score_run;

namespace {

std::vector<simulation::Leg> campus_tour(const model::Topology& t) {
  return simulation::random_walk(t, 1500.0, 7);
}

}  // namespace

TEST(RouteLocalizer, ExactOdometryOnCampusLocalizesAndTracks) {
  const auto graph = reference_graph("campus.rgx");
  const model::Topology topology(graph);
  const auto sim = simulation::simulate(topology, campus_tour(topology), {}, simulation::OdometryError::exact(), 1);
  const auto score = score_run(topology, sim);
  std::cerr << "localized after " << score.driven_at_localized_m << " of " << score.driven_m << " m, right "
            << score.right_after << ", median error " << score.median_error_m << " m, active " << score.max_active
            << "\n";
  ASSERT_GE(score.first_localized, 0);
  EXPECT_LT(score.driven_at_localized_m, score.driven_m / 2);
  EXPECT_GE(score.right_after, 0.9);
  EXPECT_LE(score.median_error_m, 3.0);
}

// Odometry with the default error model (about 1 % distance error, heading drift and turn
// errors of a few degrees), random walks from a random start, uniform initial belief.
TEST(RouteLocalizer, NoisyOdometryOnEveryReferenceGraph) {
  for (const char* name : {"campus.rgx", "office-floor.rgx", "symmetric-wing.rgx"}) {
    const auto graph = reference_graph(name);
    const model::Topology topology(graph);
    int early = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      const double metres = std::string(name) == "campus.rgx" ? 1500.0 : 600.0;
      const auto legs = simulation::random_walk(topology, metres, seed);
      const auto sim = simulation::simulate(topology, legs, {}, {}, seed);
      const auto score = score_run(topology, sim);
      SCOPED_TRACE(std::string(name) + " seed " + std::to_string(seed));
      std::cerr << name << " seed " << seed << ": localized after " << score.driven_at_localized_m << " of "
                << score.driven_m << " m, right " << score.right_after << ", median error " << score.median_error_m
                << " m\n";
      ASSERT_GE(score.first_localized, 0);
      early += score.driven_at_localized_m < score.driven_m / 2;
      EXPECT_GE(score.right_after, 0.9);
      EXPECT_LE(score.median_error_m, 3.0);
      // Pruning: after convergence only a small part of the junctions is tracked explicitly.
      EXPECT_LT(score.max_active, topology.junctions().size());
    }
    // The office floor has 4 m dead ends around its lobby where U-turns look alike: it may take longer.
    EXPECT_GE(early, 4) << name << ": localized before half of the drive in fewer than 4 of 6 seeds";
  }
}
