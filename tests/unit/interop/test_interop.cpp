// core/interop: every export of the three-level building, round trips through Nav2 and RMF,
// polylines split into nodes, the lint rules, and the readers' errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include "routegraph/interop/interop.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::interop {
namespace {

using Json = nlohmann::json;

model::Graph building() {
  return io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/tests/fixtures/levels/three-level-building.rgx");
}

/// The InputError's message of reading `text`, or "no error".
std::string read_error(model::Graph (*read)(std::string_view, const std::string&), const std::string& text,
                       const std::string& source) {
  try {
    read(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string lint_text(const model::Graph& graph, Target target, const ExportOptions& options = {}) {
  std::string text;
  for (const LintIssue& issue : lint(graph, target, options)) text += issue.element + ": " + issue.message + "\n";
  return text;
}

// The fixture as the brief describes it, so that a change to it shows here first.
TEST(ThreeLevelBuilding, FixtureIsTheDescribedBuilding) {
  const model::Graph g = building();
  ASSERT_EQ(g.levels.size(), 3u);
  EXPECT_EQ(*g.levels[2].elevation, 8.0);
  EXPECT_EQ(g.nodes.size(), 12u);
  EXPECT_EQ(g.corridors.size(), 15u);
  EXPECT_DOUBLE_EQ(model::total_length(g), 376.0);  // 360 m of floors, lifts 2 x 4 m, stairs 8 m
  EXPECT_EQ(g.find_corridor("L1-1-2")->vertical->shaft, "L1");
  EXPECT_EQ(g.find_corridor("S1-0-1")->vertical->kind, model::VerticalKind::stairs);
}

TEST(ThreeLevelBuilding, EveryTargetPassesItsLintAndWrites) {
  const model::Graph g = building();
  for (Target target : targets()) {
    SCOPED_TRACE(to_string(target));
    EXPECT_EQ(lint_text(g, target), "");
    EXPECT_FALSE(export_graph(g, target).empty());
  }
  EXPECT_EQ(export_notes(g, Target::rmf).size(), 1u);  // the stairs
  EXPECT_TRUE(export_notes(g, Target::nav2).empty());
}

TEST(Nav2, DocumentFollowsTheLoaderRules) {
  ExportOptions options;
  options.nav2.speed_limit_percent = 100.0;
  const std::string text = export_graph(building(), Target::nav2, options);
  const Json doc = Json::parse(text);
  std::size_t points = 0, edges = 0;
  std::set<unsigned> ids;
  for (const Json& f : doc["features"]) {
    const Json& p = f["properties"];
    ASSERT_TRUE(p["id"].is_number_unsigned());
    EXPECT_LT(p["id"].get<unsigned>(), 65536u);
    EXPECT_TRUE(ids.insert(p["id"].get<unsigned>()).second) << "ids are shared by nodes and edges";
    if (f["geometry"]["type"] == "Point") {
      ++points;
      EXPECT_EQ(p["frame"], "map");
    } else {
      ++edges;
      EXPECT_EQ(f["geometry"]["type"], "MultiLineString");
      EXPECT_EQ(f["geometry"]["coordinates"][0].size(), 2u);
      EXPECT_TRUE(p["cost"].is_number_float());
      EXPECT_TRUE(p["overridable"].is_boolean());
      EXPECT_TRUE(p["metadata"]["speed_limit"].is_number_float());
      if (p["metadata"].contains("width")) EXPECT_TRUE(p["metadata"]["width"].is_number_float());
    }
  }
  EXPECT_EQ(points, 12u);
  EXPECT_EQ(edges, 30u);  // every corridor two-way: two directed edges each
  // Floats are written as floats: "2.0", never "2" (Nav2's plugins read floats).
  EXPECT_NE(text.find("\"width\": 2.0"), std::string::npos);
  EXPECT_NE(text.find("\"speed_limit\": 100.0"), std::string::npos);
  EXPECT_EQ(text.find("\"width\": 2,"), std::string::npos);
}

TEST(Nav2, FrameAndTurnPenalty) {
  ExportOptions options;
  options.nav2.frame = "building";
  options.nav2.turn_penalty_m = 5.0;
  const Json doc = Json::parse(export_graph(building(), Target::nav2, options));
  std::map<std::string, double> cost;  // "start>end" -> cost
  std::map<unsigned, std::string> name;
  for (const Json& f : doc["features"])
    if (f["geometry"]["type"] == "Point") {
      EXPECT_EQ(f["properties"]["frame"], "building");
      name[f["properties"]["id"]] = f["properties"]["metadata"]["routegraph_id"];
    }
  for (const Json& f : doc["features"])
    if (f["geometry"]["type"] != "Point")
      cost[name[f["properties"]["startid"]] + ">" + name[f["properties"]["endid"]]] = f["properties"]["cost"];
  EXPECT_DOUBLE_EQ(cost["f0-sw>f0-se"], 45.0);  // f0-sw is a junction (two corridors and the lift)
  EXPECT_DOUBLE_EQ(cost["f0-se>f0-sw"], 40.0);  // f0-se has two corridors: no penalty
}

// `unleveled`: the level a node without one comes back on (RMF puts every vertex on a level).
void expect_same_graph(const model::Graph& a, const model::Graph& b, const std::set<std::string>& dropped = {},
                       bool vertical_widths = true, std::optional<std::string> unleveled = std::nullopt) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (const model::Node& n : a.nodes) {
    const model::Node* m = b.find_node(n.id);
    ASSERT_NE(m, nullptr) << n.id;
    EXPECT_NEAR((m->position - n.position).norm(), 0.0, 1e-9) << n.id;
    EXPECT_EQ(m->level, n.level ? n.level : unleveled) << n.id;
  }
  EXPECT_EQ(a.corridors.size(), b.corridors.size() + dropped.size());
  for (const model::Corridor& c : a.corridors) {
    const model::Corridor* d = b.find_corridor(c.id);
    if (dropped.count(c.id)) {
      EXPECT_EQ(d, nullptr) << c.id;
      continue;
    }
    ASSERT_NE(d, nullptr) << c.id;
    EXPECT_EQ(d->from, c.from) << c.id;
    EXPECT_EQ(d->to, c.to) << c.id;
    EXPECT_EQ(d->oneway, c.oneway) << c.id;
    EXPECT_NEAR(model::corridor_length(b, *d), model::corridor_length(a, c), 1e-9) << c.id;
    if (!c.vertical || vertical_widths) EXPECT_EQ(d->width, c.width) << c.id;
    ASSERT_EQ(d->vertical.has_value(), c.vertical.has_value()) << c.id;
    if (c.vertical) {
      EXPECT_EQ(d->vertical->kind, c.vertical->kind);
      EXPECT_EQ(d->vertical->shaft, c.vertical->shaft);
    }
  }
  for (const model::Level& level : a.levels) {
    const model::Level* l = b.find_level(level.id);
    ASSERT_NE(l, nullptr) << level.id;
    EXPECT_EQ(l->elevation, level.elevation) << level.id;
  }
}

TEST(Nav2, RoundTripKeepsIdsLengthsLevelsAndVerticalLinks) {
  const model::Graph g = building();
  const model::Graph back = read_nav2(export_graph(g, Target::nav2), "building.geojson");
  expect_same_graph(g, back);
  EXPECT_DOUBLE_EQ(model::total_length(back), model::total_length(g));
  EXPECT_EQ(back.name, g.name);
  ASSERT_TRUE(back.origin.has_value());
}

model::Graph bent_graph() {
  model::Graph g;
  g.nodes = {{"a", std::nullopt, {0, 0}, std::nullopt}, {"b", std::nullopt, {10, 0}, std::nullopt},
             {"c", std::nullopt, {10, 10}, std::nullopt}};
  model::Corridor bent{"ab", "a", "b", false, 1.5, std::nullopt, {{0, 0}, {5, 3}, {8, -2}, {10, 0}}, std::nullopt, {}, std::nullopt};
  model::Corridor one{"bc", "b", "c", true, std::nullopt, std::nullopt, {}, std::nullopt, {}, std::nullopt};
  model::Corridor loop{"cc", "c", "c", false, std::nullopt, std::nullopt, {{10, 10}, {12, 12}, {8, 12}, {10, 10}},
                       std::nullopt, {}, std::nullopt};
  g.corridors = {bent, one, loop};
  return g;
}

TEST(Nav2, PolylinesBecomeNodesAndComeBack) {
  const model::Graph g = bent_graph();
  const Json doc = Json::parse(export_graph(g, Target::nav2));
  std::size_t points = 0, edges = 0;
  for (const Json& f : doc["features"]) (f["geometry"]["type"] == "Point" ? points : edges)++;
  EXPECT_EQ(points, 3u + 2u + 2u);     // nodes and the bends of ab and cc
  EXPECT_EQ(edges, 3u * 2 + 1 + 3u * 2);  // ab both ways, bc one way, cc both ways
  const model::Graph back = read_nav2(doc.dump(), "bent.geojson");
  expect_same_graph(g, back);
  EXPECT_EQ(back.find_corridor("ab")->geometry, g.corridors[0].geometry);
  EXPECT_TRUE(back.find_corridor("bc")->oneway);
}

TEST(Nav2, ReadsGraphsOfOtherTools) {
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0.0, 0.0]}, "properties": {"id": 0, "frame": "map"}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [3.0, 4.0]}, "properties": {"id": 1}},
    {"type": "Feature", "geometry": {"type": "Point", "coordinates": [3.0, 0.0]}, "properties": {"id": 2}},
    {"type": "Feature", "geometry": {"type": "MultiLineString"}, "properties": {"id": 3, "startid": 0, "endid": 1, "cost": 5.0}},
    {"type": "Feature", "geometry": {"type": "MultiLineString"}, "properties": {"id": 4, "startid": 1, "endid": 0, "cost": 5.0}},
    {"type": "Feature", "geometry": {"type": "MultiLineString"}, "properties": {"id": 5, "startid": 1, "endid": 2, "cost": 4.0,
      "metadata": {"width": 1.5}}}]})";
  const model::Graph g = read_nav2(text, "sample.geojson");
  ASSERT_EQ(g.nodes.size(), 3u);
  EXPECT_EQ(g.nodes[1].id, "n1");
  ASSERT_EQ(g.corridors.size(), 2u);
  EXPECT_EQ(g.corridors[0].id, "e3");
  EXPECT_FALSE(g.corridors[0].oneway);
  EXPECT_TRUE(g.corridors[1].oneway);
  EXPECT_EQ(g.corridors[1].width, 1.5);
}

