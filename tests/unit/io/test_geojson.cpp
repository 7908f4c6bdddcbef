#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io_test_support.hpp"
#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::io {
namespace {

using testing::expect_same_graph;

TEST(GeoJson, DocsExampleMatchesTheNativeExample) {
  const std::string example = testing::docs_example("json");
  ASSERT_FALSE(example.empty()) << "docs/format.md has no ```json example";
  const model::Graph graph = parse_geojson(example, "format.md");
  const model::Graph native = parse_native(testing::docs_example("xml"), "format.md");
  expect_same_graph(native, graph, 1e-3);
}

TEST(GeoJson, RoundTripKeepsPositionsWithinOneMillimetreAndEverythingElseExactly) {
  const model::Graph graph = testing::office_graph();
  const std::string text = write_geojson(graph);
  const model::Graph back = parse_geojson(text, "office.geojson");
  expect_same_graph(graph, back, 1e-3);
  EXPECT_TRUE(back.corridors[1].geometry.empty()) << "2-point LineString on its nodes: no geometry";
  EXPECT_EQ(back.corridors[0].geometry.front(), back.nodes[0].position) << "ends snap onto their nodes";
  EXPECT_EQ(back.corridors[0].geometry.back(), back.nodes[1].position);
  EXPECT_EQ(write_geojson(graph), text) << "deterministic";
}

TEST(GeoJson, RandomGraphsRoundTripWithinOneMillimetre) {
  testing::RandomGraphs random(77);
  std::uniform_real_distribution<double> metres(-3000.0, 3000.0), lat(-80.0, 80.0), lon(-179.0, 179.0);
  for (int trial = 0; trial < 100; ++trial) {
    model::Graph graph;
    graph.name = random.any_text();
    graph.origin = model::GeoOrigin{lat(random.engine()), lon(random.engine()), 12.5};
    const std::size_t nodes = 1 + random.pick(6);
    for (std::size_t i = 0; i < nodes; ++i)
      graph.nodes.push_back({"n" + std::to_string(i), random.maybe_text(), {metres(random.engine()), metres(random.engine())},
                             random.maybe_text()});
    for (std::size_t i = 0, count = random.pick(6); i < count; ++i) {
      model::Corridor corridor;
      corridor.id = random.any_text();
      corridor.from = "n" + std::to_string(random.pick(nodes));
      corridor.to = "n" + std::to_string(random.pick(nodes));
      corridor.oneway = random.coin();
      if (random.coin()) corridor.width = metres(random.engine());
      if (random.coin()) corridor.measured_length = metres(random.engine());
      corridor.name = random.maybe_text();
      if (random.coin()) {  // inner vertices between the real end points
        corridor.geometry.push_back(graph.find_node(corridor.from)->position);
        for (std::size_t n = 1 + random.pick(3); n > 0; --n) corridor.geometry.emplace_back(metres(random.engine()), metres(random.engine()));
        corridor.geometry.push_back(graph.find_node(corridor.to)->position);
      }
      for (std::size_t n = random.pick(3); n > 0; --n) corridor.provenance.push_back(random.any_text());
      graph.corridors.push_back(std::move(corridor));
    }
    const model::Graph back = parse_geojson(write_geojson(graph), "random.geojson");
    expect_same_graph(graph, back, 1e-3);
    if (::testing::Test::HasFailure()) FAIL() << "trial " << trial;
  }
}

TEST(GeoJson, WriterUsesStableKeyOrderAndLonLat) {
  const std::string text = write_geojson(testing::office_graph());
  EXPECT_NE(text.find(R"({"type":"Feature","properties":{"kind":"node","id":"lobby","name":"Lobby \"main\"","level":"1"},)"
                      R"("geometry":{"type":"Point","coordinates":[-97.7285,30.3863]}})"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(R"("properties":{"kind":"corridor","id":"ramp","from":"east","to":"north","width":1.5,"oneway":true},)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(R"("sources":["osm:way/123","survey:2024"])"), std::string::npos);
  const auto json = nlohmann::json::parse(text);
  EXPECT_EQ(json["type"], "FeatureCollection");
  EXPECT_EQ(json["origin"]["alt"], 150.0);
  EXPECT_EQ(json["features"].size(), 7u);
}

TEST(GeoJson, WithoutOriginTheFirstNodeIsTheOrigin) {
  const std::string text = R"({"type": "FeatureCollection", "name": "campus", "features": [
    {"type": "Feature", "properties": {"kind": "corridor", "id": "c", "from": "a", "to": "b", "width": 3},
     "geometry": {"type": "LineString", "coordinates": [[-97.7285, 30.3863], [-97.7280, 30.3863]]}},
    {"type": "Feature", "properties": {"kind": "node", "id": "a", "level": 2},
     "geometry": {"type": "Point", "coordinates": [-97.7285, 30.3863]}},
    {"type": "Feature", "properties": {"kind": "node", "id": "b", "name": "B"},
     "geometry": {"type": "Point", "coordinates": [-97.7280, 30.3863, 10]}}]})";
  const model::Graph graph = parse_geojson(text, "campus.geojson");
  EXPECT_EQ(graph.name, "campus");
  ASSERT_TRUE(graph.origin);
  EXPECT_EQ(graph.origin->lat, 30.3863);
  EXPECT_EQ(graph.origin->lon, -97.7285);
  EXPECT_EQ(graph.origin->alt, 0.0);
  ASSERT_EQ(graph.nodes.size(), 2u);
  EXPECT_EQ(graph.nodes[0].position, model::Vec2(0.0, 0.0));
  EXPECT_EQ(graph.nodes[0].level, "2");
  const model::Vec2 b = geo::LocalFrame(*graph.origin).to_local_xy(30.3863, -97.7280);
  EXPECT_NEAR((graph.nodes[1].position - b).norm(), 0.0, 1e-9);
  EXPECT_NEAR(graph.nodes[1].position.x(), 48.1, 0.1);  // 0.0005 deg of longitude at 30.39 N
  ASSERT_EQ(graph.corridors.size(), 1u);
  EXPECT_EQ(graph.corridors[0].width, 3.0);
  EXPECT_FALSE(graph.corridors[0].oneway) << "two-way by default";
  EXPECT_TRUE(graph.corridors[0].geometry.empty());
}

