// GeoJSON line features -> SourceLines: geometry types, properties, origin and errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/importers/geojson/geojson_lines.hpp"
#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::importers {
namespace {

std::string collection(const std::string& features) {
  return "{\"type\": \"FeatureCollection\", \"features\": [\n" + features + "\n]}";
}

std::string line_feature(const std::string& properties, const std::string& coordinates = "[[-97.0, 30.0], [-97.0, 30.001]]") {
  return "{\"type\": \"Feature\", \"properties\": " + properties +
         ", \"geometry\": {\"type\": \"LineString\", \"coordinates\": " + coordinates + "}}";
}

GeojsonLines parse(const std::string& text, const GeojsonLinesOptions& options = {}) {
  return parse_geojson_lines(text, "lines.geojson", options);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(GeojsonLines, LineStringWithProperties) {
  const auto result = parse(collection(line_feature(
      R"({"id": "hall-1", "width": 2.4, "oneway": true, "level": 1, "name": "Main hall", "kind": "street"})")));
  ASSERT_EQ(result.lines.size(), 1u);
  const auto& line = result.lines[0];
  EXPECT_EQ(line.id, "geojson:hall-1");
  EXPECT_EQ(line.width, 2.4);
  EXPECT_TRUE(line.oneway);
  EXPECT_EQ(line.level, "1");
  EXPECT_EQ(line.name, "Main hall");
  ASSERT_TRUE(result.origin);
  EXPECT_NEAR(result.origin->lat, 30.0005, 1e-12);
  EXPECT_NEAR(result.origin->lon, -97.0, 1e-12);
  ASSERT_EQ(line.points.size(), 2u);
  EXPECT_NEAR(line.points[0].y(), -55.43, 0.05);  // half of 0.001 degree of latitude, south
  EXPECT_NEAR(line.points[1].y(), 55.43, 0.05);
  EXPECT_NEAR(line.points[0].x(), 0.0, 1e-6);
  EXPECT_EQ(result.report.features, 1u);
  EXPECT_EQ(result.report.lines, 1u);
  EXPECT_FALSE(result.report.looks_like_graph_geojson);
}

TEST(GeojsonLines, IdsFallBackToFeatureIdThenIndex) {
  const auto result = parse(collection(line_feature("{}") + ",\n" +
                                       R"({"type": "Feature", "id": 17, "properties": null, "geometry": {"type": "LineString", "coordinates": [[1, 2], [1, 3]]}})" +
                                       ",\n" + line_feature(R"({"id": 5})")));
  ASSERT_EQ(result.lines.size(), 3u);
  EXPECT_EQ(result.lines[0].id, "geojson:0");
  EXPECT_EQ(result.lines[1].id, "geojson:17");
  EXPECT_EQ(result.lines[2].id, "geojson:5");
}

TEST(GeojsonLines, OnewayValuesAndReverse) {
  const auto result = parse(collection(line_feature(R"({"oneway": "yes"})") + "," + line_feature(R"({"oneway": -1})") +
                                       "," + line_feature(R"({"oneway": "-1"})") + "," + line_feature(R"({"oneway": false})") +
                                       "," + line_feature(R"({"oneway": "no"})")));
  ASSERT_EQ(result.lines.size(), 5u);
  EXPECT_TRUE(result.lines[0].oneway);
  EXPECT_LT(result.lines[0].points[0].y(), result.lines[0].points[1].y());
  for (int k : {1, 2}) {
    EXPECT_TRUE(result.lines[k].oneway);
    EXPECT_GT(result.lines[k].points[0].y(), result.lines[k].points[1].y()) << k;  // reversed
  }
  EXPECT_FALSE(result.lines[3].oneway);
  EXPECT_FALSE(result.lines[4].oneway);
}

TEST(GeojsonLines, WidthAsNumberOrText) {
  const auto result = parse(collection(line_feature(R"({"width": "2.5 m"})") + "," + line_feature(R"({"width": "wide"})") +
                                       "," + line_feature(R"({"width": -1})") + "," + line_feature(R"({"width": 3})")));
  ASSERT_EQ(result.lines.size(), 4u);
  EXPECT_EQ(result.lines[0].width, 2.5);
  EXPECT_FALSE(result.lines[1].width);
  EXPECT_FALSE(result.lines[2].width);
  EXPECT_EQ(result.lines[3].width, 3.0);
  EXPECT_EQ(result.report.widths_ignored, 2u);
}

TEST(GeojsonLines, MultiLineStringGivesOneLinePerPart) {
  const auto result = parse(collection(
      R"({"type": "Feature", "properties": {"id": "m", "name": "two"}, "geometry": {"type": "MultiLineString",
          "coordinates": [[[0, 0], [0, 0.001]], [[0.001, 0], [0.001, 0.001], [0.002, 0.001]]]}})"));
  ASSERT_EQ(result.lines.size(), 2u);
  EXPECT_EQ(result.lines[0].id, "geojson:m");
  EXPECT_EQ(result.lines[1].id, "geojson:m");
  EXPECT_EQ(result.lines[1].name, "two");
  EXPECT_EQ(result.lines[0].points.size(), 2u);
  EXPECT_EQ(result.lines[1].points.size(), 3u);
  EXPECT_EQ(result.report.lines, 2u);
}

TEST(GeojsonLines, OtherGeometriesSkippedAndCounted) {
  const auto result = parse(collection(
      R"({"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [0, 0]}},
         {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}},
         {"type": "Feature", "properties": {}, "geometry": null},
         {"type": "Feature", "properties": {}, "geometry": {"type": "GeometryCollection", "geometries": [
            {"type": "Point", "coordinates": [0, 0]}, {"type": "LineString", "coordinates": [[0, 0], [0, 1]]}]}})"));
  EXPECT_EQ(result.lines.size(), 1u);
  EXPECT_EQ(result.lines[0].id, "geojson:3");
  EXPECT_EQ(result.report.features, 4u);
  EXPECT_EQ(result.report.skipped.at("Point"), 2u);
  EXPECT_EQ(result.report.skipped.at("Polygon"), 1u);
  EXPECT_EQ(result.report.skipped.at("null"), 1u);
}