TEST(Nav2, ReaderErrorsNameTheFeature) {
  const auto message = [](const std::string& text) { return read_error(read_nav2, text, "bad.geojson"); };
  EXPECT_NE(message("{").find("bad.geojson: invalid JSON"), std::string::npos);
  EXPECT_NE(message(R"({"features": [{"geometry": {"type": "Point", "coordinates": [0, 0]}, "properties": {"id": 0}},
    {"geometry": {"type": "LineString"}, "properties": {"id": 1, "startid": 0, "endid": 7}}]})")
                .find("feature #1 (edge 1): endid 7 is not a node"),
            std::string::npos);
  EXPECT_NE(message(R"({"features": [{"geometry": {"type": "Point", "coordinates": [0, 0]}, "properties": {"id": -1}}]})")
                .find("property \"id\" is not an unsigned integer"),
            std::string::npos);
}

TEST(Nav2, LintRefusesMoreThan65536Ids) {
  model::Graph g;
  g.nodes = {{"a", std::nullopt, {0, 0}, std::nullopt}, {"b", std::nullopt, {1, 0}, std::nullopt}};
  for (int i = 0; i < 21845; ++i) g.corridors.push_back({"c" + std::to_string(i), "a", "b", false, {}, {}, {}, {}, {}, {}});
  EXPECT_EQ(lint_text(g, Target::nav2), "");  // 2 + 43690 = 43692 ids
  for (int i = 21845; i < 32767; ++i) g.corridors.push_back({"c" + std::to_string(i), "a", "b", false, {}, {}, {}, {}, {}, {}});
  EXPECT_EQ(lint_text(g, Target::nav2), "");  // 2 + 65534 = 65536 ids: 0 .. 65535, the most uint16 holds
  g.corridors.push_back({"last", "a", "b", false, {}, {}, {}, {}, {}, {}});
  try {
    export_graph(g, Target::nav2);
    FAIL() << "no LintError";
  } catch (const LintError& e) {
    EXPECT_NE(std::string(e.what()).find("nav2: 65538 ids needed"), std::string::npos) << e.what();
  }
}