TEST(GeoJson, TopLevelOriginFixesTheFrame) {
  const model::Graph graph = parse_geojson(R"({"type":"FeatureCollection","origin":{"lat":10,"lon":20,"alt":5},
    "features":[{"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":[20,10]}}]})",
                                           "o.geojson");
  ASSERT_TRUE(graph.origin);
  EXPECT_EQ(graph.origin->alt, 5.0);
  EXPECT_LT(graph.nodes[0].position.norm(), 1e-6);
}

TEST(GeoJson, GeometryNotEndingAtItsNodesIsKeptForValidation) {
  const std::string text = R"({"type":"FeatureCollection","origin":{"lat":0,"lon":0},"features":[
    {"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":[0,0]}},
    {"type":"Feature","properties":{"kind":"node","id":"b"},"geometry":{"type":"Point","coordinates":[0.001,0]}},
    {"type":"Feature","properties":{"kind":"corridor","id":"off","from":"a","to":"b"},
     "geometry":{"type":"LineString","coordinates":[[0,0],[0.0005,0]]}},
    {"type":"Feature","properties":{"kind":"corridor","id":"dangling","from":"a","to":"ghost"},
     "geometry":{"type":"LineString","coordinates":[[0,0],[0.001,0]]}}]})";
  const model::Graph graph = parse_geojson(text, "off.geojson");
  ASSERT_EQ(graph.corridors.size(), 2u);
  ASSERT_EQ(graph.corridors[0].geometry.size(), 2u);
  EXPECT_EQ(graph.corridors[0].geometry.front(), graph.nodes[0].position);
  EXPECT_GT((graph.corridors[0].geometry.back() - graph.nodes[1].position).norm(), 50.0);
  EXPECT_EQ(graph.corridors[1].to, "ghost") << "dangling references are kept";
  EXPECT_EQ(graph.corridors[1].geometry.size(), 2u);
}

