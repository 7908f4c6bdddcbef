// The typed reader of GeoJSON features (core/io/src/geojson_typed.cpp) against the tree reader:
// the same graph whenever it reads a feature, and it steps aside for everything else, so that
// errors and unusual features are answered exactly as before.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../../../core/io/src/geojson_typed.hpp"  // private to routegraph::io: white-box test
#include "io_test_support.hpp"
#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::io {
namespace {

/// What a reader makes of `text`: the graph in native XML (every field, bit for bit), or the
/// error message.
std::string outcome(model::Graph (*read)(std::string_view, const std::string&), const std::string& text) {
  try {
    return write_native(read(text, "t.geojson"));
  } catch (const InputError& error) {
    return std::string("error: ") + error.what();
  }
}

void expect_same_outcome(const std::string& text, const std::string& what) {
  EXPECT_EQ(outcome(&parse_geojson, text), outcome(&detail::parse_geojson_trees, text)) << what << "\n" << text;
}

/// Whether the typed reader takes `feature` (the text of one element of "features") whole.
bool typed_takes(const std::string& feature) {
  detail::TypedFeatureReader reader;
  detail::JsonScanner scan(feature.data(), feature.data() + feature.size());
  return reader.read(scan) && scan.p == scan.end;
}

std::string collection(const std::string& features) {
  return R"({"type":"FeatureCollection","origin":{"lat":48,"lon":11},"features":[)" + features + "]}";
}

const std::string kNodeA = R"({"type":"Feature","properties":{"kind":"node","id":"a"},"geometry":{"type":"Point","coordinates":[11,48]}})";
const std::string kNodeB = R"({"type":"Feature","properties":{"kind":"node","id":"b"},"geometry":{"type":"Point","coordinates":[11.001,48.001]}})";

TEST(GeoJsonTyped, ReadsTheUsualShapeIntoNodesAndCorridors) {
  detail::TypedFeatureReader reader;
  const std::string node = R"({"type":"Feature","properties":{"kind":"node","id":"n\u00e9","name":"Hall","level":"2"},"geometry":{"type":"Point","coordinates":[11.5,48.25]}})";
  detail::JsonScanner scan(node.data(), node.data() + node.size());
  ASSERT_TRUE(reader.read(scan));
  EXPECT_EQ(scan.p, scan.end);
  ASSERT_TRUE(reader.is_node);
  EXPECT_EQ(reader.node.id, "n\xc3\xa9");
  EXPECT_EQ(reader.node.name, "Hall");
  EXPECT_EQ(reader.node.level, "2");
  EXPECT_EQ(reader.node.position, model::Vec2(11.5, 48.25)) << "degrees, x = lon";

  const std::string corridor =
      R"({"type":"Feature","properties":{"kind":"corridor","id":"c","from":"a","to":"b","width":2,"oneway":true,"length":-0,)"
      R"("name":"Main","sources":["osm:way/1","x"],"vertical":"lift","shaft":"L1"},"geometry":{"type":"LineString","coordinates":[[11,48],[11.1,48.1,3],[11.2,48]]}})";
  detail::JsonScanner scan2(corridor.data(), corridor.data() + corridor.size());
  ASSERT_TRUE(reader.read(scan2));
  ASSERT_FALSE(reader.is_node);
  const model::Corridor& c = reader.corridor;
  EXPECT_EQ(c.id, "c");
  EXPECT_EQ(c.from, "a");
  EXPECT_EQ(c.to, "b");
  EXPECT_EQ(c.width, 2.0);
  EXPECT_TRUE(c.oneway);
  ASSERT_TRUE(c.measured_length);
  EXPECT_FALSE(std::signbit(*c.measured_length)) << "the integer -0 is +0.0, as nlohmann's get<double>()";
  EXPECT_EQ(c.name, "Main");
  EXPECT_EQ(c.provenance, (std::vector<std::string>{"osm:way/1", "x"}));
  ASSERT_TRUE(c.vertical);
  EXPECT_EQ(c.vertical->kind, model::VerticalKind::lift);
  EXPECT_EQ(c.vertical->shaft, "L1");
  ASSERT_EQ(c.geometry.size(), 3u);
  EXPECT_EQ(c.geometry[1], model::Vec2(11.1, 48.1)) << "the altitude is ignored";
}

// Hand-written variations the typed reader takes: members in any order, blanks, escapes,
// nulls for absent properties, unknown members with scalar values.
TEST(GeoJsonTyped, TakesVariationsAndReadsThemAsTheTreeReaderDoes) {
  const std::vector<std::string> features = {
      R"({ "geometry" : { "coordinates" : [ 11 , 48 ] , "type" : "Point" } ,
           "properties" : { "id" : "a" , "kind" : "node", "name": null, "level": null }, "type" : "Feature" })",
      R"({"type":"Feature","id":17,"properties":{"kind":"node","id":"b","fid":3,"note":"x","from":"ignored for a node"},)"
      R"("geometry":{"type":"Point","coordinates":[11.001,48.001,250.5],"crs":null}})",
      R"({"type":"Feature","properties":{"kind":"corridor","id":"c\n\"1\"","from":"a","to":"b","width":null,"oneway":false,)"
      R"("sources":[],"vertical":null,"shaft":null,"extra":true},"geometry":{"type":"LineString","coordinates":[[11,48],[11.001,48.001]]}})",
      R"({"type":"Feature","properties":{"kind":"corridor","id":"d","from":"b","to":"a","vertical":"stairs"},)"
      R"("geometry":{"type":"LineString","coordinates":[[11.001,48.001],[11.0005,48.0004],[11,48]]}})",
      R"({"type":"Feature","properties":{"kind":"corridor","id":"e","from":"a","to":"zz"},)"
      R"("geometry":{"type":"LineString","coordinates":[[11.0000000001,48],[11.002,48.002]]}})",
  };
  std::string all;
  for (const std::string& feature : features) {
    EXPECT_TRUE(typed_takes(feature)) << feature;
    all += (all.empty() ? "" : ",\n") + feature;
  }
  expect_same_outcome(collection(all), "variations");
  // Without an origin: the first node's position is the origin, also when a corridor comes first.
  expect_same_outcome(R"({"type":"FeatureCollection","features":[)" + features[3] + "," + all + "]}", "implicit origin");
}