TEST(Rmf, NavGraphHasOneWayLanesAndLiftStops) {
  const std::string text = export_graph(building(), Target::rmf);
  EXPECT_NE(text.find("building_name: \"Three-level building\""), std::string::npos);
  EXPECT_NE(text.find("doors: {}"), std::string::npos);
  std::size_t lifts = 0;
  for (std::size_t at = text.find("lift: \"L1\""); at != std::string::npos; at = text.find("lift: \"L1\"", at + 1)) ++lifts;
  EXPECT_EQ(lifts, 3u);  // f0-sw, f1-sw, f2-sw
  const std::regex lane(R"(- \[\d+, \d+, \{corridor:)");
  EXPECT_EQ(std::distance(std::sregex_iterator(text.begin(), text.end(), lane), std::sregex_iterator()), 24);
  EXPECT_NE(text.find("\"L1\": {position: [0.0, 0.0, 0.0], dims: [2.0, 2.0]}"), std::string::npos);
}

TEST(Rmf, RoundTripKeepsAllButTheStairs) {
  const model::Graph g = building();
  const model::Graph back = read_rmf_nav_graph(export_graph(g, Target::rmf), "building.nav.yaml");
  expect_same_graph(g, back, {"S1-0-1"}, /*vertical_widths=*/false);
  EXPECT_EQ(back.name, g.name);
}