TEST(GeoJson, LevelsAndVerticalLinksRoundTrip) {
  model::Graph graph = testing::office_graph();
  graph.levels.push_back({"0", 0.0, std::string("Ground floor")});
  graph.levels.push_back({"1", 4.5, std::nullopt});
  graph.levels.push_back({"roof", std::nullopt, std::nullopt});
  graph.nodes.push_back({"up", std::nullopt, graph.nodes[0].position, std::string("1")});
  model::Corridor lift;
  lift.id = "lift";
  lift.from = graph.nodes[0].id;
  lift.to = "up";
  lift.vertical = model::VerticalLink{model::VerticalKind::lift, "L1"};
  graph.corridors.push_back(lift);
  lift.id = "stair";
  lift.vertical = model::VerticalLink{model::VerticalKind::stairs, ""};
  graph.corridors.push_back(lift);
  const std::string text = write_geojson(graph);
  EXPECT_NE(text.find(R"("levels": [{"id":"0","elevation":0.0,"name":"Ground floor"},{"id":"1","elevation":4.5},{"id":"roof"}])"),
            std::string::npos) << text;
  EXPECT_NE(text.find(R"("vertical":"lift","shaft":"L1")"), std::string::npos) << text;
  const model::Graph back = parse_geojson(text, "levels.geojson");
  expect_same_graph(graph, back, 1e-3);
  ASSERT_EQ(back.levels.size(), 3u);
  EXPECT_EQ(back.levels[0].name, "Ground floor");
  EXPECT_EQ(back.levels[1].elevation, 4.5);
  EXPECT_FALSE(back.levels[2].elevation);
  const model::Corridor* up = back.find_corridor("lift");
  ASSERT_TRUE(up && up->vertical);
  EXPECT_EQ(up->vertical->kind, model::VerticalKind::lift);
  EXPECT_EQ(up->vertical->shaft, "L1");
  ASSERT_TRUE(back.find_corridor("stair")->vertical);
  EXPECT_EQ(back.find_corridor("stair")->vertical->kind, model::VerticalKind::stairs);
  EXPECT_TRUE(back.find_corridor("stair")->vertical->shaft.empty());
  EXPECT_FALSE(back.corridors[0].vertical);
  EXPECT_EQ(write_geojson(back), text) << "write -> read -> write is stable";
}

TEST(GeoJson, WritingWithoutOriginIsAContractError) {
  model::Graph graph = testing::office_graph();
  graph.origin.reset();
  try {
    write_geojson(graph);
    FAIL();
  } catch (const ContractError& error) {
    EXPECT_NE(std::string(error.what()).find("routegraph set GRAPH origin LAT,LON"), std::string::npos) << error.what();
  }
}

// The reader streams (json_stream.hpp): the top-level members may come in any order, the
// origin after the features included.
TEST(GeoJson, OriginAfterTheFeaturesFixesTheFrameToo) {
  const std::string features = R"([{"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":[20.001,10]}}])";
  const model::Graph before = parse_geojson(R"({"type":"FeatureCollection","origin":{"lat":10,"lon":20},"features":)" + features + "}", "a.geojson");
  const model::Graph after = parse_geojson(R"({"features":)" + features + R"(,"origin":{"lat":10,"lon":20},"type":"FeatureCollection"})", "b.geojson");
  ASSERT_TRUE(after.origin);
  EXPECT_EQ(after.origin->lat, 10.0);
  ASSERT_EQ(after.nodes.size(), 1u);
  EXPECT_EQ(after.nodes[0].position, before.nodes[0].position);
  EXPECT_GT(after.nodes[0].position.x(), 100.0);
}

TEST(GeoJson, StringsAndNumbersDecodeLikeNlohmann) {
  // \u escapes (a surrogate pair too), raw UTF-8, integers, a float and an integer beyond 64 bits.
  const std::string text = R"({"type":"FeatureCollection","features":[
    {"type":"Feature","properties":{"kind":"node","id":"caf\u00e9 \ud83d\ude00 \"q\"\n","name":"Ä","level":1},"geometry":{"type":"Point","coordinates":[1,2]}},
    {"type":"Feature","properties":{"kind":"node","id":"b","level":-2.5},"geometry":{"type":"Point","coordinates":[1.0e0,2]}},
    {"type":"Feature","properties":{"kind":"node","id":"c","level":123456789012345678901234},"geometry":{"type":"Point","coordinates":[1,2]}}]})";
  const model::Graph graph = parse_geojson(text, "s.geojson");
  ASSERT_EQ(graph.nodes.size(), 3u);
  EXPECT_EQ(graph.nodes[0].id, "caf\xc3\xa9 \xf0\x9f\x98\x80 \"q\"\n");
  EXPECT_EQ(graph.nodes[0].name, "\xc3\x84");
  EXPECT_EQ(graph.nodes[0].level, "1");
  EXPECT_EQ(graph.nodes[1].level, "-2.5");
  EXPECT_EQ(graph.nodes[2].level, nlohmann::json::parse("123456789012345678901234").dump());
  EXPECT_EQ(graph.nodes[1].position, graph.nodes[0].position);
}

