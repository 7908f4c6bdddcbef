// The incremental (line by line) reader gives the samples of the whole-file reader.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "routegraph/drives/incremental.hpp"
#include "routegraph/drives/reader.hpp"
#include "routegraph/error.hpp"
#include "temp_files.hpp"

namespace routegraph::drives {
namespace {

using testing::write_file;

std::vector<Sample> feed(const std::string& text, const ReadOptions& options = {}, std::vector<std::size_t>* after = nullptr) {
  IncrementalReader reader("<test>", options);
  std::vector<Sample> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    reader.add_line(line, out);
    if (after) after->push_back(out.size());
  }
  reader.finish(out);
  return out;
}

void expect_same(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].t, b[i].t);
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
    EXPECT_EQ(a[i].left, b[i].left);
    EXPECT_EQ(a[i].right, b[i].right);
  }
}

const char* kCsv = "# a drive\nt,x,y,theta,left,right\n0,0,0,0,1,1.5\n0.5,0.4,0,0,,1.5\n\n1,0.8,0.1,0.05,1.1,\n";

TEST(IncrementalReader, CsvSamplesArriveWithTheirLineAndEqualTheFileReader) {
  std::vector<std::size_t> after;
  const auto samples = feed(kCsv, {}, &after);
  EXPECT_EQ(after, (std::vector<std::size_t>{0, 0, 1, 2, 2, 3}));
  expect_same(samples, read_drive(write_file("d.csv", kCsv)).samples);
}

TEST(IncrementalReader, CarmenOdomWaitsForTheNextLaserLine) {
  const std::string log =
      "PARAM robot_front_laser_max 50\n"
      "ODOM 0 0 0 0 0 0 10.0 host 10.0\n"
      "FLASER 3 1 2 3 0 0 0 0 0 0 10.1 host 10.1\n"
      "ODOM 1 0 0 0 0 0 10.2 host 10.2\n"
      "ODOM 2 0 0 0 0 0 10.3 host 10.3\n"
      "FLASER 3 4 5 6 0 0 0 0 0 0 10.35 host 10.35\n"
      "ODOM 3 0 0 0 0 0 10.4 host 10.4\n";
  std::vector<std::size_t> after;
  const auto samples = feed(log, {}, &after);
  EXPECT_EQ(after, (std::vector<std::size_t>{0, 0, 1, 1, 1, 3, 3}));  // the last one comes with finish()
  expect_same(samples, read_drive(write_file("d.log", log)).samples);
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[1].right, 1.0);  // 10.2 is nearer 10.1 than 10.35
  EXPECT_EQ(samples[2].right, 4.0);
}

TEST(IncrementalReader, CarmenLaserOnlyLogsGiveASampleAtOnce) {
  const std::string log = "FLASER 3 1 2 3 0 0 0 5 0 0 1.0 host 1.0\nFLASER 3 1 2 3 0 0 0 6 0 0 2.0 host 2.0\n";
  std::vector<std::size_t> after;
  const auto samples = feed(log, {}, &after);
  EXPECT_EQ(after, (std::vector<std::size_t>{1, 2}));
  expect_same(samples, read_drive(write_file("d.log", log)).samples);
}

TEST(IncrementalReader, MalformedLinesNameTheSourceAndLine) {
  try {
    feed("t,x,y,theta,left,right\n0,0,0,0,,\n1,zero,0,0,,\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "<test>");
    EXPECT_EQ(e.line(), 3);
  }
  ReadOptions skip;
  skip.skip_bad_lines = true;
  EXPECT_EQ(feed("t,x,y,theta,left,right\n0,0,0,0,,\n1,zero,0,0,,\n2,1,0,0,,\n", skip).size(), 2u);
}

TEST(IncrementalReader, WrittenCarmenLogFedLineByLineEqualsTheFileReader) {
  // A CARMEN log (laser lines only) written by the library itself.
  Drive drive;
  for (int i = 0; i < 200; ++i) drive.samples.push_back(Sample{i * 0.1, i * 0.08, 0.01 * i, 0.001 * i, 1.2, std::nullopt});
  std::ostringstream carmen;
  write_carmen(drive, carmen, 37);
  expect_same(feed(carmen.str()), read_drive(write_file("sim.log", carmen.str())).samples);
}

}  // namespace
}  // namespace routegraph::drives
