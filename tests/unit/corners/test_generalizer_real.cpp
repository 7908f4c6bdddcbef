// Route generalizer on the corrected (ground-truth) trajectories of real Radish drives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "routegraph/drives/reader.hpp"
#include "routegraph/corners/generalizer.hpp"

namespace routegraph::corners {
namespace {

using drives::Sample;

struct StraightRun {
  double from_m, to_m;  // odometer at its ends
};

/// Maximal stretches at least `min_length` long whose samples all lie within `tolerance` of
/// the chord between the stretch's ends: corridors driven straight.
std::vector<StraightRun> straight_runs(const std::vector<Sample>& samples, double min_length,
                                       double tolerance) {
  std::vector<double> odometer(samples.size(), 0.0);
  for (std::size_t i = 1; i < samples.size(); ++i)
    odometer[i] = odometer[i - 1] + std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
  auto fits = [&](std::size_t a, std::size_t b) {
    const double dx = samples[b].x - samples[a].x, dy = samples[b].y - samples[a].y;
    const double length = std::hypot(dx, dy);
    if (length < 1e-9) return false;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double along = ((samples[i].x - samples[a].x) * dx + (samples[i].y - samples[a].y) * dy) / length;
      const double across = std::abs((samples[i].y - samples[a].y) * dx - (samples[i].x - samples[a].x) * dy) / length;
      if (across > tolerance || along < -tolerance || along > length + tolerance) return false;
    }
    return true;
  };
  std::vector<StraightRun> runs;
  std::size_t a = 0;
  while (a + 1 < samples.size()) {
    std::size_t b = a + 1;
    while (b + 1 < samples.size() && fits(a, b + 1)) ++b;
    if (odometer[b] - odometer[a] >= min_length && fits(a, b)) {
      runs.push_back({odometer[a], odometer[b]});
      a = b;
    } else {
      ++a;
    }
  }
  return runs;
}

struct Case {
  std::string file;
  // Corners (start included): mean segment between ~17 m and ~4 m. Both drives turn a lot
  // (their headings change by 130 and 250 quarter turns in total, jitter included).
  std::size_t min_corners, max_corners;
};

class RealGeneralization : public ::testing::TestWithParam<Case> {};

TEST_P(RealGeneralization, PlausibleCornersAndNoneOnStraightRuns) {
  const auto path = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives" / GetParam().file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data file absent: " << path;
  const drives::Drive drive = drives::read_drive(path);
  RouteGeneralizer generalizer;
  for (const Sample& s : drive.samples) generalizer.add(s);
  const auto& corners = generalizer.corners();
  // The corridor widths come from the side beams: office corridors of 2-4 m.
  ASSERT_TRUE(generalizer.corridor_width());
  EXPECT_GT(*generalizer.corridor_width(), 1.5);
  EXPECT_LT(*generalizer.corridor_width(), 5.0);
  EXPECT_GE(corners.size() + 1, GetParam().min_corners);
  EXPECT_LE(corners.size() + 1, GetParam().max_corners);
  EXPECT_NEAR(generalizer.odometer(), drive.driven_distance(), 1e-6);
  for (std::size_t i = 1; i < corners.size(); ++i) {
    EXPECT_GE(std::abs(corners[i].angle_deg), generalizer.options().min_corner_angle_deg * 0.5) << i;
    EXPECT_GE(corners[i].driven_m, generalizer.options().min_segment_length_m) << i;
    EXPECT_GT(corners[i].odometer_m, corners[i - 1].odometer_m);
  }
  // No corner inside a straight corridor run (3 m margin at each end for the turns).
  const auto runs = straight_runs(drive.samples, 12.0, 0.25);
  EXPECT_GE(runs.size(), 3u) << "these buildings have long straight corridors";
  std::vector<double> at;
  for (const Corner& c : corners) at.push_back(c.odometer_m);
  if (auto c = generalizer.current()) at.push_back(c->odometer_m);
  for (const StraightRun& run : runs)
    for (double odometer : at)
      EXPECT_FALSE(odometer > run.from_m + 3.0 && odometer < run.to_m - 3.0)
          << "corner at " << odometer << " m inside the straight run " << run.from_m << ".." << run.to_m;
}

INSTANTIATE_TEST_SUITE_P(Radish, RealGeneralization,
                         ::testing::Values(Case{"csail-corrected.log.gz", 25, 105},
                                           Case{"intel-corrected.log.gz", 35, 140}),
                         [](const auto& info) {
                           return info.param.file.substr(0, info.param.file.find('-'));
                         });

}  // namespace
}  // namespace routegraph::corners