// Errors keep the order of a reader that checks the whole tree stage by stage: a syntax error
// anywhere first, then every feature's kind, then nodes, then corridors.
TEST(GeoJson, ErrorsComeInTheOrderOfTheWholeTreeReader) {
  const std::string bad_node = R"({"type":"Feature","properties":{"kind":"node"},"geometry":{"type":"Point","coordinates":[0,0]}})";
  const std::string bad_kind = R"({"type":"Feature","properties":{"kind":"room","id":"r"},"geometry":null})";
  const std::string bad_corridor = R"({"type":"Feature","properties":{"kind":"corridor","id":"c","to":"a"},"geometry":{"type":"LineString","coordinates":[[0,0],[1,1]]}})";
  const auto error_of = [](const std::string& text) {
    try {
      parse_geojson(text, "o.geojson");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::string head = R"({"type":"FeatureCollection","origin":{"lat":0,"lon":0},"features":[)";
  EXPECT_NE(error_of(head + bad_node + "," + bad_kind + "]}").find("feature #2 (id 'r'): unknown kind"), std::string::npos);
  EXPECT_NE(error_of(head + bad_corridor + "," + bad_node + "]}").find("feature #2: missing property \"id\""), std::string::npos);
  EXPECT_NE(error_of(head + bad_node + "]\n,}").find("o.geojson:2: column 2: invalid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"features":[)" + bad_node + R"(],"type":"Feature"})").find("not a GeoJSON FeatureCollection"),
            std::string::npos);
}

struct BadGeojson {
  const char* name;
  std::string text;
  std::optional<int> line;
  const char* message;  // expected part of what()
};

void PrintTo(const BadGeojson& input, std::ostream* out) { *out << input.name; }

class GeoJsonBadInput : public ::testing::TestWithParam<BadGeojson> {};

TEST_P(GeoJsonBadInput, IsAnInputErrorNamingFileAndLineOrFeature) {
  const BadGeojson& input = GetParam();
  try {
    parse_geojson(input.text, "bad.geojson");
    FAIL() << "no error for " << input.name;
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind("bad.geojson:", 0), 0u) << what;
    EXPECT_EQ(error.line(), input.line) << what;
    EXPECT_NE(what.find(input.message), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

std::string collection(const std::string& features) {
  return R"({"type":"FeatureCollection","features":[)" + features + "]}";
}
const std::string kNodeA = R"({"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":[1,2]}})";

INSTANTIATE_TEST_SUITE_P(
    Cases, GeoJsonBadInput,
    ::testing::Values(
        BadGeojson{"empty", "", 1, "empty"},
        BadGeojson{"syntax_line_3", "{\n  \"type\": \"FeatureCollection\",\n  \"features\": [x]\n}", 3, "column 16"},
        BadGeojson{"truncated", "{\"type\": \"FeatureCollection\",\n\"features\": [", 2, "invalid JSON"},
        BadGeojson{"binary", std::string("\x1f\x8b\x08\0\0\0", 6), 1, "binary data (NUL byte), not JSON"},
        BadGeojson{"junk_after_json", std::string("{\"type\":\"FeatureCollection\",\"features\":[]}\n\0\x01junk", 49), 2,
                   "binary data (NUL byte), not JSON"},
        BadGeojson{"number_overflow", "{\"type\":\"FeatureCollection\",\n\"features\":[1e400]}", 2,
                   "invalid JSON: a number beyond the double range"},
        BadGeojson{"not_collection", R"({"type":"Feature","properties":{}})", std::nullopt, "not a GeoJSON FeatureCollection"},
        BadGeojson{"array", "[1, 2]", std::nullopt, "not a GeoJSON FeatureCollection"},
        BadGeojson{"no_features", R"({"type":"FeatureCollection"})", std::nullopt, "missing \"features\""},
        BadGeojson{"no_kind", collection(kNodeA + R"(,{"type":"Feature","properties":{"id":"x"},"geometry":null})"), std::nullopt,
                   "feature #2 (id 'x'): has no \"kind\""},
        BadGeojson{"unknown_kind", collection(R"({"type":"Feature","properties":{"kind":"room","id":"r"},"geometry":null})"),
                   std::nullopt, "feature #1 (id 'r'): unknown kind 'room'"},
        BadGeojson{"no_properties", collection(R"({"type":"Feature","geometry":null})"), std::nullopt, "feature #1: has no \"properties\""},
        BadGeojson{"not_a_feature", collection("42"), std::nullopt, "feature #1: not a GeoJSON Feature"},
        BadGeojson{"node_as_line", collection(R"({"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"LineString","coordinates":[[0,0],[1,1]]}})"),
                   std::nullopt, "feature #1 (id 'a'): a node needs a Point geometry"},
        BadGeojson{"corridor_as_point", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a"},"geometry":{"type":"Point","coordinates":[0,0]}})"),
                   std::nullopt, "feature #2 (id 'c'): a corridor needs a LineString geometry"},
        BadGeojson{"missing_id", collection(R"({"type":"Feature","properties":{"kind":"node"},"geometry":{"type":"Point","coordinates":[0,0]}})"),
                   std::nullopt, "feature #1: missing property \"id\""},
        BadGeojson{"numeric_id", collection(R"({"type":"Feature","properties":{"kind":"node","id":7},"geometry":{"type":"Point","coordinates":[0,0]}})"),
                   std::nullopt, "property \"id\" must be a string"},
        BadGeojson{"missing_from", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","to":"a"},"geometry":{"type":"LineString","coordinates":[[1,2],[1,2]]}})"),
                   std::nullopt, "feature #2 (id 'c'): missing property \"from\""},
        BadGeojson{"missing_to", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a"},"geometry":{"type":"LineString","coordinates":[[1,2],[1,2]]}})"),
                   std::nullopt, "missing property \"to\""},
        BadGeojson{"text_coordinates", collection(R"({"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":["1","2"]}})"),
                   std::nullopt, "feature #1 (id 'a'): a position must be an array [lon, lat] of numbers"},
        BadGeojson{"short_position", collection(R"({"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":[1]}})"),
                   std::nullopt, "a position must be"},
        BadGeojson{"line_of_one", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a"},"geometry":{"type":"LineString","coordinates":[[1,2]]}})"),
                   std::nullopt, "at least 2 positions"},
        BadGeojson{"lat_range", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[1,95]}})"),
                   std::nullopt, "feature #2 (id 'x'): position [1,95] out of range"},
        BadGeojson{"lon_range", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a"},"geometry":{"type":"LineString","coordinates":[[1,2],[181,2]]}})"),
                   std::nullopt, "feature #2 (id 'c'): position [181,2] out of range"},
        BadGeojson{"origin_range", R"({"type":"FeatureCollection","origin":{"lat":-91,"lon":0},"features":[]})", std::nullopt,
                   "origin: lat/lon out of range"},
        BadGeojson{"origin_text", R"({"type":"FeatureCollection","origin":{"lat":"1","lon":0},"features":[]})", std::nullopt,
                   "origin: \"lat\" must be a number"},
        BadGeojson{"width_text", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a","width":"2m"},"geometry":{"type":"LineString","coordinates":[[1,2],[1,2]]}})"),
                   std::nullopt, "property \"width\" must be a number"},
        BadGeojson{"oneway_text", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a","oneway":"yes"},"geometry":{"type":"LineString","coordinates":[[1,2],[1,2]]}})"),
                   std::nullopt, "property \"oneway\" must be true or false"},
        BadGeojson{"levels_object", R"({"type":"FeatureCollection","levels":{"id":"0"},"features":[]})", std::nullopt,
                   "levels: must be an array"},
        BadGeojson{"level_without_id", R"({"type":"FeatureCollection","levels":[{"elevation":3}],"features":[]})", std::nullopt,
                   "levels[0]: needs an \"id\""},
        BadGeojson{"level_elevation_text", R"({"type":"FeatureCollection","levels":[{"id":"1","elevation":"3 m"}],"features":[]})",
                   std::nullopt, "levels[0]: \"elevation\" must be a number"},
        BadGeojson{"vertical_unknown", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a","vertical":"rope"},"geometry":{"type":"LineString","coordinates":[[1,2],[1,2]]}})"),
                   std::nullopt, "feature #2 (id 'c'): property \"vertical\" is 'rope', not one of lift, stairs, ramp, escalator"},
        BadGeojson{"shaft_without_vertical", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a","shaft":"L1"},"geometry":{"type":"LineString","coordinates":[[1,2],[1,2]]}})"),
                   std::nullopt, "property \"shaft\" without \"vertical\""},
        BadGeojson{"sources_numbers", collection(kNodeA + R"(,{"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"a","sources":[1]}, "geometry":{"type":"LineString","coordinates":[[1,2],[1,2]]}})"),
                   std::nullopt, "\"sources\" must be an array of strings"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace routegraph::io
