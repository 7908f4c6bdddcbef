// io::OutputSet: the outputs of one run replaced together or not at all; stale temporaries.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::io {
namespace {

namespace fs = std::filesystem;

class Outputs : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("routegraph-outputs-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }
  static void put(const fs::path& path, const std::string& content) { std::ofstream(path, std::ios::binary) << content; }
  static std::string get(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(directory_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  /// A PID that was alive a moment ago and is not any more (a reaped child).
  static pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
  }
  fs::path directory_;
};

TEST_F(Outputs, StageWritesNothingVisibleUntilCommit) {
  put(directory_ / "a.txt", "old a");
  OutputSet outputs;
  outputs.stage(directory_ / "a.txt", "new a");
  outputs.stage(directory_ / "b.txt", "new b");
  EXPECT_EQ(outputs.size(), 2u);
  EXPECT_EQ(get(directory_ / "a.txt"), "old a");
  EXPECT_FALSE(fs::exists(directory_ / "b.txt"));
  EXPECT_EQ(listing().size(), 3u);  // a.txt and two hidden temporaries
  outputs.commit();
  EXPECT_TRUE(outputs.empty());
  EXPECT_EQ(get(directory_ / "a.txt"), "new a");
  EXPECT_EQ(get(directory_ / "b.txt"), "new b");
  EXPECT_EQ(listing(), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST_F(Outputs, DestroyingWithoutCommitRemovesTemporariesAndTouchesNothing) {
  put(directory_ / "a.txt", "old a");
  {
    OutputSet outputs;
    outputs.stage(directory_ / "a.txt", "new a");
    outputs.stage(directory_ / "b.txt", "new b");
  }
  EXPECT_EQ(get(directory_ / "a.txt"), "old a");
  EXPECT_EQ(listing(), std::vector<std::string>{"a.txt"});
}

TEST_F(Outputs, AFailingStageLeavesEarlierTargetsUntouched) {
  put(directory_ / "trace.csv", "old trace");
  try {
    OutputSet outputs;
    outputs.stage(directory_ / "trace.csv", "new trace");
    outputs.stage(directory_ / "missing" / "trace.svg", "<svg/>");  // the folder does not exist
    outputs.commit();
    FAIL() << "staging into a missing folder must throw";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("missing/trace.svg"), std::string::npos) << error.what();
  }
  EXPECT_EQ(get(directory_ / "trace.csv"), "old trace");
  EXPECT_EQ(listing(), std::vector<std::string>{"trace.csv"});
}

TEST_F(Outputs, StagingOntoADirectoryFailsAtOnce) {
  fs::create_directories(directory_ / "out.rgx");
  put(directory_ / "report.json", "old report");
  {
    OutputSet outputs;
    outputs.stage(directory_ / "report.json", "new report");
    try {
      outputs.stage(directory_ / "out.rgx", "graph");
      FAIL() << "staging onto a directory must throw";
    } catch (const Error& error) {
      EXPECT_NE(std::string(error.what()).find("it is a directory"), std::string::npos) << error.what();
    }
  }
  EXPECT_EQ(get(directory_ / "report.json"), "old report");
  EXPECT_TRUE(fs::is_directory(directory_ / "out.rgx"));
  EXPECT_EQ(listing(), (std::vector<std::string>{"out.rgx", "report.json"}));
}

TEST_F(Outputs, DiscardRemovesTemporaries) {
  OutputSet outputs;
  outputs.stage(directory_ / "a.txt", "a");
  outputs.discard();
  EXPECT_TRUE(outputs.empty());
  outputs.commit();  // nothing left to do
  EXPECT_TRUE(listing().empty());
}

TEST_F(Outputs, TheSameTargetTwiceKeepsTheLaterContent) {
  OutputSet outputs;
  outputs.stage(directory_ / "a.txt", "first");
  outputs.stage(directory_ / "a.txt", "second");
  EXPECT_EQ(outputs.size(), 1u);
  EXPECT_EQ(listing().size(), 1u);
  outputs.commit();
  EXPECT_EQ(get(directory_ / "a.txt"), "second");
  EXPECT_EQ(listing(), std::vector<std::string>{"a.txt"});
}

TEST_F(Outputs, ARelativeTargetLandsInTheWorkingDirectory) {
  const fs::path before = fs::current_path();
  fs::current_path(directory_);
  {
    OutputSet outputs;
    outputs.stage("plain.txt", "here");
    outputs.commit();
  }
  fs::current_path(before);
  EXPECT_EQ(get(directory_ / "plain.txt"), "here");
  EXPECT_EQ(listing(), std::vector<std::string>{"plain.txt"});
}

TEST_F(Outputs, ACommitRemovesStaleTemporariesOfItsTargetsOnly) {
  const pid_t dead = dead_pid();
  const std::string stale = ".out.csv.tmp-" + std::to_string(dead) + "-123456-0";
  const std::string stale_other_target = ".other.csv.tmp-" + std::to_string(dead) + "-123456-0";
  const std::string alive = ".out.csv.tmp-1-123456-0";  // PID 1 is always alive
  const std::string not_a_temporary = ".out.csv.tmp-notes";
  for (const auto& name : {stale, stale_other_target, alive, not_a_temporary}) put(directory_ / name, "junk");
  OutputSet outputs;
  outputs.stage(directory_ / "out.csv", "new");
  EXPECT_TRUE(fs::exists(directory_ / stale));  // only a successful commit cleans up
  outputs.commit();
  EXPECT_EQ(get(directory_ / "out.csv"), "new");
  EXPECT_FALSE(fs::exists(directory_ / stale));
  EXPECT_TRUE(fs::exists(directory_ / stale_other_target));
  EXPECT_TRUE(fs::exists(directory_ / alive));
  EXPECT_TRUE(fs::exists(directory_ / not_a_temporary));
}

TEST_F(Outputs, AFailedRunLeavesStaleTemporariesAlone) {
  const std::string stale = ".out.csv.tmp-" + std::to_string(dead_pid()) + "-1-2";
  put(directory_ / stale, "junk");
  {
    OutputSet outputs;
    outputs.stage(directory_ / "out.csv", "new");
  }
  EXPECT_TRUE(fs::exists(directory_ / stale));
  EXPECT_FALSE(fs::exists(directory_ / "out.csv"));
}

TEST_F(Outputs, WriteFileAtomicAlsoRemovesStaleTemporaries) {
  const std::string stale = ".graph.rgx.tmp-" + std::to_string(dead_pid()) + "-99-7";
  put(directory_ / stale, std::string(4096, 'x'));
  write_file_atomic(directory_ / "graph.rgx", "<graph/>");
  EXPECT_EQ(listing(), std::vector<std::string>{"graph.rgx"});
}

TEST_F(Outputs, RemoveStaleTemporariesCountsAndSkipsDirectories) {
  const pid_t dead = dead_pid();
  put(directory_ / (".x.txt.tmp-" + std::to_string(dead) + "-1-0"), "a");
  put(directory_ / (".x.txt.tmp-" + std::to_string(dead) + "-1-1"), "b");
  fs::create_directories(directory_ / (".x.txt.tmp-" + std::to_string(dead) + "-1-2"));
  EXPECT_EQ(remove_stale_temporaries(directory_ / "x.txt"), 2u);
  EXPECT_EQ(listing().size(), 1u);
  EXPECT_EQ(remove_stale_temporaries(directory_ / "missing-folder" / "x.txt"), 0u);
}

}  // namespace
}  // namespace routegraph::io
