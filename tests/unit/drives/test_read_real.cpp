// The readers on the real Radish logs in ROUTEGRAPH_SHARED_DATA/drives (see its README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "routegraph/drives/reader.hpp"

namespace routegraph::drives {
namespace {

std::filesystem::path shared_drive(const std::string& name) {
  return std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives" / name;
}

#define REQUIRE_SHARED(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data file absent: " << (path)

struct Expected {
  std::string file;
  PoseSource source;
  std::size_t samples, odom_lines, laser_lines;
  double driven_m;  // from the README, checked within 2 %
  double no_return_m;  // PARAM robot_front_laser_max, else the 50 m default
  double max_median_width_m;  // office corridors; building 101 in Freiburg has wide halls
};

void expect_time_non_decreasing(const Drive& drive) {
  for (std::size_t i = 1; i < drive.samples.size(); ++i)
    ASSERT_GE(drive.samples[i].t, drive.samples[i - 1].t) << "sample " << i;
}

void expect_sides_are_returns(const Drive& drive) {
  for (const Sample& s : drive.samples) {
    if (s.left) EXPECT_TRUE(*s.left > 0.0 && *s.left < drive.no_return_range);
    if (s.right) EXPECT_TRUE(*s.right > 0.0 && *s.right < drive.no_return_range);
  }
}

/// Median of left+right over the samples that have both: a corridor width.
double median_width(const Drive& drive) {
  std::vector<double> widths;
  for (const Sample& s : drive.samples)
    if (s.left && s.right) widths.push_back(*s.left + *s.right);
  if (widths.empty()) return 0.0;
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  return widths[widths.size() / 2];
}

class RealDrive : public ::testing::TestWithParam<Expected> {};

TEST_P(RealDrive, CountsDistanceAndRanges) {
  const Expected& e = GetParam();
  const auto path = shared_drive(e.file);
  REQUIRE_SHARED(path);
  const Drive drive = read_drive(path);
  EXPECT_EQ(drive.source, path.string());
  EXPECT_EQ(drive.pose_source, e.source);
  EXPECT_EQ(drive.samples.size(), e.samples);
  EXPECT_EQ(drive.odom_lines, e.odom_lines);
  EXPECT_EQ(drive.laser_lines, e.laser_lines);
  EXPECT_EQ(drive.skipped_lines, 0u);
  EXPECT_NEAR(drive.driven_distance(), e.driven_m, 0.02 * e.driven_m);
  EXPECT_DOUBLE_EQ(drive.no_return_range, e.no_return_m);
  expect_time_non_decreasing(drive);
  expect_sides_are_returns(drive);
  // Every sample is paired with a scan, and most scans see both corridor walls.
  EXPECT_GT(drive.samples_with_both_ranges(), drive.samples.size() / 3);
  const double width = median_width(drive);
  EXPECT_GT(width, 1.0) << "corridors are wider than a metre";
  EXPECT_LT(width, e.max_median_width_m);
}

INSTANTIATE_TEST_SUITE_P(
    Radish, RealDrive,
    ::testing::Values(
        Expected{"mit-csail.clf", PoseSource::laser_lines, 1988, 0, 1988, 374.0, 50.0, 5.0},
        Expected{"csail-corrected.log.gz", PoseSource::odom_lines, 2394, 2394, 406, 415.0, 50.0, 5.0},
        Expected{"intel-corrected.log.gz", PoseSource::odom_lines, 14541, 14541, 910, 562.0, 50.0, 5.0},
        Expected{"aces-corrected.log.gz", PoseSource::odom_lines, 7814, 7814, 440, 351.0, 50.0, 5.0},
        Expected{"freiburg-101-corrected.log.gz", PoseSource::odom_lines, 4569, 4569, 292, 225.0, 80.99, 12.0}),
    [](const auto& info) {
      std::string name = info.param.file.substr(0, info.param.file.find('.'));
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

TEST(RealDrive, RawClfUsesOdometryFieldsAndDropsMaxRange) {
  const auto path = shared_drive("mit-csail.clf");
  REQUIRE_SHARED(path);
  const Drive drive = read_drive(path);
  // First FLASER line: beam 0 = 1.40 (right), beam 360 = 2.70 (left), odometry pose
  // 576.536523 0.106594 -2.255213 at 1134864629.895182 (the b21's odometer was never reset).
  const Sample& first = drive.samples.front();
  EXPECT_DOUBLE_EQ(first.x, 576.536523);
  EXPECT_DOUBLE_EQ(first.y, 0.106594);
  EXPECT_DOUBLE_EQ(first.theta, -2.255213);
  EXPECT_DOUBLE_EQ(first.t, 1134864629.895182);
  ASSERT_TRUE(first.right && first.left);
  EXPECT_DOUBLE_EQ(*first.right, 1.40);
  EXPECT_DOUBLE_EQ(*first.left, 2.70);
  // 81.91 ("no return") never shows up as a side range.
  std::size_t no_return = 0;
  for (const Sample& s : drive.samples) no_return += (!s.left) + (!s.right);
  EXPECT_GT(no_return, 0u);
}

TEST(RealDrive, CorrectedLogRepairsZeroTimestamps) {
  const auto path = shared_drive("aces-corrected.log.gz");
  REQUIRE_SHARED(path);
  const Drive drive = read_drive(path);
  // Every FLASER is followed by an ODOM line with timestamp 0.
  EXPECT_GE(drive.time_repairs, 440u);
  EXPECT_GT(drive.samples.back().t, 1300.0);
}

}  // namespace
}  // namespace routegraph::drives
