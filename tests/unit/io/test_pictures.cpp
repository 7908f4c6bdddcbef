// SVG and DOT exports.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "io_test_support.hpp"
#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"

namespace routegraph::io {
namespace {

using tinyxml2::XMLElement;

/// A parsed SVG and its top-level groups by id.
struct Svg {
  explicit Svg(const std::string& text) {
    EXPECT_EQ(document.Parse(text.c_str(), text.size()), tinyxml2::XML_SUCCESS)
        << document.ErrorStr() << "\n" << text;
    root = document.RootElement();
    if (!root) return;
    for (XMLElement* g = root->FirstChildElement("g"); g; g = g->NextSiblingElement("g")) groups[g->Attribute("id")] = g;
  }
  int count(const std::string& group, const char* element) const {
    auto it = groups.find(group);
    if (it == groups.end()) return -1;
    int n = 0;
    for (const XMLElement* e = it->second->FirstChildElement(element); e; e = e->NextSiblingElement(element)) ++n;
    return n;
  }
  const XMLElement* first(const std::string& group, const char* element) const {
    auto it = groups.find(group);
    return it == groups.end() ? nullptr : it->second->FirstChildElement(element);
  }
  tinyxml2::XMLDocument document;
  XMLElement* root = nullptr;
  std::map<std::string, XMLElement*> groups;
};

model::Graph square_graph() {
  model::Graph graph;
  graph.name = "sq <&>";
  graph.nodes = {{"a&b", std::nullopt, {0.0, 0.0}, std::nullopt},
                 {"<b>", "Bee \"B\"", {10.0, 0.0}, std::nullopt},
                 {"c", std::nullopt, {10.0, 10.0}, std::nullopt}};
  graph.corridors = {{"ab", "a&b", "<b>", false, 2.0, std::nullopt, {}, std::nullopt, {}},
                     {"bc", "<b>", "c", true, std::nullopt, std::nullopt, {}, std::nullopt, {}},
                     {"ca", "c", "a&b", false, 1.5, 20.0, {{10.0, 10.0}, {0.0, 10.0}, {0.0, 0.0}}, "west", {}}};
  return graph;
}

TEST(Svg, IsWellFormedWithExpectedElements) {
  const model::Graph graph = square_graph();
  SvgOptions options;
  options.pixels_per_metre = 10.0;
  options.margin_m = 2.0;
  const std::string text = write_svg(graph, options);
  Svg svg(text);
  ASSERT_NE(svg.root, nullptr);
  EXPECT_STREQ(svg.root->Name(), "svg");
  EXPECT_STREQ(svg.root->Attribute("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_DOUBLE_EQ(svg.root->DoubleAttribute("width"), 140.0);  // (10 m + 2 * 2 m) * 10 px/m
  EXPECT_DOUBLE_EQ(svg.root->DoubleAttribute("height"), 140.0);
  EXPECT_STREQ(svg.root->FirstChildElement("title")->GetText(), "sq <&>");
  EXPECT_EQ(svg.count("corridors", "polyline"), 3);
  EXPECT_EQ(svg.count("centre-lines", "polyline"), 3);
  EXPECT_EQ(svg.count("oneway-arrows", "path"), 1);
  EXPECT_EQ(svg.count("nodes", "circle"), 3);
  EXPECT_EQ(svg.count("node-labels", "text"), 3);
  EXPECT_EQ(svg.count("junction-angles", "text"), -1) << "off by default";
  // Corridor width to scale, default width for corridors without one.
  const XMLElement* corridor = svg.first("corridors", "polyline");
  EXPECT_DOUBLE_EQ(corridor->DoubleAttribute("stroke-width"), 20.0);
  EXPECT_DOUBLE_EQ(corridor->NextSiblingElement()->DoubleAttribute("stroke-width"), 10.0);
  // North up: a (y = 0) at the bottom, c (y = 10 m) 100 px higher; x = 0 at the margin.
  const XMLElement* a = svg.first("nodes", "circle");
  const XMLElement* c = a->NextSiblingElement()->NextSiblingElement();
  EXPECT_DOUBLE_EQ(a->DoubleAttribute("cx"), 20.0);
  EXPECT_DOUBLE_EQ(a->DoubleAttribute("cy"), 120.0);
  EXPECT_DOUBLE_EQ(c->DoubleAttribute("cy"), 20.0);
  // Escaped text comes back as written.
  EXPECT_STREQ(svg.first("node-labels", "text")->GetText(), "a&b");
  EXPECT_STREQ(a->NextSiblingElement()->FirstChildElement("title")->GetText(), "<b>: Bee \"B\"");
  // Scale bar in metres.
  const XMLElement* bar = svg.groups.count("scale-bar") ? svg.groups["scale-bar"]->FirstChildElement("text") : nullptr;
  ASSERT_NE(bar, nullptr);
  EXPECT_STREQ(bar->GetText(), "2 m");  // the largest 1-2-5 length within a fifth of 14 m
  EXPECT_EQ(write_svg(graph, options), text) << "deterministic";
}

TEST(Svg, JunctionAnglesOnePerJunction) {
  const model::Graph graph = square_graph();
  SvgOptions options;
  options.junction_angles = true;
  options.node_labels = false;
  Svg svg(write_svg(graph, options));
  const model::Topology topology(graph);
  ASSERT_GT(topology.junction_count(), 0u);
  EXPECT_EQ(svg.count("junction-angles", "text"), static_cast<int>(topology.junction_count()));
  EXPECT_EQ(svg.count("node-labels", "text"), -1);
  const XMLElement* label = svg.first("junction-angles", "text");
  EXPECT_NE(std::string(label->GetText()).find("\u00b0"), std::string::npos);
  EXPECT_NE(std::string(label->FirstChildElement("title")->GetText()).find('>'), std::string::npos);
}

TEST(Svg, AutomaticScaleAndDefectiveGraphs) {
  model::Graph graph = square_graph();
  graph.nodes.push_back({"lost", std::nullopt, {std::numeric_limits<double>::quiet_NaN(), 0.0}, std::nullopt});
  graph.corridors.push_back({"dangling", "a&b", "ghost", false, std::nullopt, std::nullopt, {}, std::nullopt, {}});
  const std::string text = write_svg(graph);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  Svg svg(text);
  EXPECT_DOUBLE_EQ(std::max(svg.root->DoubleAttribute("width"), svg.root->DoubleAttribute("height")), 1200.0);
  EXPECT_EQ(svg.count("nodes", "circle"), 3);
  EXPECT_EQ(svg.count("corridors", "polyline"), 3);
  Svg empty(write_svg(model::Graph{}));
  EXPECT_NE(empty.root, nullptr);
  SvgOptions bad;
  bad.pixels_per_metre = -1.0;
  EXPECT_THROW(write_svg(graph, bad), ContractError);
}

TEST(Svg, RandomGraphsGiveWellFormedSvg) {
  testing::RandomGraphs random(5);
  SvgOptions options;
  options.junction_angles = true;
  for (int trial = 0; trial < 100; ++trial) {
    const std::string text = write_svg(random.graph(), options);
    tinyxml2::XMLDocument document;
    ASSERT_EQ(document.Parse(text.c_str(), text.size()), tinyxml2::XML_SUCCESS) << document.ErrorStr() << "\n" << text;
  }
}

TEST(Dot, OneEdgePerDirectedCorridor) {
  const model::Graph graph = square_graph();
  const std::string text = write_dot(graph);
  EXPECT_EQ(text.rfind("digraph \"sq <&>\" {\n", 0), 0u) << text;
  EXPECT_NE(text.find("\"a&b\" -> \"<b>\" [id=\"ab\", label=\"ab\\n10 m, w 2 m\"]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"<b>\" -> \"a&b\" [id=\"ab~\""), std::string::npos);
  EXPECT_NE(text.find("\"<b>\" -> \"c\" [id=\"bc\", label=\"bc\\n10 m\"]"), std::string::npos);
  EXPECT_EQ(text.find("\"c\" -> \"<b>\""), std::string::npos) << "bc is one-way";
  EXPECT_NE(text.find("label=\"ca\\n20 m, w 1.5 m\""), std::string::npos) << "measured length wins";
  EXPECT_NE(text.find("\"c\" [pos=\"10,10!\", label=\"c\"]"), std::string::npos);
  EXPECT_NE(text.find("label=\"<b>\\nBee \\\"B\\\"\""), std::string::npos) << "quotes escaped";
  std::size_t edges = 0;
  for (auto at = text.find(" -> "); at != std::string::npos; at = text.find(" -> ", at + 1)) ++edges;
  EXPECT_EQ(edges, model::Topology(graph).corridors().size());
  EXPECT_EQ(edges, 5u);
  EXPECT_EQ(text.substr(text.size() - 2), "}\n");
}

TEST(Dot, EscapesBackslashesAndQuotesInIds) {
  model::Graph graph;
  graph.nodes = {{"say \"hi\"", std::nullopt, {0.0, 0.0}, std::nullopt}, {"back\\slash", std::nullopt, {1.0, 0.0}, std::nullopt}};
  graph.corridors = {{"c", "say \"hi\"", "back\\slash", true, std::nullopt, std::nullopt, {}, std::nullopt, {}}};
  const std::string text = write_dot(graph);
  EXPECT_NE(text.find("\"say \\\"hi\\\"\" -> \"back\\\\slash\""), std::string::npos) << text;
}

TEST(Svg, OnePanelPerLevelOrOnlyTheOneAsked) {
  model::Graph graph;
  graph.levels = {{"0", 0.0, std::string("Ground")}, {"1", 4.0, std::nullopt}};
  graph.nodes = {{"a0", std::nullopt, {0, 0}, std::string("0")}, {"b0", std::nullopt, {40, 0}, std::string("0")},
                 {"a1", std::nullopt, {0, 0}, std::string("1")}, {"b1", std::nullopt, {0, 20}, std::string("1")}};
  model::Corridor lift;
  lift.id = "lift", lift.from = "a0", lift.to = "a1", lift.measured_length = 4.0;
  lift.vertical = model::VerticalLink{model::VerticalKind::lift, "L1"};
  graph.corridors = {{"c0", "a0", "b0"}, {"c1", "a1", "b1"}, lift};
  const std::string both = write_svg(graph);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(both.c_str()), tinyxml2::XML_SUCCESS) << both;
  EXPECT_NE(both.find("<g id=\"level-0\""), std::string::npos);
  EXPECT_NE(both.find("<g id=\"level-1\""), std::string::npos);
  EXPECT_NE(both.find("level 0 Ground (0 m)"), std::string::npos) << both;
  EXPECT_NE(both.find("id=\"level-1-corridors\""), std::string::npos) << "ids stay unique";
  EXPECT_NE(both.find("lift L1 to 1"), std::string::npos);
  EXPECT_NE(both.find("lift L1 to 0"), std::string::npos);
  SvgOptions only;
  only.level = "1";
  const std::string one = write_svg(graph, only);
  EXPECT_EQ(one.find("level-0"), std::string::npos);
  EXPECT_NE(one.find("<title>c1</title>"), std::string::npos);
  EXPECT_EQ(one.find("<title>c0</title>"), std::string::npos);
  only.level = "7";
  EXPECT_THROW(write_svg(graph, only), ContractError);
  SvgOptions flat;
  flat.level_panels = false;
  EXPECT_EQ(write_svg(graph, flat).find("level-0"), std::string::npos);
  // One level only (a floor label on every node): drawn as before, no panel.
  for (auto& n : graph.nodes) n.level = "0";
  graph.levels.clear();
  graph.corridors.pop_back();
  EXPECT_EQ(write_svg(graph).find("level-0"), std::string::npos);
}

}  // namespace
}  // namespace routegraph::io
