// CARMEN timestamps (reader.hpp, "Time"): no time, a scan's repeated pose, clock jitter, and
// time running backwards (issue #16).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "temp_files.hpp"

namespace routegraph::drives {
namespace {

using ::testing::HasSubstr;
using testing::write_file;

std::string odom(const std::string& x, const std::string& t) {
  return "ODOM " + x + " 0 0 0 0 0 " + t + " host " + t + "\n";
}

/// A FLASER line at odometry (x, 0, 0) with laser pose (x + 100, 0, 0).
std::string flaser(double x, const std::string& t) {
  return "FLASER 3 1 5 2 " + std::to_string(x + 100) + " 0 0 " + std::to_string(x) + " 0 0 " + t + " host " + t + "\n";
}

TEST(CarmenTime, ScanPoseAfterAScanTakesTheScansTime) {
  // As in the corrected Radish logs: the ODOM line after each FLASER repeats its pose, stamped
  // 0 or with uninitialised memory (freiburg-campus: -1290.56, 25.23; intel: 6.12103e-62).
  const auto path = write_file("scan-pose.log", odom("0", "10") + odom("1", "11") + flaser(2, "12") + odom("2", "-1290.56") +
                                                    "NEFF 50\n" + odom("3", "13") + flaser(4, "14") + odom("4", "25.23") +
                                                    odom("5", "15") + flaser(6, "16") + odom("6", "6.12103e-62"));
  const Drive drive = read_drive(path);
  ASSERT_EQ(drive.samples.size(), 7u);
  EXPECT_DOUBLE_EQ(drive.samples[2].t, 12.0);  // not -1290.56
  EXPECT_DOUBLE_EQ(drive.samples[3].t, 13.0);
  EXPECT_DOUBLE_EQ(drive.samples[4].t, 14.0);  // not 25.23: 15 after it is no step back
  EXPECT_DOUBLE_EQ(drive.samples[5].t, 15.0);
  EXPECT_DOUBLE_EQ(drive.samples[6].t, 16.0);
  EXPECT_EQ(drive.time_repairs, 3u);
  EXPECT_EQ(drive.samples[4].right, 1.0);  // paired with its own scan
}

TEST(CarmenTime, OnlyARepeatedPoseDirectlyAfterAScanIsTheScans) {
  // A different pose after a scan, or the scan's pose after another line, keeps its own time:
  // here it goes back 2 s and is refused.
  for (const std::string& text : {odom("0", "10") + flaser(2, "12") + odom("2.5", "10"),
                                  odom("0", "10") + flaser(2, "12") + "SYNC x\n" + odom("2", "10")}) {
    try {
      read_drive(write_file("not-scan-pose.log", text));
      FAIL() << "expected InputError for\n" << text;
    } catch (const InputError& e) {
      EXPECT_THAT(e.message(), HasSubstr("ODOM timestamp 10 goes back 2 s from line 2 (12)"));
    }
  }
}

TEST(CarmenTime, JitterWithinOneSecondTakesThePreviousTime) {
  // intel-corrected: single odometry lines stamped up to 0.90 s ahead of their neighbours.
  const Drive drive = read_drive(write_file("jitter.log", odom("0", "25.5466") + odom("1", "26.5081") +
                                                              odom("2", "25.9068") + odom("3", "0") + odom("4", "26.6")));
  ASSERT_EQ(drive.samples.size(), 5u);
  EXPECT_DOUBLE_EQ(drive.samples[2].t, 26.5081);
  EXPECT_DOUBLE_EQ(drive.samples[3].t, 26.5081);  // 0: no time
  EXPECT_DOUBLE_EQ(drive.samples[4].t, 26.6);
  EXPECT_EQ(drive.time_repairs, 2u);
}

TEST(CarmenTime, TimeGoingBackIsAnErrorOrACountedWarning) {
  const auto path = write_file("backwards.log", odom("0", "100") + odom("1", "101") + odom("2", "104") +
                                                    odom("3", "102.5") + flaser(4, "90") + odom("5", "105"));
  try {
    read_drive(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.message(), "ODOM timestamp 102.5 goes back 1.5 s from line 3 (104); time must not run backwards by more than 1 s");
    EXPECT_THAT(std::string(e.what()), HasSubstr("backwards.log:4: "));
  }
  ReadOptions options;
  options.skip_bad_lines = true;
  const Drive drive = read_drive(path, options);
  EXPECT_EQ(drive.skipped_lines, 2u);
  ASSERT_EQ(drive.warnings.size(), 2u);
  EXPECT_THAT(drive.warnings[1], HasSubstr(":5: FLASER timestamp 90 goes back 14 s from line 3 (104)"));
  ASSERT_EQ(drive.samples.size(), 4u);
  EXPECT_DOUBLE_EQ(drive.samples.back().t, 105.0);

  options.skip_bad_lines = false;
  options.max_time_step_back_s = 20.0;  // the tolerance is an option of the library
  EXPECT_EQ(read_drive(path, options).samples.size(), 5u);  // the ODOM lines
}

TEST(CarmenTime, SharedCorrectedLogsReadWithoutError) {
  // Each of them, as the demo, the evaluation scripts and the CLI tests read them: no option.
  const std::filesystem::path folder = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "drives";
  if (!std::filesystem::exists(folder / "freiburg-campus-corrected.log.gz"))
    GTEST_SKIP() << "shared data absent: " << folder;
  for (const char* name : {"aces-corrected.log.gz", "csail-corrected.log.gz", "freiburg-101-corrected.log.gz",
                           "freiburg-campus-corrected.log.gz", "intel-corrected.log.gz", "mit-csail.clf"}) {
    SCOPED_TRACE(name);
    const Drive drive = read_drive(folder / name);
    EXPECT_EQ(drive.skipped_lines, 0u);
    for (std::size_t i = 1; i < drive.samples.size(); ++i) ASSERT_LE(drive.samples[i - 1].t, drive.samples[i].t) << i;
  }
  // The campus log has no time at all: every timestamp is 0 except those of the scans' poses,
  // which are uninitialised memory (-1290.56 s, 25.23 s, 3.7e-86 s ...).
  const Drive campus = read_drive(folder / "freiburg-campus-corrected.log.gz");
  EXPECT_EQ(campus.samples.front().t, 0.0);
  EXPECT_EQ(campus.samples.back().t, 0.0);
  const Drive intel = read_drive(folder / "intel-corrected.log.gz");
  EXPECT_GT(intel.samples.back().t, 2600.0);
}

}  // namespace
}  // namespace routegraph::drives