TEST(Rmf, PolylinesAndOneWayComeBack) {
  const model::Graph g = bent_graph();
  const model::Graph back = read_rmf_nav_graph(export_graph(g, Target::rmf), "bent.yaml");
  expect_same_graph(g, back, {}, true, "0");
  EXPECT_EQ(back.find_corridor("cc")->geometry, g.corridors[2].geometry);
}

TEST(Rmf, ReadsTrafficEditorNavGraphs) {
  // As rmf_building_map_tools writes them: names, lanes both ways without a corridor option.
  const std::string text = R"(building_name: office
levels:
  L1:
    lanes:
    - [0, 1, {speed_limit: 0.0}]
    - [1, 0, {speed_limit: 0.0}]
    - [1, 2, {}]
    vertices:
    - [1.5, 2.0, {is_charger: true, name: charger}]
    - [5.0, 2.0, {name: ''}]
    - [5.0, 8.0, {name: lift_in, lift: LA}]
  L2:
    vertices:
    - [5.05, 8.0, {name: lift_out, lift: LA}]
    lanes: []
)";
  const model::Graph g = read_rmf_nav_graph(text, "office.yaml");
  ASSERT_EQ(g.nodes.size(), 4u);
  EXPECT_EQ(g.nodes[1].id, "L1-v1");
  EXPECT_EQ(g.nodes[3].level, "L2");
  ASSERT_EQ(g.corridors.size(), 3u);
  EXPECT_FALSE(g.corridors[0].oneway);
  EXPECT_TRUE(g.corridors[1].oneway);
  EXPECT_EQ(g.corridors[2].vertical->shaft, "LA");
  EXPECT_EQ(g.corridors[2].from, "lift_in");
}

TEST(Rmf, ReaderErrors) {
  const auto message = [](const std::string& text) { return read_error(read_rmf_nav_graph, text, "bad.yaml"); };
  EXPECT_NE(message("building_name: x\n").find("bad.yaml: not an RMF nav graph: the [levels] key is missing"), std::string::npos);
  EXPECT_NE(message("levels:\n  L1:\n    vertices: [[0, 0, {}]]\n    lanes: [[0, 3, {}]]\n").find("vertex index out of range"),
            std::string::npos);
  EXPECT_NE(message("levels: [a, b\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(message("levels:\n  L1:\n    vertices: [[zero, 0, {}]]\n").find("'zero' is not a number"), std::string::npos);
}

TEST(Rmf, LintChecksLiftsAndLevels) {
  model::Graph g = building();
  g.find_node("f2-sw")->position = {0.2, 0.0};
  EXPECT_NE(lint_text(g, Target::rmf).find("stops 'f0-sw' and 'f2-sw' are 0.2 m apart in plan; RMF needs them aligned within 0.1 m"),
            std::string::npos)
      << lint_text(g, Target::rmf);
  g = building();
  g.find_corridor("f0-s")->to = "f1-se";
  EXPECT_NE(lint_text(g, Target::rmf).find("joins levels '0' and '1' but is not a vertical link"), std::string::npos);
  g = building();
  g.find_node("f1-ne")->level.reset();
  EXPECT_NE(lint_text(g, Target::rmf).find("node 'f1-ne': has no level"), std::string::npos);
  try {
    g = building();
    g.find_node("f2-sw")->position = {3.0, 0.0};
    export_graph(g, Target::rmf_building);
    FAIL() << "no LintError";
  } catch (const LintError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("rmf-building: lift 'L1': stops 'f0-sw' and 'f2-sw' are 3 m apart", 0), 0u) << e.what();
  }
}

TEST(Rmf, BuildingMapIsCartesianMeters) {
  const std::string text = export_graph(building(), Target::rmf_building);
  EXPECT_NE(text.find("coordinate_system: cartesian_meters"), std::string::npos);
  EXPECT_NE(text.find("reference_floor_name: \"0\""), std::string::npos);
  EXPECT_NE(text.find("- [40.0, 20.0, 0.0, \"f2-ne\", {}]"), std::string::npos);
  EXPECT_NE(text.find("{bidirectional: [4, true], graph_idx: [2, 0], orientation: [1, \"\"]}"), std::string::npos);
  EXPECT_NE(text.find("elevation: 8.0"), std::string::npos);
}

TEST(Graphml, OsmnxShape) {
  const std::string text = export_graph(building(), Target::graphml);
  EXPECT_NE(text.find("<data key=\"d0\">epsg:32632</data>"), std::string::npos);  // Bremen: UTM 32N
  const std::regex key(R"re(<key id="d\d+" for="\w+" attr.name="\w+" attr.type="(\w+)")re");
  std::size_t keys = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), key); it != std::sregex_iterator(); ++it, ++keys)
    EXPECT_EQ((*it)[1], "string");
  EXPECT_GT(keys, 10u);
  EXPECT_NE(text.find("<node id=\"11\">"), std::string::npos);
  EXPECT_NE(text.find("LINESTRING ("), std::string::npos);
  model::Graph local = building();
  local.origin.reset();
  EXPECT_NE(lint_text(local, Target::graphml).find("no origin"), std::string::npos);
  ExportOptions options;
  options.graphml.utm = false;
  EXPECT_NE(export_graph(local, Target::graphml, options).find("local metric frame"), std::string::npos);
}

