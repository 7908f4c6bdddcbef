// IndoorGML navigation networks: the FJK-Haus sample (skipped if absent), small fixtures for
// curves, levels, reverse twins and UTM, and bad files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"
#include "routegraph/model/graph.hpp"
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
  const model::Graph graph = importers::build_graph(out.lines).graph;
  EXPECT_GE(graph.nodes.size(), 3u);
  EXPECT_FALSE(graph.corridors.empty());
  EXPECT_FALSE(validation::validate(graph).has_errors());
  // One floor at a time (the floors overlap in the plane).
  IndoorGmlOptions ground;
  ground.only_level = "1";
  const auto floor = importers::indoorgml_lines(network, fjk.string(), ground);
  EXPECT_LT(floor.lines.size(), out.lines.size());
  for (const auto& line : floor.lines) EXPECT_EQ(line.level, "1");
  EXPECT_FALSE(validation::validate(importers::build_graph(floor.lines).graph).has_errors());
}

}  // namespace
}  // namespace routegraph

// --- the graph as authored (indoorgml_graph) -------------------------------------------------

namespace routegraph {
namespace {

using importers::indoorgml_graph;

std::string pos3(double x, double y, double z) {
  return "<gml:pos>" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "</gml:pos>";
}

// Like PNU building 201 (OGC executable test suite): three floors at z = 0, 20, 40; each
// Transition listed as T and T-REVERSE. Floor 0 has a corridor W-E and a diagonal pair that
// cross in the plan between States (one crossing within the floor, at (30, 4)); floor 1's corridor runs
// S-N across floor 0's in the plan, floor 2's runs W-E on top of floor 0's (crossings across
// floors); an elevator (type="elevator", aligned) joins floors 0-1-2, stairs floors 0-1.
std::string pnu_like() {
  std::string states, transitions;
  auto both = [&](const std::string& id, const std::string& a, const std::string& b, const std::string& curve,
                  const std::string& reverse) {
    transitions += transition(id, a, b, curve) + transition(id + "-REVERSE", b, a, reverse);
  };
  auto st = [&](const std::string& id, double x, double y, double z, const std::string& type = "") {
    states += "<stateMember><State gml:id=\"" + id + "\">" +
              (type.empty() ? "<gml:description/>" : "<gml:description>type=\"" + type + "\":</gml:description>") +
              "<gml:name>" + id + "</gml:name><geometry><gml:Point><gml:pos>" + std::to_string(x) + " " +
              std::to_string(y) + " " + std::to_string(z) + "</gml:pos></gml:Point></geometry></State></stateMember>\n";
  };
  auto line = [&](double x1, double y1, double z1, double x2, double y2, double z2) { return pos3(x1, y1, z1) + pos3(x2, y2, z2); };
  // Floor 0 (z 0): the corridor LIFT0 - W0 - STAIR0 - NW0 - E0; the diagonals SW0 - NE0 and
  // NW0 - SE0 cross at (30, 4), where no State is.
  st("W0", 0, 10, 0), st("E0", 40, 10, 0), st("SW0", 20, 0, 0), st("NE0", 40, 8, 0);
  st("NW0", 20, 8, 0), st("SE0", 40, 0, 0), st("LIFT0", 0, 0, 0, "elevator"), st("STAIR0", 10, 10, 0, "stair");
  both("T1", "W0", "STAIR0", line(0, 10, 0, 10, 10, 0), line(10, 10, 0, 0, 10, 0));
  both("T2", "STAIR0", "NW0", line(10, 10, 0, 20, 8, 0), line(20, 8, 0, 10, 10, 0));
  both("T3", "NW0", "E0", line(20, 8, 0, 40, 10, 0), line(40, 10, 0, 20, 8, 0));
  both("T4", "SW0", "NE0", line(20, 0, 0, 40, 8, 0), line(40, 8, 0, 20, 0, 0));
  both("T5", "NW0", "SE0", line(20, 8, 0, 40, 0, 0), line(40, 0, 0, 20, 8, 0));
  both("T6", "LIFT0", "W0", line(0, 0, 0, 0, 10, 0), line(0, 10, 0, 0, 0, 0));
  // Floor 1 (z 20): S1 - N1 along x = 25, crossing floor 0's corridor and diagonals in the plan.
  st("S1", 25, -5, 20), st("N1", 25, 15, 20), st("LIFT1", 0, 0, 20, "elevator"), st("STAIR1", 10, 12, 20, "stair");
  both("T7", "S1", "N1", line(25, -5, 20, 25, 15, 20), line(25, 15, 20, 25, -5, 20));
  both("T8", "LIFT1", "S1", line(0, 0, 20, 25, -5, 20), line(25, -5, 20, 0, 0, 20));
  both("T9", "STAIR1", "N1", line(10, 12, 20, 25, 15, 20), line(25, 15, 20, 10, 12, 20));
  // Floor 2 (z 40): on top of floor 0's corridor.
  st("W2", 5, 10, 40), st("E2", 35, 10, 40), st("LIFT2", 0, 0, 40, "elevator");
  both("T10", "W2", "E2", line(5, 10, 40, 35, 10, 40), line(35, 10, 40, 5, 10, 40));
  both("T11", "LIFT2", "W2", line(0, 0, 40, 5, 10, 40), line(5, 10, 40, 0, 0, 40));
  // Vertical: the elevator 0-1, 1-2 (a point in the plan); stairs 0-1 (2 m sideways).
  both("T12", "LIFT0", "LIFT1", line(0, 0, 0, 0, 0, 20), line(0, 0, 20, 0, 0, 0));
  both("T13", "LIFT1", "LIFT2", line(0, 0, 20, 0, 0, 40), line(0, 0, 40, 0, 0, 20));
  both("T14", "STAIR0", "STAIR1", line(10, 10, 0, 10, 12, 20), line(10, 12, 20, 10, 10, 0));
  return document(states, transitions);
}

const model::Corridor* corridor_of(const model::Graph& g, const std::string& id) { return g.find_corridor(id); }

TEST(IndoorGmlGraph, PnuLikeBuildingImportsAsAuthoredWithoutInventedCrossings) {
  const auto network = parse_indoorgml_network(pnu_like(), "pnu-like.gml");
  ASSERT_EQ(network.states.size(), 15u);
  ASSERT_EQ(network.transitions.size(), 28u);
  const auto out = indoorgml_graph(network, "pnu-like.gml");
  const model::Graph& g = out.graph;
  EXPECT_EQ(out.crossings, 0u);
  EXPECT_EQ(out.merged_reverse, 14u);
  EXPECT_EQ(g.nodes.size(), network.states.size()) << "every node is a State, none invented";
  EXPECT_EQ(g.corridors.size(), 14u);
  for (const auto& n : g.nodes) EXPECT_NE(network.states.end(), std::find_if(network.states.begin(), network.states.end(), [&](const auto& s) { return s.id == n.id; }));
  // Levels from z: 0, 20, 40 -> "0", "1", "2" with those elevations.
  ASSERT_EQ(g.levels.size(), 3u);
  EXPECT_EQ(g.levels[2].id, "2");
  EXPECT_EQ(g.levels[1].elevation, 20.0);
  EXPECT_EQ(g.find_node("N1")->level, "1");
  // Reverse pairs: one two-way corridor, provenance of both.
  const model::Corridor* t1 = corridor_of(g, "T1");
  ASSERT_NE(t1, nullptr);
  EXPECT_FALSE(t1->oneway);
  EXPECT_EQ(t1->provenance, (std::vector<std::string>{"indoorgml:T1", "indoorgml:T1-REVERSE"}));
  EXPECT_EQ(corridor_of(g, "T1-REVERSE"), nullptr);
  // Vertical links: kinds from the States' type="..." descriptions, one shaft per lift.
  EXPECT_EQ(out.vertical_links, 3u);
  ASSERT_TRUE(corridor_of(g, "T12")->vertical);
  EXPECT_EQ(corridor_of(g, "T12")->vertical->kind, model::VerticalKind::lift);
  EXPECT_EQ(corridor_of(g, "T12")->vertical->shaft, corridor_of(g, "T13")->vertical->shaft);
  EXPECT_EQ(corridor_of(g, "T12")->vertical->shaft, "lift-1");
  EXPECT_NEAR(*corridor_of(g, "T12")->measured_length, 20.0, 1e-9);
  EXPECT_EQ(corridor_of(g, "T14")->vertical->kind, model::VerticalKind::stairs);
  EXPECT_NEAR(*corridor_of(g, "T14")->measured_length, std::hypot(2.0, 20.0), 1e-9);
  EXPECT_FALSE(corridor_of(g, "T7")->vertical);
  // Valid, no crossing reported within a floor other than the authored T4/T5 pair.
  const auto report = validation::validate(g);
  EXPECT_FALSE(report.has_errors());
  std::size_t crossing_warnings = 0;
  for (const auto& issue : report.issues) crossing_warnings += issue.check_id == "geometry.crossing_without_node";
  EXPECT_EQ(crossing_warnings, 1u) << "T4 x T5 on floor 0 only; floors never cross each other";

  // On request: nodes where one floor's Transitions cross, never across floors.
  IndoorGmlOptions noded;
  noded.node_crossings = true;
  const auto with = indoorgml_graph(network, "pnu-like.gml", noded);
  EXPECT_EQ(with.crossings, 1u);
  const model::Node* x1 = with.graph.find_node("x1");
  ASSERT_NE(x1, nullptr);
  EXPECT_EQ(x1->level, "0");
  // (30, 4) in the file; the local frame starts at the States' bounding-box minimum (0, -5).
  EXPECT_NEAR((x1->position - Vec2(30, 9)).norm(), 0.0, 1e-9);
  EXPECT_EQ(with.graph.corridors.size(), 16u);
  ASSERT_NE(with.graph.find_corridor("T4/2"), nullptr);
  EXPECT_EQ(with.graph.find_corridor("T4/2")->from, "x1");
  EXPECT_FALSE(validation::validate(with.graph).has_errors());
  // One level.
  IndoorGmlOptions upper;
  upper.only_level = "1";
  const auto one = indoorgml_graph(network, "pnu-like.gml", upper);
  EXPECT_EQ(one.graph.nodes.size(), 4u);
  EXPECT_EQ(one.graph.corridors.size(), 3u);
  EXPECT_EQ(one.vertical_links, 0u);
}

TEST(IndoorGmlGraph, ThreeLevelFixtureKeepsItsLevelsLiftAndStairs) {
  const std::filesystem::path file = std::filesystem::path(ROUTEGRAPH_SOURCE_DIR) / "tests/fixtures/levels/three-level-building.gml";
  const auto out = importers::read_indoorgml_graph(file);
  const model::Graph& g = out.graph;
  ASSERT_EQ(g.levels.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(g.levels[k].id, std::to_string(k));
    EXPECT_EQ(g.levels[k].elevation, 4.0 * k);
  }
  EXPECT_EQ(g.nodes.size(), 12u);
  EXPECT_EQ(g.corridors.size(), 15u);
  EXPECT_EQ(out.merged_reverse, 15u);
  EXPECT_EQ(out.vertical_links, 3u);
  for (const char* id : {"V-L1-01", "V-L1-12"}) {
    const model::Corridor* lift = g.find_corridor(id);
    ASSERT_TRUE(lift && lift->vertical) << id;
    EXPECT_EQ(lift->vertical->kind, model::VerticalKind::lift);
    EXPECT_EQ(lift->vertical->shaft, "L1") << "the lift cells' gml:name";
    EXPECT_NEAR(*lift->measured_length, 4.0, 1e-12);
    EXPECT_TRUE(lift->geometry.empty());
  }
  const model::Corridor* stairs = g.find_corridor("V-S1-01");
  ASSERT_TRUE(stairs && stairs->vertical);
  EXPECT_EQ(stairs->vertical->kind, model::VerticalKind::stairs);
  EXPECT_EQ(stairs->vertical->shaft, "S1");
  EXPECT_EQ(g.find_node("ne0")->level, "0") << "from the State's own storey=";
  EXPECT_EQ(g.find_node("ne1")->level, "1");
  EXPECT_EQ(g.find_node("se2")->level, "2") << "from its cell's storey=";
  EXPECT_EQ(g.find_node("sw1")->position, Vec2(0, 0));
  EXPECT_EQ(g.find_node("ne2")->position, Vec2(40, 20));
  const auto report = validation::validate(g);
  EXPECT_FALSE(report.has_errors());
  for (const auto& issue : report.issues) EXPECT_NE(issue.check_id.rfind("levels.", 0), 0u) << issue.message;
  EXPECT_NEAR(model::total_length(g), 3 * 120.0 + 3 * 4.0, 1e-9);
}

TEST(IndoorGmlGraph, LevelsFromCellLevelAndStoreyAndKindsFromCellClass) {
  // IndoorGML 2.0-style cell levels and storey= descriptions win over z.
  const std::string cells =
      "<primalSpaceFeatures><PrimalSpaceFeatures gml:id=\"P\">"
      "<cellSpaceMember><CellSpace gml:id=\"CA\"><level>G</level></CellSpace></cellSpaceMember>"
      "<cellSpaceMember><CellSpace gml:id=\"CB\"><gml:description>storey=\"G\":</gml:description></CellSpace></cellSpaceMember>"
      "<cellSpaceMember><TransitionSpace gml:id=\"CU\"><gml:name>Lift A</gml:name><class>1050</class><function>elevator</function><level>U</level></TransitionSpace></cellSpaceMember>"
      "<cellSpaceMember><TransitionSpace gml:id=\"CD\"><gml:name>Lift A</gml:name><function>elevator</function><level>G</level></TransitionSpace></cellSpaceMember>"
      "</PrimalSpaceFeatures></primalSpaceFeatures>";
  auto dual = [](const std::string& id, const std::string& pos, const std::string& cell) {
    return "<stateMember><State gml:id=\"" + id + "\"><duality xlink:href=\"#" + cell +
           "\"/><geometry><gml:Point><gml:pos>" + pos + "</gml:pos></gml:Point></geometry></State></stateMember>\n";
  };
  std::string text = document(dual("A", "0 0 0", "CA") + dual("B", "10 0 3", "CB") + dual("D", "10 5 0", "CD") +
                                  dual("U", "10.05 5 3", "CU"),
                              transition("AB", "A", "B", "") + transition("BD", "B", "D", "") + transition("DU", "D", "U", ""));
  text.replace(text.find("<multiLayeredGraph>"), 0, cells);
  const auto out = indoorgml_graph(parse_indoorgml_network(text, "cells.gml"), "cells.gml");
  EXPECT_EQ(out.graph.find_node("A")->level, "G");
  EXPECT_EQ(out.graph.find_node("B")->level, "G") << "storey= beats its z of 3";
  EXPECT_EQ(out.graph.find_node("U")->level, "U");
  const model::Corridor* lift = out.graph.find_corridor("DU");
  ASSERT_TRUE(lift && lift->vertical);
  EXPECT_EQ(lift->vertical->kind, model::VerticalKind::lift) << "function elevator";
  EXPECT_EQ(lift->vertical->shaft, "Lift A");
  EXPECT_FALSE(out.graph.find_corridor("AB")->vertical);
}

importers::IndoorNetwork network_of_fjk() { return importers::read_indoorgml_network(fjk); }

TEST(IndoorGmlGraph, FjkHausAsAuthored) {
  if (!std::filesystem::exists(fjk)) GTEST_SKIP() << "shared data absent: " << fjk;
  const auto out = importers::read_indoorgml_graph(fjk);
  const model::Graph& g = out.graph;
  EXPECT_EQ(g.nodes.size(), 14u) << "the 14 States, nothing invented";
  EXPECT_EQ(out.merged_reverse, 15u);
  EXPECT_EQ(g.corridors.size(), 15u);
  EXPECT_EQ(out.crossings, 0u);
  ASSERT_EQ(g.levels.size(), 3u);
  EXPECT_NEAR(*g.levels[0].elevation, -2.02, 1e-9);
  EXPECT_FALSE(validation::validate(g).has_errors());
  std::cout << "fjk-haus as authored: " << g.nodes.size() << " nodes, " << g.corridors.size() << " corridors, "
            << model::total_length(g) << " m, " << out.vertical_links << " vertical links\n";
  for (const auto& c : g.corridors)
    if (c.vertical) std::cout << "  " << c.id << " " << model::to_string(c.vertical->kind) << " " << c.vertical->shaft << "\n";
  for (const auto& level : g.levels) {
    IndoorGmlOptions one;
    one.only_level = level.id;
    const auto floor = importers::indoorgml_graph(network_of_fjk(), fjk.string(), one);
    std::cout << "  level " << level.id << ": " << floor.graph.nodes.size() << " nodes, " << floor.graph.corridors.size()
              << " corridors, " << model::total_length(floor.graph) << " m\n";
  }
}

}  // namespace
}  // namespace routegraph
