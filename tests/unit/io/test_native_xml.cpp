#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io_test_support.hpp"
#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::io {
namespace {

using testing::expect_same_graph;
using ::testing::HasSubstr;

TEST(NativeXml, DocsExampleReadsAndWritesBackByteIdentical) {
  const std::string example = testing::docs_example("xml");
  ASSERT_FALSE(example.empty()) << "docs/format.md has no ```xml example";
  const model::Graph graph = parse_native(example, "format.md");
  EXPECT_EQ(graph.name, "office");
  ASSERT_TRUE(graph.origin);
  EXPECT_DOUBLE_EQ(graph.origin->lat, 30.3863);
  ASSERT_EQ(graph.nodes.size(), 2u);
  EXPECT_EQ(graph.nodes[0].name, "Lobby");
  EXPECT_EQ(graph.nodes[0].level, "1");
  EXPECT_EQ(graph.nodes[1].position, model::Vec2(42.5, 0.0));
  ASSERT_EQ(graph.corridors.size(), 1u);
  const model::Corridor& main = graph.corridors[0];
  EXPECT_TRUE(main.oneway);
  EXPECT_EQ(main.width, 2.4);
  EXPECT_EQ(main.measured_length, 43.0);
  EXPECT_EQ(main.geometry.size(), 3u);
  EXPECT_EQ(main.provenance, std::vector<std::string>{"osm:way/123"});
  EXPECT_EQ(write_native(graph), example);
}

TEST(NativeXml, HandMadeGraphRoundTripsExactly) {
  const model::Graph graph = testing::office_graph();
  const std::string text = write_native(graph);
  const model::Graph back = parse_native(text, "office.rgx");
  expect_same_graph(graph, back);
  EXPECT_EQ(write_native(back), text);
  // Special characters are escaped, not written raw.
  EXPECT_NE(text.find("name=\"office &amp; &lt;annex&gt;\""), std::string::npos) << text;
  EXPECT_NE(text.find("Lobby &quot;main&quot;"), std::string::npos);
  EXPECT_NE(text.find("Stair&apos;s top"), std::string::npos);
}

TEST(NativeXml, LevelsAndVerticalLinksRoundTrip) {
  model::Graph graph;
  graph.levels.push_back({"0", 0.0, std::string("Ground floor")});
  graph.levels.push_back({"1", 4.5, std::nullopt});
  graph.nodes.push_back({"a", std::nullopt, {1.0, 2.0}, std::string("0")});
  graph.nodes.push_back({"b", std::nullopt, {1.0, 2.0}, std::string("1")});
  model::Corridor lift;
  lift.id = "lift-a";
  lift.from = "a";
  lift.to = "b";
  lift.vertical = model::VerticalLink{model::VerticalKind::lift, "L1"};
  graph.corridors.push_back(lift);
  const std::string text = write_native(graph);
  EXPECT_NE(text.find("<level id=\"1\" elevation=\"4.5\"/>"), std::string::npos) << text;
  EXPECT_NE(text.find("vertical=\"lift\" shaft=\"L1\""), std::string::npos) << text;
  const model::Graph back = parse_native(text, "levels.rgx");
  ASSERT_EQ(back.levels.size(), 2u);
  EXPECT_EQ(back.levels[0].name, "Ground floor");
  EXPECT_EQ(back.levels[1].elevation, 4.5);
  ASSERT_TRUE(back.corridors[0].vertical);
  EXPECT_EQ(back.corridors[0].vertical->kind, model::VerticalKind::lift);
  EXPECT_EQ(back.corridors[0].vertical->shaft, "L1");
  EXPECT_EQ(write_native(back), text);
}

TEST(NativeXml, DefaultsAreOmittedAndOrderIsFixed) {
  model::Graph graph;
  graph.nodes.push_back({"a", std::nullopt, {1.0, 2.0}, std::nullopt});
  graph.corridors.push_back({"c", "a", "a", false, std::nullopt, std::nullopt, {}, std::nullopt, {}});
  EXPECT_EQ(write_native(graph),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<routegraph version=\"1\">\n"
            "  <nodes>\n"
            "    <node id=\"a\" x=\"1\" y=\"2\"/>\n"
            "  </nodes>\n"
            "  <corridors>\n"
            "    <corridor id=\"c\" from=\"a\" to=\"a\"/>\n"
            "  </corridors>\n"
            "</routegraph>\n");
  EXPECT_EQ(write_native(model::Graph{}),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routegraph version=\"1\">\n  <nodes/>\n  <corridors/>\n"
            "</routegraph>\n");
}

TEST(NativeXml, ShortestNumbersReadBackExactly) {
  model::Graph graph;
  graph.nodes.push_back({"a", std::nullopt, {0.1, 1.0 / 3.0}, std::nullopt});
  const std::string text = write_native(graph);
  EXPECT_NE(text.find("x=\"0.1\" y=\"0.3333333333333333\""), std::string::npos) << text;
  EXPECT_EQ(parse_native(text, "t").nodes[0].position.y(), 1.0 / 3.0);
}

// Property: for random graphs (hostile text, any double incl. NaN/inf/subnormal, optional
// fields, dangling references) read(write(g)) == g and write(read(write(g))) == write(g).
TEST(NativeXml, RandomGraphsRoundTripByteIdentical) {
  testing::RandomGraphs random(20240611);
  for (int trial = 0; trial < 400; ++trial) {
    const model::Graph graph = random.graph();
    const std::string text = write_native(graph);
    model::Graph back;
    ASSERT_NO_THROW(back = parse_native(text, "random.rgx")) << text;
    ASSERT_EQ(write_native(back), text) << "trial " << trial;
    expect_same_graph(graph, back);
    if (::testing::Test::HasFailure()) FAIL() << "trial " << trial << ":\n" << text;
  }
}

TEST(NativeXml, KeepsDefectsForValidation) {
  const model::Graph graph = parse_native(R"(<routegraph version="1">
  <nodes>
    <node id="a" x="nan" y="inf"/>
    <node id="a" x="-inf" y="+2.5"/>
  </nodes>
  <corridors>
    <corridor id="c" from="a" to="ghost"/>
    <corridor id="c" from="a" to="a" width="-1"/>
  </corridors>
</routegraph>)", "defects.rgx");
  ASSERT_EQ(graph.nodes.size(), 2u);
  EXPECT_TRUE(std::isnan(graph.nodes[0].position.x()));
  EXPECT_TRUE(std::isinf(graph.nodes[0].position.y()));
  EXPECT_EQ(graph.nodes[1].position.y(), 2.5);
  ASSERT_EQ(graph.corridors.size(), 2u);
  EXPECT_EQ(graph.corridors[0].to, "ghost");
  EXPECT_EQ(graph.corridors[1].width, -1.0);
}

TEST(NativeXml, OriginMakesTheGraphGeoreferenced) {
  const model::Graph graph =
      parse_native(R"(<routegraph version="1"><origin lat="1" lon="2" alt="3.5"/></routegraph>)", "o.rgx");
  ASSERT_TRUE(graph.origin);
  EXPECT_EQ(graph.origin->alt, 3.5);
  EXPECT_NE(write_native(graph).find("georeferenced=\"true\""), std::string::npos);  // written beside it
  // The attribute is read for compatibility: beside an origin, or "false", it changes nothing...
  EXPECT_TRUE(parse_native(R"(<routegraph version="1" georeferenced="true"><origin lat="1" lon="2"/></routegraph>)", "o.rgx").origin);
  EXPECT_FALSE(parse_native(R"(<routegraph version="1" georeferenced="false"/>)", "l.rgx").origin);
  // ... declared without an origin, the file contradicts itself: refused, naming file and line.
  try {
    parse_native("<routegraph version=\"1\"\n georeferenced=\"true\"/>", "g.rgx");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("g.rgx:1"));
    EXPECT_THAT(e.what(), HasSubstr("no <origin>"));
  }
}

