// map_server YAML + PGM reading: semantics and every bad input with a clear error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "map_writer.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/occupancy/occupancy.hpp"

namespace routegraph::importers {
namespace {

using test::MapWriter;
using ::testing::AllOf;
using ::testing::HasSubstr;

const char* kYaml = "image: m.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

std::string write_pgm(const std::filesystem::path& folder, const std::string& bytes) {
  std::ofstream(folder / "m.pgm", std::ios::binary) << bytes;
  return MapWriter::write_yaml(folder, "m", kYaml);
}

// The message of the InputError thrown by read_occupancy_map (fails the test if none).
std::string read_error(const std::string& yaml) {
  try {
    read_occupancy_map(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << yaml;
  return {};
}

TEST(OccupancyMapReader, P2WithLargeMaxvalAndMapServerSemantics) {
  const auto folder = MapWriter::folder_for("p2");
  // 3 x 2 image, maxval 1000: top row white / grey / black, bottom row black / white / white.
  // occupancy p = (1000 - v) / 1000: 0 -> free, 0.5 -> unknown, 1 -> occupied.
  const std::string yaml = write_pgm(folder, "P2\n# comment\n3 2\n1000\n1000 500 0\n0 1000 1000\n");
  const OccupancyMap map = read_occupancy_map(yaml);
  EXPECT_EQ(map.width, 3);
  EXPECT_EQ(map.height, 2);
  EXPECT_DOUBLE_EQ(map.resolution_m, 0.1);
  EXPECT_DOUBLE_EQ(map.origin.x(), 1.0);
  EXPECT_DOUBLE_EQ(map.origin.y(), 2.0);
  // Row 0 is the bottom row of the image.
  EXPECT_EQ(map.at(0, 0), Cell::occupied);
  EXPECT_EQ(map.at(1, 0), Cell::free);
  EXPECT_EQ(map.at(0, 1), Cell::free);
  EXPECT_EQ(map.at(1, 1), Cell::unknown);
  EXPECT_EQ(map.at(2, 1), Cell::occupied);
  EXPECT_TRUE(map.to_map({0.0, 0.0}).isApprox(model::Vec2(1.0, 2.0)));
}

TEST(OccupancyMapReader, NegateFlipsTheOccupancy) {
  const auto folder = MapWriter::folder_for("negate");
  std::ofstream(folder / "m.pgm", std::ios::binary) << "P5 2 1 255\n" << '\xff' << '\x00';
  std::string text = kYaml;
  text.replace(text.find("negate: 0"), 9, "negate: 1");
  const OccupancyMap map = read_occupancy_map(MapWriter::write_yaml(folder, "m", text));
  EXPECT_EQ(map.at(0, 0), Cell::occupied);  // white is occupied when negated
  EXPECT_EQ(map.at(1, 0), Cell::free);
}

TEST(OccupancyMapReader, SixteenBitP5AndOriginYaw) {
  const auto folder = MapWriter::folder_for("p5-16");
  std::ofstream(folder / "m.pgm", std::ios::binary) << "P5\n2 1\n65535\n" << '\xff' << '\xff' << '\x00' << '\x01';
  std::string text = kYaml;
  text.replace(text.find("[1.0, 2.0, 0.0]"), 15, "[0, 0, 1.5707963267948966]  # quarter turn");
  const OccupancyMap map = read_occupancy_map(MapWriter::write_yaml(folder, "m", text));
  EXPECT_EQ(map.at(0, 0), Cell::free);
  EXPECT_EQ(map.at(1, 0), Cell::occupied);
  EXPECT_TRUE(map.to_map({1.0, 0.0}).isApprox(model::Vec2(0.0, 1.0), 1e-12));
}

TEST(OccupancyMapReader, PgmHeaderLargerThanTheData) {
  const auto folder = MapWriter::folder_for("short");
  const std::string yaml = write_pgm(folder, "P5\n100 100\n255\n" + std::string(50, '\xfe'));
  EXPECT_THAT(read_error(yaml), AllOf(HasSubstr("m.pgm"), HasSubstr("100 x 100"), HasSubstr("only 50 bytes")));
  // Plain pixels take at least 2 bytes each: refused before anything is allocated.
  const std::string ascii = write_pgm(folder, "P2\n3 3\n255\n1 2 3\n");
  EXPECT_THAT(read_error(ascii), AllOf(HasSubstr("m.pgm"), HasSubstr("3 x 3"), HasSubstr("only 7 bytes")));
  const std::string padded = write_pgm(folder, "P2\n3 3\n255\n1 2 3" + std::string(20, ' ') + "\n");
  EXPECT_THAT(read_error(padded), AllOf(HasSubstr("m.pgm"), HasSubstr("9 pixels"), HasSubstr("only 3")));
  // A header of 5000 x 5000 in a small file (refused before 25 MB are allocated), and headers
  // above the cell limit (20000 x 20000: 400 million cells).
  const std::string huge = write_pgm(folder, "P5\n5000 5000\n255\n" + std::string(1000, '\xfe'));
  EXPECT_THAT(read_error(huge), AllOf(HasSubstr("5000 x 5000"), HasSubstr("only 1000 bytes")));
  const std::string wide = write_pgm(folder, "P5\n20000 20000\n255\n" + std::string(1000, '\xfe'));
  EXPECT_THAT(read_error(wide), HasSubstr("above the limit of 100000000 cells"));
  const std::string above = write_pgm(folder, "P5\n100000 100000\n255\n" + std::string(1000, '\xfe'));
  EXPECT_THAT(read_error(above), HasSubstr("above the limit of 100000000 cells"));
}

TEST(OccupancyMapReader, PgmValueAboveMaxvalAndBadMagic) {
  const auto folder = MapWriter::folder_for("maxval");
  EXPECT_THAT(read_error(write_pgm(folder, "P2 2 1 10 5 11")), AllOf(HasSubstr("m.pgm"), HasSubstr("above maxval")));
  EXPECT_THAT(read_error(write_pgm(folder, "P6 2 1 255 abcdef")), AllOf(HasSubstr("m.pgm"), HasSubstr("P5 or P2")));
}

TEST(OccupancyMapReader, MissingKeysAreNamed) {
  const auto folder = MapWriter::folder_for("keys");
  std::ofstream(folder / "m.pgm", std::ios::binary) << "P2 1 1 255 255";
  for (const std::string key : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    std::string text = kYaml;
    const auto at = text.find(key + ":");
    text.erase(at, text.find('\n', at) - at + 1);
    const std::string message = read_error(MapWriter::write_yaml(folder, "m", text));
    EXPECT_THAT(message, AllOf(HasSubstr("m.yaml"), HasSubstr("missing key '" + key + "'"))) << key;
  }
}

TEST(OccupancyMapReader, ResolutionZeroOrNegativeAndMalformedValues) {
  const auto folder = MapWriter::folder_for("resolution");
  std::ofstream(folder / "m.pgm", std::ios::binary) << "P2 1 1 255 255";
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = kYaml;
    text.replace(text.find(from), from.size(), to);
    return read_error(MapWriter::write_yaml(folder, "m", text));
  };
  EXPECT_THAT(with("resolution: 0.1", "resolution: 0"), AllOf(HasSubstr("m.yaml:2"), HasSubstr("resolution must be > 0")));
  EXPECT_THAT(with("resolution: 0.1", "resolution: -0.05"), AllOf(HasSubstr("m.yaml:2"), HasSubstr("resolution must be > 0")));
  EXPECT_THAT(with("resolution: 0.1", "resolution: fine"), HasSubstr("resolution is not a number"));
  EXPECT_THAT(with("[1.0, 2.0, 0.0]", "[1.0, 2.0]"), AllOf(HasSubstr("m.yaml:3"), HasSubstr("three numbers")));
  EXPECT_THAT(with("free_thresh: 0.196", "free_thresh: 1.5"), AllOf(HasSubstr("m.yaml:6"), HasSubstr("[0, 1]")));
}

TEST(OccupancyMapReader, ImageFileMissing) {
  const auto folder = MapWriter::folder_for("noimage");
  EXPECT_THAT(read_error(MapWriter::write_yaml(folder, "m", kYaml)), AllOf(HasSubstr("m.pgm"), HasSubstr("missing")));
  EXPECT_THAT(read_error((folder / "absent.yaml").string()), AllOf(HasSubstr("absent.yaml"), HasSubstr("cannot open")));
}

TEST(OccupancyMapReader, AllOccupiedMap) {
  const std::string yaml = MapWriter(5.0, 5.0).write("walls");
  EXPECT_THAT(read_error(yaml), AllOf(HasSubstr("walls.yaml"), HasSubstr("no free cell")));
}

}  // namespace
}  // namespace routegraph::importers
