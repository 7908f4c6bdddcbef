// gzip detection and truncation; the CSV drive format (reading, writing, errors).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "temp_files.hpp"

namespace routegraph::drives {
namespace {

using ::testing::HasSubstr;
using testing::write_file;

// gzip of 40 lines "ODOM i 0 0 0 0 0 i.5 host i.5", i = 0..39 (1,290 bytes of text).
constexpr unsigned char kGzipLog[] = {
    0x1f, 0x8b, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x03, 0x55, 0xd3, 0x31, 0x6e, 0x03, 0x51,
    0x0c, 0x03, 0xd1, 0xde, 0xa7, 0xf0, 0x09, 0x82, 0x90, 0xf4, 0xda, 0xeb, 0x3e, 0x6d, 0xb0, 0xd7,
    0x70, 0x97, 0x22, 0xb9, 0x3f, 0x02, 0x17, 0x9a, 0xcf, 0x85, 0x1a, 0x01, 0xd3, 0x3d, 0x48, 0xc7,
    0xd7, 0xf1, 0x7d, 0xfd, 0xec, 0xf9, 0xd8, 0xae, 0xaf, 0x9f, 0xdf, 0xbf, 0xf7, 0x72, 0x39, 0xde,
    0x55, 0x55, 0x35, 0x55, 0x53, 0x5d, 0xd5, 0x53, 0x3d, 0x35, 0x55, 0x33, 0x35, 0x53, 0x6f, 0x55,
    0x6f, 0x53, 0x6f, 0x53, 0xb7, 0xaa, 0xdb, 0xd4, 0x6d, 0xea, 0xbd, 0xea, 0x7d, 0xea, 0x7d, 0xea,
    0xa3, 0xea, 0x63, 0xea, 0x63, 0xea, 0x5e, 0x75, 0x9f, 0xba, 0x4f, 0x7d, 0x56, 0x7d, 0x4e, 0x7d,
    0xa2, 0xd1, 0x58, 0x42, 0x4b, 0x8b, 0xeb, 0xe4, 0xb5, 0xc0, 0x10, 0x53, 0x93, 0x09, 0x33, 0x81,
    0xa6, 0x56, 0x13, 0x6c, 0xc2, 0x4d, 0x0d, 0x27, 0xe4, 0x04, 0x9d, 0xda, 0x4e, 0xe0, 0x09, 0x3d,
    0x35, 0x9f, 0xf0, 0x13, 0x80, 0x6a, 0x41, 0x41, 0x28, 0x0c, 0xd5, 0x88, 0x42, 0x51, 0x30, 0xaa,
    0x1d, 0x05, 0xa4, 0x90, 0x74, 0x4b, 0x1a, 0x49, 0x23, 0xe9, 0x96, 0x34, 0x92, 0x5e, 0xb7, 0x77,
    0x3a, 0xbe, 0x75, 0x7d, 0x48, 0xba, 0x25, 0x8d, 0xa4, 0x91, 0x74, 0x4b, 0x1a, 0x49, 0x23, 0xe9,
    0x96, 0x34, 0x92, 0x46, 0xd2, 0x2d, 0x69, 0x24, 0x8d, 0xa4, 0x5b, 0xd2, 0x48, 0x1a, 0x49, 0xb7,
    0xa4, 0x91, 0x34, 0x92, 0x6e, 0x49, 0x23, 0x69, 0x24, 0xd3, 0x92, 0x41, 0x32, 0x48, 0xa6, 0x25,
    0x83, 0x64, 0x90, 0x4c, 0x4b, 0x06, 0xc9, 0xac, 0x47, 0x3e, 0x7d, 0xf2, 0x7a, 0x65, 0x24, 0xd3,
    0x92, 0x41, 0x32, 0x48, 0xa6, 0x25, 0x83, 0x64, 0x90, 0x4c, 0x4b, 0x06, 0xc9, 0x20, 0x99, 0x96,
    0x0c, 0x92, 0x41, 0x32, 0x2d, 0x19, 0x24, 0x83, 0x64, 0x5a, 0x32, 0x48, 0xbe, 0xb7, 0xcb, 0x3f,
    0x96, 0xb2, 0x27, 0xc9, 0x0a, 0x05, 0x00, 0x00};

std::string_view gzip_bytes(std::size_t count = sizeof kGzipLog) {
  return {reinterpret_cast<const char*>(kGzipLog), count};
}

TEST(GzipReader, ReadsCompressedLogWhateverItsName) {
  for (const char* name : {"drive.log.gz", "drive.dat"}) {
    const Drive drive = read_drive(write_file(name, gzip_bytes()));
    ASSERT_EQ(drive.samples.size(), 40u) << name;
    EXPECT_DOUBLE_EQ(drive.samples.back().x, 39.0);
    EXPECT_DOUBLE_EQ(drive.samples.back().t, 39.5);
    EXPECT_DOUBLE_EQ(drive.driven_distance(), 39.0);
  }
}

TEST(GzipReader, TruncatedStreamIsAnInputErrorEvenWhenSkipping) {
  const auto path = write_file("cut.log.gz", gzip_bytes(150));
  ReadOptions options;
  options.skip_bad_lines = true;  // truncation is not a bad line: never skipped
  try {
    read_drive(path, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_THAT(e.message(), HasSubstr("truncated gzip"));
  }
}

TEST(CsvDrive, ReadsEmptyRangesAsNoReturn) {
  const auto path = write_file("drive.csv",
                               "# written by hand\n t , x,y,theta,left,right\n"
                               "0,0,0,0,,\n0.5, 1.5 ,0,0,0.75,\n1,3,0.5,0.1,,1.25\n\n");
  const Drive drive = read_drive(path);
  EXPECT_EQ(drive.pose_source, PoseSource::csv);
  ASSERT_EQ(drive.samples.size(), 3u);
  EXPECT_FALSE(drive.samples[0].left);
  EXPECT_FALSE(drive.samples[0].right);
  EXPECT_EQ(drive.samples[1].left, 0.75);
  EXPECT_FALSE(drive.samples[1].right);
  EXPECT_FALSE(drive.samples[2].left);
  EXPECT_EQ(drive.samples[2].right, 1.25);
  EXPECT_DOUBLE_EQ(drive.samples[1].x, 1.5);
  EXPECT_DOUBLE_EQ(drive.samples[2].theta, 0.1);
  EXPECT_DOUBLE_EQ(drive.driven_distance(), 1.5 + std::hypot(1.5, 0.5));
}

TEST(CsvDrive, WriteThenReadIsExact) {
  Drive drive;
  drive.source = "made";
  drive.samples = {{0.0, 0.1, -0.2, 0.3, 1.0 / 3.0, std::nullopt},
                   {1e-3, 1e6 + 0.125, 2.0 / 7.0, -3.0, std::nullopt, std::nullopt},
                   {2.0, 5, 6, 7, 0.5, 12.25}};
  std::ostringstream text;
  write_csv(drive, text);
  EXPECT_THAT(text.str(), ::testing::StartsWith("t,x,y,theta,left,right\n0,0.1,-0.2,0.3,"));
  EXPECT_THAT(text.str(), HasSubstr("\n2,5,6,7,0.5,12.25\n"));
  const auto path = testing::temp_path("round.csv");
  write_csv(drive, path);
  const Drive back = read_drive(path);
  ASSERT_EQ(back.samples.size(), drive.samples.size());
  for (std::size_t i = 0; i < drive.samples.size(); ++i) {
    const Sample &a = drive.samples[i], &b = back.samples[i];
    EXPECT_EQ(a.t, b.t);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.theta, b.theta);
    EXPECT_EQ(a.left, b.left);
    EXPECT_EQ(a.right, b.right);
  }
}

TEST(CsvDrive, FormatIsSniffedFromTheHeaderForOtherNames) {
  const Drive drive = read_drive(write_file("drive.txt", "t,x,y,theta,left,right\n1,2,3,4,,\n"));
  EXPECT_EQ(drive.pose_source, PoseSource::csv);
  ReadOptions options;
  options.format = DriveFormat::csv;
  EXPECT_EQ(read_drive(write_file("forced.log", "t,x,y,theta,left,right\n1,2,3,4,,\n"), options)
                .samples.size(),
            1u);
}

void expect_csv_error(const std::string& text, std::optional<int> line, const std::string& what) {
  try {
    read_drive(write_file("bad.csv", text));
    ADD_FAILURE() << "expected InputError for: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(what));
  }
}

TEST(CsvDrive, MalformedLinesAreInputErrors) {
  expect_csv_error("x,y\n1,2\n", 1, "expected the CSV drive header");
  expect_csv_error("t,x,y,theta,left,right\n1,2,3,4,5\n", 2, "expected 6 fields");
  expect_csv_error("t,x,y,theta,left,right\n1,2,3,4,,\n2,nan,3,4,,\n", 3, "finite numbers");
  expect_csv_error("t,x,y,theta,left,right\n1,2,3,4,-1,\n", 2, "positive numbers");
  expect_csv_error("t,x,y,theta,left,right\n2,2,3,4,,\n1,2,3,4,,\n", 3, "time goes backwards");
  expect_csv_error("t,x,y,theta,left,right\n", std::nullopt, "holds no samples");
}

TEST(CsvDrive, SkippingKeepsTheGoodLines) {
  ReadOptions options;
  options.skip_bad_lines = true;
  const Drive drive =
      read_drive(write_file("mixed.csv", "t,x,y,theta,left,right\n1,2,3,4,,\noops\n2,3,3,4,1,1\n"), options);
  EXPECT_EQ(drive.samples.size(), 2u);
  EXPECT_EQ(drive.skipped_lines, 1u);
  ASSERT_EQ(drive.warnings.size(), 1u);
  EXPECT_THAT(drive.warnings[0], HasSubstr("mixed.csv:3: expected 6 fields"));
}

}  // namespace
}  // namespace routegraph::drives
