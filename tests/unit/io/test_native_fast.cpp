// The one-pass fast path of the native reader (core/io/src/native_fast.cpp) against the full
// tinyxml2 reader: same graph whenever it accepts, and it steps aside for everything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../../../core/io/src/native_fast.hpp"  // private to routegraph::io: white-box test
#include "io_test_support.hpp"
#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::io {
namespace {

// Accepted by the fast path, and the same graph as the full reader's (compared through the
// deterministic writer, which spells out every field, NaN included).
void expect_fast_equals_full(const std::string& text, const std::string& what) {
  const auto fast = detail::parse_native_fast(text);
  ASSERT_TRUE(fast.has_value()) << what << ": the fast path gave up on\n" << text;
  const model::Graph full = detail::parse_native_full(text, "full.rgx");
  EXPECT_EQ(write_native(*fast), write_native(full)) << what;
  EXPECT_EQ(fast->origin.has_value(), full.origin.has_value()) << what;
}

TEST(NativeFast, RandomGraphsReadAsTheFullReaderReadsThem) {
  testing::RandomGraphs random(777);
  for (int trial = 0; trial < 400; ++trial) {
    model::Graph graph = random.graph();
    if (random.coin()) {  // levels and vertical links too
      graph.levels.push_back({random.any_text(), random.maybe_double(), random.maybe_text()});
      if (!graph.corridors.empty())
        graph.corridors.front().vertical = model::VerticalLink{model::VerticalKind::stairs, random.any_text()};
    }
    expect_fast_equals_full(write_native(graph), "trial " + std::to_string(trial));
    if (::testing::Test::HasFailure()) FAIL() << "trial " << trial;
  }
}

TEST(NativeFast, ReferenceGraphsReadAsTheFullReaderReadsThem) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs")) {
    if (entry.path().extension() != ".rgx") continue;
    const std::string text = read_file(entry.path());
    // Hand-written files may use comments, which the fast path leaves to the full reader.
    if (text.find("<!--") != std::string::npos) continue;
    expect_fast_equals_full(text, entry.path().string());
    ++files;
  }
  EXPECT_GT(files, 3);
}

TEST(NativeFast, AcceptsCommonHandWrittenVariations) {
  expect_fast_equals_full(
      "<?xml version='1.0'?>\n<routegraph version = '1' name=\"a &amp; b\">\n"
      "  <origin lat=\"1.5\" lon=\"-2\"></origin>\n"
      "  <nodes>\n\t<node  id='x' x=\"+1\" y=\" 2 \"\n   level=\"L&#x31;\"/>\r\n  <node id=\"y\" x=\"1e3\" y=\"nan\"></node>\n  </nodes>\n"
      "  <corridors><corridor id=\"c\" from=\"x\" to=\"y\" oneway=\"false\" width=\"2\">\n"
      "    <point x=\"1\" y=\"2\"/><source id=\"osm:way/1\"/></corridor></corridors>\n"
      "</routegraph>\n\n",
      "variations");
  expect_fast_equals_full("<routegraph version=\"1\"/>", "empty graph");
}

// Each of these is either an error or outside the subset: the fast path steps aside, and
// parse_native() answers exactly as the full reader does.
TEST(NativeFast, StepsAsideForAnythingOutsideItsSubset) {
  const std::string nodes = "<nodes><node id=\"a\" x=\"1\" y=\"2\"/></nodes>";
  const std::string cases[] = {
      "<!-- comment --><routegraph version=\"1\">" + nodes + "</routegraph>",
      "<routegraph version=\"1\"><!-- comment -->" + nodes + "</routegraph>",
      "\xef\xbb\xbf<routegraph version=\"1\">" + nodes + "</routegraph>",
      "<!DOCTYPE routegraph><routegraph version=\"1\">" + nodes + "</routegraph>",
      "<routegraph version=\"2\">" + nodes + "</routegraph>",
      "<routegraph version=\"1\" extra=\"x\">" + nodes + "</routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"a\" x=\"one\" y=\"2\"/></nodes></routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"a\" y=\"2\"/></nodes></routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"a\" id=\"b\" x=\"1\" y=\"2\"/></nodes></routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"a<\" x=\"1\" y=\"2\"/></nodes></routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"&foo;\" x=\"1\" y=\"2\"/></nodes></routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"&#x100;\" x=\"1\" y=\"2\"/></nodes></routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"a\" x=\"1\" y=\"2\"/></nodes></corridors>",
      "<routegraph version=\"1\"><nodes>text</nodes></routegraph>",
      "<routegraph version=\"1\"><nodes><![CDATA[ ]]></nodes></routegraph>",
      "<routegraph version=\"1\">" + nodes + nodes + "</routegraph>",
      "<routegraph version=\"1\">" + nodes + "</routegraph><routegraph version=\"1\"/>",
      "<routegraph version=\"1\">" + nodes,
      "<routegraph version=\"1\"><origin lat=\"91\" lon=\"0\"/></routegraph>",
      "<routegraph version=\"1\"><corridors><corridor id=\"c\" from=\"a\" to=\"b\" shaft=\"s\"/></corridors></routegraph>",
      "<routegraph version=\"1\"><corridors><corridor id=\"c\" from=\"a\" to=\"b\" vertical=\"rope\"/></corridors></routegraph>",
      "<routegraph version=\"1\"><nodes><node id=\"a\" x=\"1\" y=\"2\"><point x=\"1\" y=\"1\"/></node></nodes></routegraph>",
      "<routegraph version=\"1\" georeferenced=\"yes\"/>",
      "<graph version=\"1\"/>",
  };
  for (const std::string& text : cases) {
    EXPECT_FALSE(detail::parse_native_fast(text).has_value()) << text;
    std::string full_answer, answer;
    try {
      full_answer = write_native(detail::parse_native_full(text, "x.rgx"));
    } catch (const InputError& error) {
      full_answer = std::string("error: ") + error.what();
    }
    try {
      answer = write_native(parse_native(text, "x.rgx"));
    } catch (const InputError& error) {
      answer = std::string("error: ") + error.what();
    }
    EXPECT_EQ(answer, full_answer) << text;
  }
}

}  // namespace
}  // namespace routegraph::io