TEST(NodeLink, BothEdgeKeys) {
  const Json doc = Json::parse(export_graph(building(), Target::node_link));
  EXPECT_EQ(doc["edges"], doc["links"]);
  EXPECT_EQ(doc["nodes"].size(), 12u);
  EXPECT_EQ(doc["links"].size(), 30u);
  double length = 0;
  for (const Json& link : doc["links"])
    if (!link["reversed"].get<bool>()) length += link["length"].get<double>();
  EXPECT_DOUBLE_EQ(length, 376.0);
}

TEST(Lif, LayoutsPerLevelWithCorridors) {
  const Json doc = Json::parse(export_graph(building(), Target::lif));
  EXPECT_EQ(doc["metaInformation"]["lifVersion"], "1.0.0");
  ASSERT_EQ(doc["layouts"].size(), 3u);
  std::set<std::string> node_ids, edge_ids;
  for (const Json& layout : doc["layouts"]) {
    EXPECT_EQ(layout["nodes"].size(), 4u);
    for (const Json& n : layout["nodes"]) {
      EXPECT_TRUE(node_ids.insert(n["nodeId"]).second);
      EXPECT_EQ(n["mapId"], layout["layoutLevelId"]);
    }
    for (const Json& e : layout["edges"]) EXPECT_TRUE(edge_ids.insert(e["edgeId"]).second);
  }
  EXPECT_EQ(edge_ids.size(), 30u);
  // The lift edge from level 0 ends on level 1: a transition between layouts.
  const Json& level0 = doc["layouts"][0];
  const auto lift = std::find_if(level0["edges"].begin(), level0["edges"].end(), [](const Json& e) { return e["edgeId"] == "L1-0-1"; });
  ASSERT_NE(lift, level0["edges"].end());
  EXPECT_EQ((*lift)["endNodeId"], "f1-sw");
  const Json& corridor = (*lift)["vehicleTypeEdgeProperties"][0]["corridor"];
  EXPECT_DOUBLE_EQ(corridor["leftWidth"].get<double>() + corridor["rightWidth"].get<double>(), 1.4);
}

TEST(Lif, PolylineAsDegreeOneNurbsAndIdClash) {
  model::Graph g = bent_graph();
  const Json doc = Json::parse(export_graph(g, Target::lif));
  const Json& ab = doc["layouts"][0]["edges"][0];
  const Json& trajectory = ab["vehicleTypeEdgeProperties"][0]["trajectory"];
  EXPECT_EQ(trajectory["degree"], 1);
  EXPECT_EQ(trajectory["controlPoints"].size(), 4u);
  EXPECT_EQ(trajectory["knotVector"].size(), 6u);
  g.corridors.push_back({"ab~", "a", "b", true, {}, {}, {}, {}, {}, {}});
  EXPECT_NE(lint_text(g, Target::lif).find("reverse edge id 'ab~' is the id of another corridor"), std::string::npos);
}

}  // namespace
}  // namespace routegraph::interop
