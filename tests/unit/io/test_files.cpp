#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io_test_support.hpp"
#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::io {
namespace {

namespace fs = std::filesystem;

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("routegraph-io-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(directory_, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(directory_, ignored);
  }
  static void put(const fs::path& path, const std::string& content) { std::ofstream(path, std::ios::binary) << content; }
  /// Names in the directory: shows stray temporary files.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path directory_;
};

TEST(Formats, FromPathByExtension) {
  EXPECT_EQ(format_from_path("a/b.rgx"), Format::native);
  EXPECT_EQ(format_from_path("b.XML"), Format::native);
  EXPECT_EQ(format_from_path("b.geojson"), Format::geojson);
  EXPECT_EQ(format_from_path("b.Json"), Format::geojson);
  EXPECT_EQ(format_from_path("b.svg"), Format::svg);
  EXPECT_EQ(format_from_path("b.dot"), Format::dot);
  EXPECT_EQ(format_from_path("b.gv"), Format::dot);
  EXPECT_THROW(format_from_path("b.txt"), ContractError);
  EXPECT_THROW(format_from_path("noextension"), ContractError);
  try {
    format_from_path("dir/map.osm");
  } catch (const ContractError& error) {
    EXPECT_NE(std::string(error.what()).find("dir/map.osm"), std::string::npos);
  }
}

TEST_F(Files, ReadFileReturnsAllBytes) {
  const std::string content("a\0b\r\nc", 6);
  put(directory_ / "x.bin", content);
  EXPECT_EQ(read_file(directory_ / "x.bin"), content);
}

TEST_F(Files, ReadFileMissingOrDirectoryIsInputError) {
  try {
    read_file(directory_ / "missing.rgx");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("missing.rgx"), std::string::npos) << error.what();
  }
  EXPECT_THROW(read_file(directory_), InputError);
  EXPECT_THROW(read_graph(directory_ / "missing.geojson"), InputError);
}

TEST_F(Files, AtomicWriteCreatesAndReplacesWithoutLeftovers) {
  const fs::path target = directory_ / "graph.rgx";
  write_file_atomic(target, "first");
  EXPECT_EQ(read_file(target), "first");
  write_file_atomic(target, "second, longer content");
  EXPECT_EQ(read_file(target), "second, longer content");
  write_file_atomic(target, "");
  EXPECT_EQ(read_file(target), "");
  EXPECT_EQ(listing(), std::vector<std::string>{"graph.rgx"});
}

TEST_F(Files, AtomicWriteGivesNewFilesNormalPermissions) {
  const mode_t old_mask = ::umask(022);
  write_file_atomic(directory_ / "new.rgx", "x");
  ::umask(old_mask);
  struct stat status {};
  ASSERT_EQ(::stat((directory_ / "new.rgx").c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 0777, 0644u);
}

TEST_F(Files, AtomicWriteOntoADirectoryFailsAndLeavesItAlone) {
  const fs::path target = directory_ / "graph.rgx";
  fs::create_directory(target);
  put(target / "inside", "keep");
  try {
    write_file_atomic(target, "content");
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("graph.rgx"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(read_file(target / "inside"), "keep");
  EXPECT_EQ(listing(), std::vector<std::string>{"graph.rgx"});
}

TEST_F(Files, AtomicWriteIntoMissingDirectoryFails) {
  const fs::path target = directory_ / "no" / "such" / "graph.rgx";
  EXPECT_THROW(write_file_atomic(target, "content"), Error);
  EXPECT_FALSE(fs::exists(directory_ / "no"));
}

TEST_F(Files, AtomicWriteBelowAFileFails) {
  put(directory_ / "plain", "keep");
  EXPECT_THROW(write_file_atomic(directory_ / "plain" / "graph.rgx", "content"), Error);
  EXPECT_EQ(read_file(directory_ / "plain"), "keep");
  EXPECT_EQ(listing(), std::vector<std::string>{"plain"});
}

TEST_F(Files, AtomicWriteIntoReadOnlyDirectoryLeavesTargetUntouched) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: directory permissions do not apply";
  const fs::path target = directory_ / "graph.rgx";
  put(target, "original");
  fs::permissions(directory_, fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);
  EXPECT_THROW(write_file_atomic(target, "new"), Error);
  fs::permissions(directory_, fs::perms::owner_all, fs::perm_options::add);
  EXPECT_EQ(read_file(target), "original");
  EXPECT_EQ(listing(), std::vector<std::string>{"graph.rgx"});
}

TEST_F(Files, WriteGraphThatCannotBeSerialisedLeavesTargetUntouched) {
  const fs::path target = directory_ / "graph.geojson";
  put(target, "original");
  model::Graph graph = testing::office_graph();
  graph.origin.reset();
  EXPECT_THROW(write_graph(graph, target), ContractError);  // GeoJSON needs an origin
  EXPECT_EQ(read_file(target), "original");
  EXPECT_THROW(write_graph(graph, directory_ / "graph.txt"), ContractError);
  EXPECT_EQ(listing(), std::vector<std::string>{"graph.geojson"});
}

TEST_F(Files, WriteAndReadGraphDispatchByExtension) {
  const model::Graph graph = testing::office_graph();
  write_graph(graph, directory_ / "office.rgx");
  testing::expect_same_graph(graph, read_graph(directory_ / "office.rgx"));
  write_graph(graph, directory_ / "office.GeoJSON");
  testing::expect_same_graph(graph, read_graph(directory_ / "office.GeoJSON"), 1e-3);
  write_graph(graph, directory_ / "office.svg");
  EXPECT_EQ(read_file(directory_ / "office.svg").rfind("<?xml", 0), 0u);
  write_graph(graph, directory_ / "office.gv");
  EXPECT_EQ(read_file(directory_ / "office.gv").rfind("digraph", 0), 0u);
  EXPECT_THROW(read_graph(directory_ / "office.svg"), ContractError) << "svg is write-only";
  EXPECT_EQ(serialise_graph(graph, Format::native), write_native(graph));
}

TEST_F(Files, ReadGraphErrorsNameThePath) {
  const fs::path bad = directory_ / "broken.rgx";
  put(bad, "<routegraph version=\"1\">\n<nodes>\n<node id=\"a\"/>\n</nodes>\n</routegraph>\n");
  try {
    read_graph(bad);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(bad.string() + ":3: ", 0), 0u) << error.what();
  }
}

TEST(ParseGraph, ByFormat) {
  const model::Graph graph = testing::office_graph();
  EXPECT_EQ(parse_graph(write_native(graph), Format::native, "<stdin>").nodes.size(), 4u);
  EXPECT_EQ(parse_graph(write_geojson(graph), Format::geojson, "<stdin>").corridors.size(), 3u);
  EXPECT_THROW(parse_graph("digraph {}", Format::dot, "<stdin>"), ContractError);
  EXPECT_EQ(format_name(Format::geojson), "graph GeoJSON");
}

}  // namespace
}  // namespace routegraph::io
