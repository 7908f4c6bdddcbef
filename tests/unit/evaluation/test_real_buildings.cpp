// The localizer on real building drives (Radish logs) and the graphs made from their corrected
// trajectories. These drives explore rooms rather than travel corridors, and the graphs are
// made automatically, so the paper's tracking quality is not reached here (docs/evaluation.md);
// what must hold is that the pipeline runs end to end on real data, that the generalizer's
// corners are real turns, and that a confident estimate is rarely wrong.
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

TEST(RealBuildings, DegradedCsailDriveRunsEndToEndAndIsRarelyConfidentlyWrong) {
  const std::string log = kDrives + "csail-corrected.log.gz";
  REQUIRE_FILE(log);
  const auto graph = io::read_graph(kGraphs + "csail.rgx");
  const model::Topology topology(graph);
  const drives::Drive truth = drives::read_drive(log);
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const drives::Drive drive = simulation::degrade(truth, simulation::paper_sized_error(), seed);
    const auto trace = localization::localize_drive(topology, drive, {});
    ASSERT_EQ(trace.rows.size(), drive.samples.size());
    const auto poses = evaluation::truth_poses(truth);
    const auto result = evaluation::evaluate(topology, trace, poses);
    EXPECT_EQ(result.rows.size(), drive.samples.size());
    EXPECT_LT(result.share_confident_wrong, 0.15);
    const auto corners = evaluation::corner_accuracy(topology, result, trace.corner_times);
    EXPECT_GT(corners.corners, 20u);  // a real, winding drive
  }
}

TEST(RealBuildings, RawCsailOdometryPairsWithItsTruthAndLocalizesAtTimes) {
  const std::string raw = kDrives + "mit-csail.clf", corrected = kDrives + "csail-corrected.log.gz";
  REQUIRE_FILE(raw);
  REQUIRE_FILE(corrected);
  const auto graph = io::read_graph(kGraphs + "csail.rgx");
  const model::Topology topology(graph);
  const drives::Drive drive = drives::read_drive(raw);
  const auto trace = localization::localize_drive(topology, drive, {});
  const auto truth = evaluation::pair_by_scans(raw, corrected).truth_drive();
  const auto result = evaluation::evaluate(topology, trace, truth);
  EXPECT_GT(result.rows.size(), 1000u);
  EXPECT_GT(result.share_right, 0.02);  // it does find the right corridor at times
  EXPECT_LT(result.share_confident_wrong, 0.15);
  const auto corners = evaluation::corner_accuracy(topology, result, trace.corner_times);
  EXPECT_GE(corners.precision, 0.6);  // the raw odometry's corners are mostly real turns
}
