// IndoorGML navigation networks: the FJK-Haus sample (skipped if absent), small fixtures for
// curves, levels, reverse twins and UTM, and bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/importers/indoorgml.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph {
namespace {

using importers::IndoorGmlOptions;
using importers::parse_indoorgml_network;
using model::Vec2;

const std::filesystem::path fjk = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "indoorgml" / "fjk-haus.gml";

std::string state(const std::string& id, const std::string& pos, const std::string& name = "") {
  return "<stateMember><State gml:id=\"" + id + "\">" + (name.empty() ? "" : "<gml:name>" + name + "</gml:name>") +
         "<geometry><gml:Point><gml:pos>" + pos + "</gml:pos></gml:Point></geometry></State></stateMember>\n";
}

std::string transition(const std::string& id, const std::string& from, const std::string& to, const std::string& curve) {
  return "<transitionMember><Transition gml:id=\"" + id + "\"><weight>1</weight><connects xlink:href=\"#" + from +
         "\"/><connects xlink:href=\"#" + to + "\"/>" +
         (curve.empty() ? "" : "<geometry><gml:LineString>" + curve + "</gml:LineString></geometry>") +
         "</Transition></transitionMember>\n";
}

std::string document(const std::string& states, const std::string& transitions, const std::string& srs = "") {
  return "<?xml version=\"1.0\"?>\n<IndoorFeatures xmlns:gml=\"http://www.opengis.net/gml/3.2\" "
         "xmlns:xlink=\"http://www.w3.org/1999/xlink\" xmlns=\"http://www.opengis.net/indoorgml/1.0/core\">\n"
         "<multiLayeredGraph><MultiLayeredGraph gml:id=\"MG\"><spaceLayers><spaceLayerMember><SpaceLayer gml:id=\"L\"" +
         (srs.empty() ? "" : " srsName=\"" + srs + "\"") + ">\n<nodes gml:id=\"N\">\n" + states +
         "</nodes>\n<edges gml:id=\"E\">\n" + transitions +
         "</edges></SpaceLayer></spaceLayerMember></spaceLayers></MultiLayeredGraph></multiLayeredGraph>\n"
         "</IndoorFeatures>\n";
}

// Three rooms on a ground floor and one upstairs, with a stair transition.
std::string small_building(const std::string& srs = "") {
  return document(state("A", "1000.5 2000.5 0", "Hall") + state("B", "1010.5 2000.5 0.2", "Office") +
                      state("C", "1010.5 2010.5 0", "Kitchen") + state("U", "1002.5 2003.5 3"),
                  // AB: the curve stops short of both states; BA runs back along it.
                  transition("AB", "A", "B", "<gml:pos>1001.5 2000.5 0</gml:pos><gml:pos>1009.5 2000.5 0</gml:pos>") +
                      transition("BA", "B", "A", "<gml:pos>1009.5 2000.5 0</gml:pos><gml:pos>1001.5 2000.5 0</gml:pos>") +
                      // BC: drawn from C to B, as a posList.
                      transition("BC", "B", "C", "<gml:posList srsDimension=\"3\">1010.5 2010.5 0 1010.5 2000.5 0</gml:posList>") +
                      transition("AU", "A", "U", ""),
                  srs);
}

importers::IndoorGmlLines lines_of(const std::string& text, const IndoorGmlOptions& options = {}) {
  return importers::indoorgml_lines(parse_indoorgml_network(text, "fixture.gml"), "fixture.gml", options);
}

TEST(IndoorGml, SmallBuildingLines) {
  const auto network = parse_indoorgml_network(small_building(), "fixture.gml");
  EXPECT_EQ(network.states.size(), 4u);
  EXPECT_EQ(network.transitions.size(), 4u);
  EXPECT_TRUE(network.three_d);
  EXPECT_EQ(network.states[0].name, "Hall");
  EXPECT_EQ(network.transitions[1].from, "B");

  const auto out = lines_of(small_building());
  EXPECT_EQ(out.offset, Vec2(1000, 2000));  // bounding-box minimum, whole metres
  EXPECT_EQ(out.merged_reverse, 1u);
  ASSERT_EQ(out.lines.size(), 3u);
  const auto& ab = out.lines[0];
  EXPECT_EQ(ab.id, "indoorgml:AB+BA:A-B");
  EXPECT_EQ(ab.name, "Hall - Office");
  // The states' points are added where the curve stops short.
  ASSERT_EQ(ab.points.size(), 4u);
  EXPECT_EQ(ab.points.front(), Vec2(0.5, 0.5));
  EXPECT_EQ(ab.points.back(), Vec2(10.5, 0.5));
  EXPECT_FALSE(ab.oneway);
  // Levels by z: {0, 0.2, 0} share level 0, 3 is level 1.
  ASSERT_EQ(out.level_heights.size(), 2u);
  EXPECT_NEAR(out.level_heights[1], 3.0, 1e-12);
  EXPECT_EQ(ab.level, "0");
  // BC was drawn from C: turned round to run from B.
  const auto& bc = out.lines[1];
  ASSERT_EQ(bc.points.size(), 2u);
  EXPECT_EQ(bc.points.front(), Vec2(10.5, 0.5));
  // The stair has no curve (state points only) and no level.
  const auto& stair = out.lines[2];
  EXPECT_EQ(stair.points.size(), 2u);
  EXPECT_FALSE(stair.level);

  IndoorGmlOptions upstairs_first;
  upstairs_first.lowest_level = -1;
  upstairs_first.only_level = "-1";
  upstairs_first.merge_reverse_pairs = false;
  const auto ground = lines_of(small_building(), upstairs_first);
  EXPECT_EQ(ground.lines.size(), 3u);  // AB, BA, BC: the stair leaves the level
  upstairs_first.only_level = "7";
  EXPECT_THROW(lines_of(small_building(), upstairs_first), InputError);
}

TEST(IndoorGml, UtmSrsNameGeoReferences) {
  // ETRS89 / UTM 32N, near Karlsruhe.
  const std::string text =
      document(state("A", "445536 5444906 0") + state("B", "445636 5444906 0"),
               transition("AB", "A", "B", "<gml:pos>445536 5444906 0</gml:pos><gml:pos>445636 5444906 0</gml:pos>"),
               "urn:ogc:def:crs:EPSG::25832");
  const auto out = lines_of(text);
  ASSERT_TRUE(out.origin);
  EXPECT_NEAR(out.origin->lat, 49.15, 0.05);
  EXPECT_NEAR(out.origin->lon, 8.2, 0.1);
  ASSERT_EQ(out.lines.size(), 1u);
  // 100 m of easting: 100 m / 0.9996-ish scale, turned by the grid convergence (< 1 degree).
  const Vec2 d = out.lines[0].points.back() - out.lines[0].points.front();
  EXPECT_NEAR(d.norm(), 100.0, 0.1);
  EXPECT_LT(std::abs(d.y()), 2.0);
}

std::string error_of(const std::string& text) {
  try {
    lines_of(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(IndoorGml, BadFilesAreInputErrors) {
  const std::string whole = small_building();
  const std::string truncated = error_of(whole.substr(0, whole.size() / 2));
  EXPECT_EQ(truncated.rfind("fixture.gml:", 0), 0u) << truncated;
  const std::string unknown = error_of(document(state("A", "0 0 0"), transition("T9", "A", "Nowhere", "")));
  EXPECT_NE(unknown.find("Transition T9"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown State 'Nowhere'"), std::string::npos) << unknown;
  EXPECT_NE(error_of(document("", "")).find("no navigation network"), std::string::npos);
  EXPECT_NE(error_of("<?xml version=\"1.0\"?><CityModel/>").find("not IndoorFeatures"), std::string::npos);
  EXPECT_NE(error_of(document(state("A", "0 x 0"), "")).find("bad coordinate 'x'"), std::string::npos);
  EXPECT_NE(error_of(document(state("A", "0 0 0") + state("A", "1 1 0"), "")).find("duplicate State"), std::string::npos);
  EXPECT_NE(error_of(document(state("A", "0 0 0"), "")).find("no transitions"), std::string::npos);
  EXPECT_THROW(importers::read_indoorgml_network("/nonexistent.gml"), InputError);
}

TEST(IndoorGml, FjkHausBuildsAValidGraph) {
  if (!std::filesystem::exists(fjk)) GTEST_SKIP() << "shared data absent: " << fjk;
  const auto network = importers::read_indoorgml_network(fjk);
  EXPECT_EQ(network.states.size(), 14u);
  EXPECT_EQ(network.transitions.size(), 30u);
  EXPECT_FALSE(network.srs_name);
  const auto out = importers::indoorgml_lines(network, fjk.string());
  EXPECT_EQ(out.merged_reverse, 15u);  // every passage is listed once per direction
  EXPECT_EQ(out.lines.size(), 15u);
  ASSERT_EQ(out.level_heights.size(), 3u);
  EXPECT_NEAR(out.level_heights[0], -2.02, 1e-9);
  EXPECT_NEAR(out.level_heights[1], 0.66, 1e-9);
  EXPECT_NEAR(out.level_heights[2], 3.44, 1e-9);
  for (const auto& line : out.lines) {
    EXPECT_GE(line.points.size(), 2u) << line.id;
    for (const Vec2& p : line.points) EXPECT_TRUE(p.x() >= 0 && p.x() < 100 && p.y() >= 0 && p.y() < 100) << line.id;
  }
  importers::BuildReport report;
  const model::Graph graph = importers::build_graph(out.lines, {}, &report);
  EXPECT_GE(graph.nodes.size(), 3u);
  EXPECT_FALSE(graph.corridors.empty());
  EXPECT_FALSE(validation::validate(graph).has_errors());
  // One floor at a time (the floors overlap in the plane).
  IndoorGmlOptions ground;
  ground.only_level = "1";
  const auto floor = importers::indoorgml_lines(network, fjk.string(), ground);
  EXPECT_LT(floor.lines.size(), out.lines.size());
  for (const auto& line : floor.lines) EXPECT_EQ(line.level, "1");
  EXPECT_FALSE(validation::validate(importers::build_graph(floor.lines)).has_errors());
}

}  // namespace
}  // namespace routegraph
