// The path-shape filter's KLD sampling: how many particles it keeps, and that fewer particles
// still find the place (docs/localization.md, "The path-shape engine").
#include <gtest/gtest.h>

#include <cmath>

#include "localization_fixture.hpp"
#include "routegraph/error.hpp"
#include "routegraph/localization/shape_localizer.hpp"

using namespace routegraph;
using routegraph::testing::reference_graph;

namespace {

struct FilterRun {
  std::size_t start = 0;      // particles before the first sample
  std::size_t fewest = 0;     // the fewest particles at any time
  std::size_t last = 0;       // particles at the end
  bool right_at_end = false;  // the estimate at the end is confident and within 5 m of the truth
};

FilterRun run(const model::Topology& topology, const simulation::SimulatedDrive& sim, const localization::ShapeOptions& options) {
  localization::ShapeLocalizer localizer(topology, options);
  FilterRun r;
  r.start = r.fewest = localizer.particle_count();
  for (const auto& sample : sim.drive.samples) {
    localizer.add(sample);
    r.fewest = std::min(r.fewest, localizer.particle_count());
  }
  r.last = localizer.particle_count();
  const auto estimate = localizer.estimate();
  const auto& truth = sim.truth.back();
  r.right_at_end = estimate && estimate->confidence >= options.confident &&
                   std::hypot(estimate->position.x() - truth.x, estimate->position.y() - truth.y) <= 5.0;
  return r;
}

}  // namespace

// The campus graph needs more than 5,000 particles for a uniform start; once the filter has
// found the robot, KLD sampling keeps fewer, never below the floor, and it stays right.
TEST(ShapeFilter, KldSamplingKeepsFewerParticlesOnceThePlaceIsFound) {
  const auto graph = reference_graph("campus.rgx");
  const model::Topology topology(graph);
  const auto legs = simulation::random_walk(topology, 1500.0, 7);
  const auto sim = simulation::simulate(topology, legs, {}, simulation::OdometryError::exact(), 1);
  const localization::ShapeOptions options;
  const FilterRun adaptive = run(topology, sim, options);
  ASSERT_GT(adaptive.start, options.kld_min_particles);
  EXPECT_GE(adaptive.fewest, options.kld_min_particles);
  EXPECT_LT(adaptive.fewest, adaptive.start);
  EXPECT_LE(adaptive.last, adaptive.start);
  EXPECT_TRUE(adaptive.right_at_end);

  localization::ShapeOptions fixed = options;
  fixed.kld = false;
  const FilterRun constant = run(topology, sim, fixed);
  EXPECT_EQ(constant.start, adaptive.start);
  EXPECT_EQ(constant.fewest, constant.start);
  EXPECT_EQ(constant.last, constant.start);
}

// A graph too small for the floor keeps the count it starts with.
TEST(ShapeFilter, KldSamplingNeverGrowsBeyondTheStartCount) {
  const auto graph = reference_graph("office-floor.rgx");
  const model::Topology topology(graph);
  const auto legs = simulation::random_walk(topology, 400.0, 3);
  const auto sim = simulation::simulate(topology, legs, {}, {}, 3);
  localization::ShapeOptions options;
  options.particles = 3000;  // below the floor: the floor is then the start count
  const FilterRun r = run(topology, sim, options);
  EXPECT_EQ(r.start, 3000u);
  EXPECT_EQ(r.fewest, 3000u);
  EXPECT_EQ(r.last, 3000u);
}

TEST(ShapeFilter, RejectsKldOptionsThatCannotWork) {
  const auto graph = reference_graph("office-floor.rgx");
  const model::Topology topology(graph);
  for (int which = 0; which < 4; ++which) {
    localization::ShapeOptions options;
    if (which == 0) options.kld_epsilon = 0.0;
    if (which == 1) options.kld_cell_m = -1.0;
    if (which == 2) options.kld_sector_deg = 0.0;
    if (which == 3) options.kld_min_particles = 5;
    EXPECT_THROW(localization::ShapeLocalizer(topology, options), ContractError) << which;
    options.kld = false;
    EXPECT_NO_THROW(localization::ShapeLocalizer(topology, options)) << which;
  }
}
