// degrade() on the real corrected logs: distances kept, headings drift by the documented amount.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "routegraph/simulation/degrade.hpp"

namespace routegraph::simulation {
namespace {

std::filesystem::path shared_drive(const std::string& name) {
  return std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives" / name;
}

#define READ_OR_SKIP(var, name)                                                       \
  if (!std::filesystem::exists(shared_drive(name))) GTEST_SKIP() << "shared data file absent: " << shared_drive(name); \
  const drives::Drive var = drives::read_drive(shared_drive(name))

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

class DegradeRealLog : public ::testing::TestWithParam<std::string> {};

// docs/evaluation.md: the median end error over seeds is 8-13 % of the distance on the ~400 m
// corrected logs (csail, aces) and 6 % on intel's repeated loop; single seeds spread widely.
TEST_P(DegradeRealLog, EndErrorDistanceAndRanges) {
  READ_OR_SKIP(truth, GetParam());
  const double driven = truth.driven_distance();
  std::vector<double> end_errors;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const drives::Drive odometry = degrade(truth, paper_sized_error(), seed);
    ASSERT_EQ(odometry.samples.size(), truth.samples.size());
    EXPECT_NEAR(odometry.driven_distance() / driven, 1.0, 0.03) << "seed " << seed;
    end_errors.push_back(end_error_m(truth, odometry) / driven);
    for (std::size_t i = 0; i < truth.samples.size(); i += 7) {
      ASSERT_EQ(odometry.samples[i].t, truth.samples[i].t);
      ASSERT_EQ(odometry.samples[i].left, truth.samples[i].left);
      ASSERT_EQ(odometry.samples[i].right, truth.samples[i].right);
    }
  }
  const double typical = median(end_errors);
  EXPECT_GE(typical, 0.05) << GetParam();
  EXPECT_LE(typical, 0.20) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(CorrectedLogs, DegradeRealLog,
                         ::testing::Values("csail-corrected.log.gz", "intel-corrected.log.gz",
                                           "aces-corrected.log.gz"),
                         [](const auto& info) { return info.param.substr(0, info.param.find('-')); });

TEST(Degrade, SameSeedSameDriveOtherSeedOtherDrive) {
  READ_OR_SKIP(truth, "aces-corrected.log.gz");
  const drives::Drive a = degrade(truth, paper_sized_error(), 5);
  const drives::Drive b = degrade(truth, paper_sized_error(), 5);
  const drives::Drive c = degrade(truth, paper_sized_error(), 6);
  bool all_equal = true, any_differs = false;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    all_equal = all_equal && a.samples[i].x == b.samples[i].x && a.samples[i].theta == b.samples[i].theta;
    any_differs = any_differs || a.samples[i].x != c.samples[i].x;
  }
  EXPECT_TRUE(all_equal);
  EXPECT_TRUE(any_differs);
}

TEST(Degrade, ExactErrorReproducesTheTruth) {
  READ_OR_SKIP(truth, "intel-corrected.log.gz");
  const drives::Drive exact = degrade(truth, OdometryError::exact(), 1);
  for (std::size_t i = 0; i < truth.samples.size(); ++i) {
    ASSERT_NEAR(exact.samples[i].x, truth.samples[i].x, 1e-6) << i;
    ASSERT_NEAR(exact.samples[i].y, truth.samples[i].y, 1e-6) << i;
    ASSERT_NEAR(model::wrap_angle(exact.samples[i].theta - truth.samples[i].theta), 0.0, 1e-9) << i;
  }
}

TEST(Degrade, BackwardsAndTurningOnTheSpot) {
  drives::Drive truth;
  truth.source = "synthetic";
  truth.samples = {{0, 0, 0, 0, {}, {}}, {1, -1, 0, 0, {}, {}}, {2, -1, 0, 1.5, {}, {}}, {3, -1, 1, 1.5, {}, {}}};
  const drives::Drive exact = degrade(truth, OdometryError::exact(), 1);
  EXPECT_NEAR(exact.samples[1].x, -1.0, 1e-12);  // backing up
  EXPECT_NEAR(exact.samples[2].theta, 1.5, 1e-12);
  EXPECT_NEAR(exact.samples[3].y, 1.0, 1e-12);
  EXPECT_NE(exact.source.find("degraded, seed 1"), std::string::npos);
}

TEST(Degrade, EmptyTruthIsAContractError) {
  EXPECT_THROW(degrade(drives::Drive{}, paper_sized_error(), 1), ContractError);
}

}  // namespace
}  // namespace routegraph::simulation
