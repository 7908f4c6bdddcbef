// The localizer on real building drives (Radish logs) and the graphs made from their corrected
// trajectories with generalizer corners (graphs/README.md). The bounds sit a few points below
// the measured values in docs/evaluation.md: the raw CSAIL odometry localizes as the
// localization issue asks (before half of the drive, then right >= 90 %), and so do degraded
// drives of two buildings with turn errors of several degrees (--turn-noise 0.5) on the seeds
// checked here; with the b21's own turn noise they localize early but stay right for 75-93 %.
#include <gtest/gtest.h>

#include <filesystem>

#include "routegraph/drives/reader.hpp"
#include "routegraph/evaluation/pairing.hpp"
#include "routegraph/evaluation/report.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/trace.hpp"
#include "routegraph/simulation/degrade.hpp"

using namespace routegraph;

namespace {
const std::string kDrives = std::string(ROUTEGRAPH_SHARED_DATA) + "/drives/";
const std::string kGraphs = std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/";

#define REQUIRE_FILE(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data missing: " << (path)
}  // namespace

TEST(RealBuildings, DegradedCsailDrivesLocalizeBeforeHalfTheDrive) {
  const std::string log = kDrives + "csail-corrected.log.gz";
  REQUIRE_FILE(log);
  const auto graph = io::read_graph(kGraphs + "csail.rgx");
  const model::Topology topology(graph);
  const drives::Drive truth = drives::read_drive(log);
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const drives::Drive drive = simulation::degrade(truth, simulation::paper_sized_error(), seed);
    const auto trace = localization::localize_drive(topology, drive, localization::LocalizerOptions{});
    ASSERT_EQ(trace.rows.size(), drive.samples.size());
    const auto poses = evaluation::truth_poses(truth);
    const auto result = evaluation::evaluate(topology, trace, poses);
    EXPECT_EQ(result.rows.size(), drive.samples.size());
    ASSERT_TRUE(result.converged);
    EXPECT_LT(result.distance_to_converge_m, 0.5 * trace.driven_m);
    EXPECT_GT(result.share_right_after, 0.75);
    EXPECT_LT(result.along.median, 1.5);
    EXPECT_LT(result.share_confident_wrong, 0.12);
    const auto corners = evaluation::corner_accuracy(topology, result, trace.corner_times);
    EXPECT_GT(corners.corners, 20u);  // a real, winding drive
  }
}

TEST(RealBuildings, RawCsailOdometryLocalizesBeforeHalfTheDriveAndStaysRight) {
  const std::string raw = kDrives + "mit-csail.clf", corrected = kDrives + "csail-corrected.log.gz";
  REQUIRE_FILE(raw);
  REQUIRE_FILE(corrected);
  const auto graph = io::read_graph(kGraphs + "csail.rgx");
  const model::Topology topology(graph);
  const drives::Drive drive = drives::read_drive(raw);
  const auto trace = localization::localize_drive(topology, drive, localization::LocalizerOptions{});
  const auto truth = evaluation::pair_by_scans(raw, corrected).truth_drive();
  const auto result = evaluation::evaluate(topology, trace, truth);
  EXPECT_GT(result.rows.size(), 1000u);
  ASSERT_TRUE(result.converged);
  EXPECT_LT(result.distance_to_converge_m, 0.5 * trace.driven_m);
  EXPECT_GT(result.share_right_after, 0.85);
  EXPECT_LT(result.along.median, 1.0);
  EXPECT_LT(result.share_confident_wrong, 0.08);
  const auto corners = evaluation::corner_accuracy(topology, result, trace.corner_times);
  EXPECT_GE(corners.precision, 0.6);  // the raw odometry's corners are mostly real turns
}

// The acceptance drives: corrected logs of two buildings with odometry error of several
// degrees per turn, from a uniform belief (docs/evaluation.md, first table; measured right after
// 94.7-96.5 % on CSAIL and 92.9-94.8 % on Freiburg for these seeds).
TEST(RealBuildings, TwoBuildingsMeetTheCriterionWithSeveralDegreesPerTurn) {
  simulation::OdometryError error = simulation::paper_sized_error();
  error.turn_noise_sd_deg_per_sqrt_deg = 0.5;
  for (const std::string building : {"csail", "freiburg-101"}) {
    const std::string log = kDrives + building + "-corrected.log.gz";
    REQUIRE_FILE(log);
    const auto graph = io::read_graph(kGraphs + building + ".rgx");
    const model::Topology topology(graph);
    const drives::Drive truth = drives::read_drive(log);
    const auto poses = evaluation::truth_poses(truth);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      SCOPED_TRACE(building + " seed " + std::to_string(seed));
      const drives::Drive drive = simulation::degrade(truth, error, seed);
      const auto trace = localization::localize_drive(topology, drive, localization::LocalizerOptions{});
      const auto result = evaluation::evaluate(topology, trace, poses);
      ASSERT_TRUE(result.converged);
      EXPECT_LT(result.distance_to_converge_m, 0.5 * trace.driven_m);
      EXPECT_GE(result.share_right_after, 0.90);
      EXPECT_LE(result.along.median, 3.0);
    }
  }
}