// Each of these is an error, or something the typed reader leaves to the tree: it steps aside,
// and the document reads exactly as it did with trees only (the same graph or the same error).
TEST(GeoJsonTyped, StepsAsideForAnyOtherFeature) {
  const std::string line = R"("geometry":{"type":"LineString","coordinates":[[11,48],[11.001,48.001]]})";
  const std::string corridor_props = R"("kind":"corridor","id":"c","from":"a","to":"b")";
  const std::vector<std::string> others = {
      // not errors, but for the tree: a numeric or boolean level, an altitude that is not a
      // number, members with object or array values, repeated members (the last one counts)
      R"({"type":"Feature","properties":{"kind":"node","id":"x","level":1},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x","level":true},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,48,"high"]}})",
      R"({"type":"Feature","bbox":[11,48,11,48],"properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x","tags":{"a":1}},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x","id":"y"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,48]},"type":"Feature"})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x","width":[1]},"geometry":{"type":"Point","coordinates":[11,48]}})",
      // errors
      R"({"type":"feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":null,"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"room","id":"x"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"id":"x"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":null})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point"}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"MultiPoint","coordinates":[[11,48]]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},)" + line + "}",
      R"({"type":"Feature","properties":{"kind":"node"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":7},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x","name":5},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":["11","48"]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,95]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[[11,48]]}})",
      R"({"type":"Feature","properties":{"kind":"corridor","id":"c","to":"b"},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(,"width":"2m"},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(,"oneway":"yes"},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(,"sources":[1]},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(,"sources":"osm"},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(,"vertical":"rope"},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(,"shaft":"L1"},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(,"vertical":"lift","shaft":2},)" + line + "}",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(},"geometry":{"type":"LineString","coordinates":[[11,48]]}})",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(},"geometry":{"type":"LineString","coordinates":[]}})",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(},"geometry":{"type":"LineString","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(},"geometry":{"type":"LineString","coordinates":[[11,48],[181,48]]}})",
      R"({"type":"Feature","properties":{)" + corridor_props + R"(},"geometry":{"type":"Point","coordinates":[11,48]}})",
      "42",
      "null",
      R"(["Feature"])",
  };
  for (const std::string& other : others) {
    EXPECT_FALSE(typed_takes(other)) << other;
    // Alone, after good features, and before them (the implicit origin and the order of the
    // error stages depend on what comes first), with and without an origin.
    expect_same_outcome(collection(other), "alone");
    expect_same_outcome(collection(kNodeA + "," + kNodeB + "," + other), "after");
    expect_same_outcome(collection(other + "," + kNodeA + "," + kNodeB), "before");
    expect_same_outcome(R"({"type":"FeatureCollection","features":[)" + other + "," + kNodeB + "]}", "no origin");
  }
}