TEST(GeojsonLines, SingleFeatureOrBareGeometry) {
  EXPECT_EQ(parse(line_feature("{}")).lines.size(), 1u);
  const auto bare = parse(R"({"type": "LineString", "coordinates": [[0, 0], [0, 1]]})");
  ASSERT_EQ(bare.lines.size(), 1u);
  EXPECT_EQ(bare.lines[0].id, "geojson:0");
  const auto empty = parse(collection(""));
  EXPECT_TRUE(empty.lines.empty());
  EXPECT_FALSE(empty.origin);
}

TEST(GeojsonLines, RequestedOrigin) {
  GeojsonLinesOptions options;
  options.origin = model::GeoOrigin{30.0, -97.0, 0.0};
  const auto result = parse(collection(line_feature("{}")), options);
  EXPECT_NEAR(result.lines[0].points[0].norm(), 0.0, 1e-9);
  EXPECT_EQ(result.origin->lat, 30.0);
}

TEST(GeojsonLines, BadCoordinatesAreErrorsNamingTheFeature) {
  EXPECT_EQ(error_of(collection(line_feature("{}") + "," + line_feature("{}", "[[-97, 30], [-97, 95]]"))),
            "lines.geojson: feature 1: position 1: lat 95 out of range [-90, 90] (positions are [lon, lat])");
  EXPECT_EQ(error_of(collection(line_feature("{}", "[[200, 30], [0, 0]]"))),
            "lines.geojson: feature 0: position 0: lon 200 out of range [-180, 180] (positions are [lon, lat])");
  EXPECT_EQ(error_of(collection(line_feature("{}", "[[0, \"30\"], [0, 0]]"))),
            "lines.geojson: feature 0: position 0 is not [lon, lat] numbers");
  EXPECT_EQ(error_of(collection(line_feature("{}", "[[0, 30]]"))),
            "lines.geojson: feature 0: a line needs an array of at least 2 positions");
  EXPECT_NE(error_of("{\"type\": \"FeatureCollection\",\n \"features\": [\n  {\"type\": }]}").find("lines.geojson:3: malformed JSON"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("top level"), std::string::npos);
  EXPECT_NE(error_of(R"({"type": 7})").find("not GeoJSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"type": "FeatureCollection", "features": [{"type": "Point"}]})").find("feature 0: not a GeoJSON Feature"),
            std::string::npos);
}

TEST(GeojsonLines, GraphGeojsonIsRecognised) {
  const auto result = parse(R"({"type": "FeatureCollection", "origin": {"lat": 30, "lon": -97},
    "features": [{"type": "Feature", "properties": {"kind": "node", "id": "a"}, "geometry": {"type": "Point", "coordinates": [-97, 30]}},
                 {"type": "Feature", "properties": {"kind": "node", "id": "b"}, "geometry": {"type": "Point", "coordinates": [-97, 30.001]}},
                 {"type": "Feature", "properties": {"kind": "corridor", "id": "c", "from": "a", "to": "b"},
                  "geometry": {"type": "LineString", "coordinates": [[-97, 30], [-97, 30.001]]}}]})");
  EXPECT_TRUE(result.report.looks_like_graph_geojson);
  EXPECT_EQ(result.lines.size(), 1u);
  EXPECT_EQ(result.report.skipped.at("Point"), 2u);
}

TEST(GeojsonLines, ReadsFiles) {
  const auto path = std::filesystem::temp_directory_path() / "routegraph-test-lines.geojson";
  {
    std::ofstream(path) << collection(line_feature("{}"));
  }
  EXPECT_EQ(read_geojson_lines(path).lines.size(), 1u);
  std::filesystem::remove(path);
  EXPECT_THROW(read_geojson_lines(path), InputError);
}

TEST(GeojsonLines, CrossBuildsAValidGraph) {
  // Two streets crossing in the middle: build_graph makes the crossing a junction.
  const auto result = parse(collection(line_feature(R"({"id": "ns", "width": 3})", "[[0, -0.001], [0, 0.001]]") + "," +
                                       line_feature(R"({"id": "ew"})", "[[-0.001, 0], [0.001, 0]]")));
  const auto [graph, report] = build_graph(result.lines, {});
  EXPECT_EQ(graph.nodes.size(), 5u);
  EXPECT_EQ(graph.corridors.size(), 4u);
  EXPECT_EQ(report.crossings, 1u);
  EXPECT_FALSE(validation::has_errors(validation::validate(graph).issues));
}

}  // namespace
}  // namespace routegraph::importers