TEST(NativeXml, AcceptsCommentsDeclarationAndEmptySections) {
  const model::Graph graph = parse_native(
      "<?xml version=\"1.0\"?>\n<!-- made by hand -->\n<routegraph version=\"1\">\n  <!-- none yet -->\n"
      "  <corridors></corridors>\n</routegraph>\n",
      "c.rgx");
  EXPECT_TRUE(graph.nodes.empty());
  EXPECT_TRUE(graph.corridors.empty());
}

struct BadInput {
  const char* name;
  std::string text;
  int line;             // expected line in the error
  const char* message;  // expected part of what()
};

void PrintTo(const BadInput& input, std::ostream* out) { *out << input.name; }

class NativeXmlBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(NativeXmlBadInput, IsAnInputErrorNamingFileAndLine) {
  const BadInput& input = GetParam();
  try {
    parse_native(input.text, "bad.rgx");
    FAIL() << "no error for " << input.name;
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.source(), "bad.rgx");
    EXPECT_EQ(error.line(), input.line) << what;
    EXPECT_EQ(what.rfind("bad.rgx:" + std::to_string(input.line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(input.message), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

const std::string kHead = "<?xml version=\"1.0\"?>\n<routegraph version=\"1\">\n";  // lines 1-2

INSTANTIATE_TEST_SUITE_P(
    Cases, NativeXmlBadInput,
    ::testing::Values(
        BadInput{"empty", "", 1, "empty"}, BadInput{"blank", "  \n\n", 1, "empty"},
        BadInput{"truncated", kHead + "  <nodes>\n    <node id=\"a\" x=\"1\" y=", 4, "truncated"},
        BadInput{"truncated_after_tag", kHead + "  <nodes>\n", 3, ""},
        BadInput{"binary_nul", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), 3, "binary"},
        BadInput{"binary_garbage", "\x01\x02\xff\xfe garbage {{ ]]", 1, ""},
        BadInput{"wrong_root", "<?xml version=\"1.0\"?>\n\n<osm version=\"0.6\"/>", 3, "root element is <osm>"},
        BadInput{"missing_version", "<routegraph name=\"x\">\n</routegraph>", 1, "missing required attribute 'version'"},
        BadInput{"newer_version", "\n<routegraph version=\"2\"/>", 2, "newer"},
        BadInput{"bad_version", "<routegraph version=\"one\"/>", 1, "unsupported version 'one'"},
        BadInput{"missing_x", kHead + "<nodes>\n<node id=\"a\" y=\"1\"/>\n</nodes></routegraph>", 4,
                 "node 'a': missing required attribute 'x'"},
        BadInput{"missing_node_id", kHead + "<nodes>\n\n<node x=\"0\" y=\"1\"/>\n</nodes></routegraph>", 5,
                 "missing required attribute 'id'"},
        BadInput{"missing_to", kHead + "<corridors>\n<corridor id=\"c\" from=\"a\"/>\n</corridors></routegraph>", 4,
                 "corridor 'c': missing required attribute 'to'"},
        BadInput{"text_number", kHead + "<nodes>\n<node id=\"a\" x=\"abc\" y=\"1\"/>\n</nodes></routegraph>", 4,
                 "attribute 'x' is not a number: 'abc'"},
        BadInput{"number_with_unit", kHead + "<nodes><node id=\"a\" x=\"1\" y=\"2m\"/></nodes></routegraph>", 3,
                 "'y' is not a number"},
        BadInput{"empty_number", kHead + "<corridors><corridor id=\"c\" from=\"a\" to=\"b\" width=\"\"/></corridors></routegraph>",
                 3, "'width' is not a number"},
        BadInput{"hex_number", kHead + "<nodes><node id=\"a\" x=\"0x10\" y=\"2\"/></nodes></routegraph>", 3, "not a number"},
        BadInput{"point_number", kHead + "<corridors><corridor id=\"c\" from=\"a\" to=\"b\">\n<point x=\"1\" y=\"z\"/>"
                                         "</corridor></corridors></routegraph>", 4, "'y' is not a number"},
        BadInput{"unknown_element", kHead + "<nodes>\n<nod id=\"a\" x=\"1\" y=\"1\"/></nodes></routegraph>", 4,
                 "unknown element <nod>"},
        BadInput{"unknown_section", kHead + "<edges/></routegraph>", 3, "unknown element <edges>"},
        BadInput{"unknown_attribute", kHead + "<nodes>\n<node id=\"a\" x=\"1\" y=\"1\"\n z=\"3\"/></nodes></routegraph>",
                 5, "unknown attribute 'z'"},
        BadInput{"unknown_root_attribute", "<routegraph version=\"1\" nmae=\"x\"/>", 1, "unknown attribute 'nmae'"},
        BadInput{"child_of_node", kHead + "<nodes><node id=\"a\" x=\"1\" y=\"1\">\n<point x=\"1\" y=\"1\"/></node></nodes></routegraph>",
                 4, "unknown element <point>"},
        BadInput{"text_content", kHead + "<nodes>\nhello\n</nodes></routegraph>", 4, "unexpected text"},
        BadInput{"two_origins", kHead + "<origin lat=\"1\" lon=\"2\"/>\n<origin lat=\"1\" lon=\"2\"/></routegraph>", 4,
                 "more than one <origin>"},
        BadInput{"origin_lat_range", kHead + "\n<origin lat=\"91\" lon=\"2\"/></routegraph>", 4, "out of range"},
        BadInput{"origin_lon_range", kHead + "<origin lat=\"1\" lon=\"-180.5\"/></routegraph>", 3, "out of range"},
        BadInput{"origin_nan", kHead + "<origin lat=\"nan\" lon=\"2\"/></routegraph>", 3, "out of range"},
        BadInput{"origin_missing_lon", kHead + "<origin lat=\"1\"/></routegraph>", 3, "missing required attribute 'lon'"},
        BadInput{"bad_vertical", kHead + "<corridors>\n<corridor id=\"c\" from=\"a\" to=\"b\" vertical=\"rope\"/></corridors></routegraph>",
                 4, "vertical=\"rope\" is not one of lift, stairs, ramp, escalator"},
        BadInput{"shaft_without_vertical", kHead + "<corridors><corridor id=\"c\" from=\"a\" to=\"b\" shaft=\"L1\"/></corridors></routegraph>",
                 3, "shaft= without vertical="},
        BadInput{"two_level_sections", kHead + "<levels/>\n<levels/></routegraph>", 4, "more than one <levels>"},
        BadInput{"bad_oneway", kHead + "<corridors><corridor id=\"c\" from=\"a\" to=\"b\" oneway=\"yes\"/></corridors></routegraph>",
                 3, "'oneway' must be 'true' or 'false'"},
        BadInput{"two_node_sections", kHead + "<nodes/>\n<nodes/></routegraph>", 4, "more than one <nodes>"},
        BadInput{"second_root", "<routegraph version=\"1\"/>\n<routegraph version=\"1\"/>", 2, "second top-level element"},
        BadInput{"mismatched_tag", kHead + "<nodes>\n</corridors>\n</routegraph>", 3, "does not match"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace routegraph::io