// Syntax errors inside a feature of the usual shape: the typed reader refuses it, the one-pass
// parser gives up, and nlohmann's parser reports the error where it always did.
TEST(GeoJsonTyped, SyntaxErrorsInsideAFeatureAreNlohmannsErrors) {
  const std::vector<std::string> broken = {
      R"({"type":"Feature","properties":{"kind":"node","id":"x",},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,48,]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x\q"},"geometry":{"type":"Point","coordinates":[11,48]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,1e999]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"},"geometry":{"type":"Point","coordinates":[11,048]}})",
      R"({"type":"Feature","properties":{"kind":"node","id":"x"}"geometry":{"type":"Point","coordinates":[11,48]}})",
      "{\"type\":\"Feature\",\"properties\":{\"kind\":\"node\",\"id\":\"\xff\"},\"geometry\":{\"type\":\"Point\",\"coordinates\":[11,48]}}",
  };
  for (const std::string& feature : broken) {
    EXPECT_FALSE(typed_takes(feature)) << feature;
    const std::string text = collection(kNodeA + ",\n" + feature);
    const std::string answer = outcome(&parse_geojson, text);
    EXPECT_EQ(answer.rfind("error: t.geojson:2: ", 0), 0u) << answer;
    EXPECT_NE(answer.find("invalid JSON"), std::string::npos) << answer;
    expect_same_outcome(text, "syntax");
  }
}

TEST(GeoJsonTyped, RandomGraphsReadAsTheTreeReaderReadsThem) {
  testing::RandomGraphs random(1818);
  int written = 0;
  std::uniform_real_distribution<double> metres(-3000.0, 3000.0), lat(-80.0, 80.0), lon(-179.0, 179.0);
  for (int trial = 0; trial < 300; ++trial) {
    model::Graph graph;
    graph.name = random.any_text();
    graph.origin = model::GeoOrigin{lat(random.engine()), lon(random.engine()), 0.0};
    const std::size_t nodes = random.pick(7);
    for (std::size_t i = 0; i < nodes; ++i)
      graph.nodes.push_back({random.coin() ? "n" + std::to_string(i) : random.any_text(), random.maybe_text(),
                             {metres(random.engine()), metres(random.engine())}, random.maybe_text()});
    for (std::size_t i = 0, count = random.pick(7); i < count; ++i) {
      model::Corridor corridor;
      corridor.id = random.any_text();
      corridor.from = "n" + std::to_string(random.pick(nodes + 2));  // sometimes dangling
      corridor.to = "n" + std::to_string(random.pick(nodes + 2));
      corridor.oneway = random.coin();
      if (random.coin()) corridor.width = metres(random.engine());
      if (random.coin()) corridor.measured_length = metres(random.engine());
      corridor.name = random.maybe_text();
      for (std::size_t n = random.pick(4); n > 0; --n) corridor.geometry.emplace_back(metres(random.engine()), metres(random.engine()));
      const bool dangling = !graph.find_node(corridor.from) || !graph.find_node(corridor.to);
      if (dangling) corridor.geometry.emplace_back(metres(random.engine()), metres(random.engine()));  // writable
      if (corridor.geometry.size() == 1) corridor.geometry.emplace_back(metres(random.engine()), metres(random.engine()));
      if (!dangling && random.coin())
        corridor.geometry = {graph.find_node(corridor.from)->position, graph.find_node(corridor.to)->position};
      for (std::size_t n = random.pick(3); n > 0; --n) corridor.provenance.push_back(random.any_text());
      if (random.pick(4) == 0) corridor.vertical = model::VerticalLink{model::VerticalKind::ramp, random.coin() ? random.any_text() : ""};
      graph.corridors.push_back(std::move(corridor));
    }
    std::string text;
    try {
      text = write_geojson(graph);
    } catch (const ContractError&) {
      continue;  // a straight corridor to a missing node cannot be written
    }
    ++written;
    expect_same_outcome(text, "trial " + std::to_string(trial));
    if (::testing::Test::HasFailure()) FAIL() << "trial " << trial;
  }
  EXPECT_GT(written, 150);
}

TEST(GeoJsonTyped, ReferenceGraphsAndFixturesReadAsTheTreeReaderReadsThem) {
  const std::string root = ROUTEGRAPH_SOURCE_DIR;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root + "/graphs")) {
    if (entry.path().extension() != ".rgx") continue;
    const model::Graph graph = read_graph(entry.path());
    if (!graph.origin) continue;
    expect_same_outcome(write_geojson(graph), entry.path().string());
    ++files;
  }
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root + "/tests")) {
    if (entry.path().extension() != ".geojson") continue;
    expect_same_outcome(read_file(entry.path()), entry.path().string());
    ++files;
  }
  EXPECT_GT(files, 10);
}

}  // namespace
}  // namespace routegraph::io
