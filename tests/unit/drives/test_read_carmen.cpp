// CARMEN reader on small fixtures: side beams, no-return rule, pairing, errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "temp_files.hpp"

namespace routegraph::drives {
namespace {

using ::testing::HasSubstr;
using testing::write_file;

/// A FLASER line with the given ranges, pose fields (x y theta) = odometry (odom_x ...) + 100.
std::string flaser(const std::string& ranges, int count, double x, double t) {
  std::ostringstream line;
  line << "FLASER " << count << ' ' << ranges << ' ' << x + 100 << " 0 0 " << x << " 0.5 0.25 " << t
       << " host " << t << '\n';
  return line.str();
}

std::string odom(double x, double t) {
  std::ostringstream line;
  line << "ODOM " << x << " 2 0.1 0 0 0 " << t << " host " << t << '\n';
  return line.str();
}

TEST(CarmenReader, FlaserOnlyTakesOdometryFieldsAndSideBeams) {
  const auto path = write_file("scan.log", "# comment\nPARAM robot_use_laser on host 0\n" +
                                               flaser("1.5 2 3 4 2.5", 5, 1.0, 10.0) +
                                               "SYNC whatever\n" + flaser("1 2 3", 3, 2.0, 11.0));
  const Drive drive = read_drive(path);
  EXPECT_EQ(drive.pose_source, PoseSource::laser_lines);
  ASSERT_EQ(drive.samples.size(), 2u);
  EXPECT_EQ(drive.laser_lines, 2u);
  EXPECT_EQ(drive.ignored_lines, 3u);
  const Sample& s = drive.samples[0];
  EXPECT_DOUBLE_EQ(s.x, 1.0);  // odom_x, not the (corrected) x field
  EXPECT_DOUBLE_EQ(s.y, 0.5);
  EXPECT_DOUBLE_EQ(s.theta, 0.25);
  EXPECT_DOUBLE_EQ(s.t, 10.0);
  EXPECT_EQ(s.right, 1.5);  // beam 0 = -90 deg
  EXPECT_EQ(s.left, 2.5);   // last beam = +90 deg
  EXPECT_DOUBLE_EQ(drive.driven_distance(), 1.0);
}

TEST(CarmenReader, MaximumRangeMeansNoReturn) {
  // Default rule: >= 50 m (or <= 0) is no return.
  Drive drive = read_drive(write_file("a.log", flaser("81.91 7 50", 3, 0, 1) + flaser("0 7 49.9", 3, 1, 2)));
  EXPECT_FALSE(drive.samples[0].right);
  EXPECT_FALSE(drive.samples[0].left);
  EXPECT_FALSE(drive.samples[1].right);
  EXPECT_EQ(drive.samples[1].left, 49.9);
  // PARAM robot_front_laser_max lowers it, wherever in the log it is.
  drive = read_drive(write_file("b.log", flaser("9.5 7 12", 3, 0, 1) +
                                             "PARAM robot_front_laser_max 10 host 0\n"));
  EXPECT_EQ(drive.samples[0].right, 9.5);
  EXPECT_FALSE(drive.samples[0].left);
  EXPECT_DOUBLE_EQ(drive.no_return_range, 10.0);
  // An explicit option wins over both.
  ReadOptions options;
  options.no_return_range = 9.0;
  drive = read_drive(write_file("c.log", flaser("9.5 7 8", 3, 0, 1)), options);
  EXPECT_FALSE(drive.samples[0].right);
  EXPECT_EQ(drive.samples[0].left, 8.0);
}

TEST(CarmenReader, OdomTakesRangesOfNearestScanInTime) {
  const auto path = write_file("paired.log", odom(0, 1.0) + flaser("1 5 2", 3, 0, 1.2) + odom(1, 1.3) +
                                                 odom(2, 2.5) + flaser("3 5 4", 3, 0, 3.0) +
                                                 odom(3, 0.0));
  Drive drive = read_drive(path);
  EXPECT_EQ(drive.pose_source, PoseSource::odom_lines);
  ASSERT_EQ(drive.samples.size(), 4u);
  EXPECT_EQ(drive.samples[0].right, 1.0);
  EXPECT_EQ(drive.samples[1].right, 1.0);
  EXPECT_EQ(drive.samples[2].right, 3.0);  // 0.5 s to the second scan, 1.3 s to the first
  EXPECT_EQ(drive.samples[2].left, 4.0);
  EXPECT_EQ(drive.samples[3].right, 3.0);
  EXPECT_DOUBLE_EQ(drive.samples[3].t, 3.0);  // timestamp 0 takes the previous line's time
  EXPECT_EQ(drive.time_repairs, 1u);
  EXPECT_DOUBLE_EQ(drive.samples[0].y, 2.0);
  EXPECT_DOUBLE_EQ(drive.samples[0].theta, 0.1);

  ReadOptions options;
  options.max_pairing_gap_s = 0.4;
  drive = read_drive(path, options);
  EXPECT_EQ(drive.samples[0].right, 1.0);
  EXPECT_FALSE(drive.samples[2].right);
  EXPECT_FALSE(drive.samples[2].left);
}

TEST(CarmenReader, EqualTimestampsPairByFileOrder) {
  // Like csail-corrected.log.gz: every timestamp is the same rounded number.
  const std::string a = flaser("1 5 1", 3, 0, 5), b = flaser("2 5 2", 3, 0, 5);
  const Drive drive = read_drive(write_file("ties.log", odom(0, 5) + odom(1, 5) + a + odom(2, 5) +
                                                            odom(3, 5) + odom(4, 5) + b + odom(5, 5)));
  ASSERT_EQ(drive.samples.size(), 6u);
  const double expected[] = {1, 1, 1, 1, 2, 2};  // the 4th ODOM is two lines from each: earlier wins
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(drive.samples[i].right, expected[i]) << "ODOM " << i;
}

std::string robotlaser(double start, double step, int beams, double max_range, double first_range) {
  std::ostringstream line;
  line << "ROBOTLASER1 0 " << start << " 3.14159 " << step << ' ' << max_range << " 0.01 0 " << beams;
  for (int i = 0; i < beams; ++i) line << ' ' << first_range + 0.01 * i;
  line << " 2 0.5 0.5";                             // two remissions
  line << " 10.1 20.1 0.3 10 20 0.3 0.2 0 1 0.5 0";  // laser pose, robot pose, tv rv fwd side turn
  line << " 7.5 host 7.5\n";
  return line.str();
}

TEST(CarmenReader, RobotLaserUsesBeamsNearestToTheSides) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const Drive drive = read_drive(write_file(
      "robot.log", robotlaser(-90 * kDeg, 1 * kDeg, 181, 80, 1.0) +
                       robotlaser(-45 * kDeg, 1 * kDeg, 91, 80, 1.0) +    // 90 deg wide: no sides
                       robotlaser(-90 * kDeg, 1 * kDeg, 181, 2.5, 1.0)));  // line's own max range
  ASSERT_EQ(drive.samples.size(), 3u);
  const Sample& s = drive.samples[0];
  EXPECT_DOUBLE_EQ(s.x, 10.0);  // robot pose, not the laser pose
  EXPECT_DOUBLE_EQ(s.y, 20.0);
  EXPECT_DOUBLE_EQ(s.theta, 0.3);
  EXPECT_DOUBLE_EQ(s.t, 7.5);
  ASSERT_TRUE(s.right && s.left);
  EXPECT_NEAR(*s.right, 1.0, 1e-12);
  EXPECT_NEAR(*s.left, 2.8, 1e-12);
  EXPECT_FALSE(drive.samples[1].right);
  EXPECT_FALSE(drive.samples[1].left);
  EXPECT_EQ(drive.samples[2].right, 1.0);
  EXPECT_FALSE(drive.samples[2].left);  // 2.8 >= maximum_range 2.5
}

TEST(CarmenReader, MalformedLineNamesFileAndLine) {
  const auto path = write_file("bad.log", odom(0, 1) + odom(1, 2) + "FLASER 5 1 2 3 0 0 0 0 0 0 3\n" +
                                              odom(2, 3) + "ODOM 1 abc 0 0 0 0 4 host 4\n" +
                                              "hello world\n" + odom(3, 5));
  try {
    read_drive(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_THAT(e.message(), HasSubstr("FLASER declares 5 readings"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("bad.log:3: "));
  }
  ReadOptions options;
  options.skip_bad_lines = true;
  const Drive drive = read_drive(path, options);
  EXPECT_EQ(drive.samples.size(), 4u);
  EXPECT_EQ(drive.skipped_lines, 3u);
  ASSERT_EQ(drive.warnings.size(), 3u);
  EXPECT_THAT(drive.warnings[1], HasSubstr(":5: ODOM field is not a finite number"));
  EXPECT_THAT(drive.warnings[2], HasSubstr(":6: not a CARMEN message"));
}

TEST(CarmenReader, WarningsAreCappedButAllCounted) {
  std::string text;
  for (int i = 0; i < 25; ++i) text += "ODOM 1 2\n";
  text += odom(0, 1);
  ReadOptions options;
  options.skip_bad_lines = true;
  const Drive drive = read_drive(write_file("many.log", text), options);
  EXPECT_EQ(drive.skipped_lines, 25u);
  EXPECT_EQ(drive.warnings.size(), Drive::kMaxWarnings);
  EXPECT_EQ(drive.samples.size(), 1u);
}

TEST(CarmenReader, EmptyOrPoselessFilesAreErrors) {
  EXPECT_THROW(
      {
        try {
          read_drive(write_file("empty.log", ""));
        } catch (const InputError& e) {
          EXPECT_THAT(e.message(), HasSubstr("empty file"));
          throw;
        }
      },
      InputError);
  EXPECT_THROW(
      {
        try {
          read_drive(write_file("params.log", "# x\nPARAM a b host 0\nNEFF 3 host 0\n"));
        } catch (const InputError& e) {
          EXPECT_THAT(e.message(), HasSubstr("no ODOM, FLASER or ROBOTLASER1"));
          throw;
        }
      },
      InputError);
  EXPECT_THROW(read_drive(testing::temp_path("does-not-exist.log")), InputError);
}

}  // namespace
}  // namespace routegraph::drives
