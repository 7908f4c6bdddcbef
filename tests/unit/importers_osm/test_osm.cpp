// OSM XML reader: hand-written fixtures for every rule, and the real files in /work/shared/data
// (skipped when absent).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "routegraph/error.hpp"
#include "routegraph/importers/osm/osm.hpp"
#include "routegraph/importers/polylines/wgs84_lines.hpp"

namespace routegraph::importers {
namespace {

// A tiny OSM document: nodes 1..4 on a 0.001 degree grid near (30, -97), then `ways`.
std::string osm(const std::string& ways, const std::string& extra_nodes = "") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<osm version=\"0.6\" generator=\"test\">\n"
         " <bounds minlat=\"30\" minlon=\"-97.001\" maxlat=\"30.001\" maxlon=\"-97\"/>\n"
         " <node id=\"1\" lat=\"30.000\" lon=\"-97.000\"/>\n"
         " <node id=\"2\" lat=\"30.001\" lon=\"-97.000\"/>\n"
         " <node id=\"3\" lat=\"30.001\" lon=\"-97.001\"/>\n"
         " <node id=\"4\" lat=\"30.000\" lon=\"-97.001\">\n  <tag k=\"amenity\" v=\"bench\"/>\n </node>\n" +
         extra_nodes + ways + "</osm>\n";
}

std::string way(int id, const std::vector<int>& refs, const std::vector<std::pair<std::string, std::string>>& tags) {
  std::string out = " <way id=\"" + std::to_string(id) + "\" version=\"1\">\n";
  for (int ref : refs) out += "  <nd ref=\"" + std::to_string(ref) + "\"/>\n";
  for (const auto& [k, v] : tags) out += "  <tag k=\"" + k + "\" v=\"" + v + "\"/>\n";
  return out + " </way>\n";
}

std::string footway(int id, const std::vector<int>& refs, std::vector<std::pair<std::string, std::string>> tags = {}) {
  tags.insert(tags.begin(), {"highway", "footway"});
  return way(id, refs, tags);
}

OsmLines parse(const std::string& text, const OsmOptions& options = {}) {
  return parse_osm(text, "test.osm", options);
}

std::size_t dropped(const OsmLines& result, const char* reason) {
  const auto it = result.report.ways_dropped.find(reason);
  return it == result.report.ways_dropped.end() ? 0 : it->second;
}

// The InputError message parse() throws for `text`, or "" if none.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(OsmTagFilter, ParsesPrintsAndMatches) {
  const auto filter = OsmTagFilter::parse(" highway = footway|path , indoor=corridor,building");
  ASSERT_EQ(filter.rules.size(), 3u);
  EXPECT_EQ(filter.rules[0].key, "highway");
  EXPECT_EQ(filter.rules[0].values, (std::vector<std::string>{"footway", "path"}));
  EXPECT_TRUE(filter.rules[2].values.empty());
  EXPECT_EQ(filter.to_string(), "highway=footway|path,indoor=corridor,building");
  EXPECT_EQ(OsmTagFilter::parse(filter.to_string()), filter);
  EXPECT_EQ(OsmTagFilter::parse("highway=*").rules[0].values.size(), 0u);
  EXPECT_TRUE(filter.matches({{"highway", "path"}}));
  EXPECT_TRUE(filter.matches({{"name", "x"}, {"building", "yes"}}));
  EXPECT_FALSE(filter.matches({{"highway", "primary"}}));
  EXPECT_FALSE(filter.matches({}));
  EXPECT_THROW(OsmTagFilter::parse(""), InputError);
  EXPECT_THROW(OsmTagFilter::parse("=footway"), InputError);
  EXPECT_THROW(OsmTagFilter::parse("highway=footway||path"), InputError);
  EXPECT_THROW(OsmTagFilter::parse("highway=footway,"), InputError);
}

TEST(OsmTagFilter, PedestrianIsTheOldNarrowFilter) {
  const auto filter = OsmTagFilter::pedestrian();
  for (const char* value : {"footway", "path", "pedestrian", "steps", "corridor", "living_street", "service", "residential"})
    EXPECT_TRUE(filter.matches({{"highway", value}})) << value;
  EXPECT_TRUE(filter.matches({{"indoor", "corridor"}}));
  EXPECT_FALSE(filter.matches({{"highway", "motorway"}}));
  EXPECT_FALSE(filter.matches({{"indoor", "room"}}));
}

// OSMnx's network_type filters (osmnx _get_osm_filter), Overpass semantics: `!~` rejects a
// value that contains an alternative anywhere (motorway_link is "motor").
TEST(OsmTagFilter, NetworkPresetsAreOsmnxFilters) {
  EXPECT_EQ(OsmOptions{}.filter, OsmTagFilter::network("walk"));
  using Tags = std::vector<std::pair<std::string, std::string>>;
  const auto keeps = [](const char* network, const Tags& tags) { return OsmTagFilter::network(network).matches(tags); };
  for (const char* value : {"footway", "path", "steps", "service", "residential", "tertiary", "secondary", "corridor", "track"})
    EXPECT_TRUE(keeps("walk", {{"highway", value}})) << value;
  for (const char* value : {"cycleway", "motorway", "motorway_link", "proposed", "construction", "platform", "razed", "no"})
    EXPECT_FALSE(keeps("walk", {{"highway", value}})) << value;
  EXPECT_FALSE(keeps("walk", {{"indoor", "corridor"}}));  // no highway tag
  EXPECT_FALSE(keeps("walk", {{"highway", "footway"}, {"foot", "no"}}));
  EXPECT_FALSE(keeps("walk", {{"highway", "service"}, {"service", "private"}}));
  EXPECT_FALSE(keeps("walk", {{"highway", "service"}, {"access", "private"}}));
  EXPECT_FALSE(keeps("walk", {{"highway", "pedestrian"}, {"area", "yes"}}));
  EXPECT_TRUE(keeps("walk", {{"highway", "service"}, {"access", "no"}}));  // only private is excluded
  EXPECT_TRUE(keeps("bike", {{"highway", "cycleway"}}));
  for (const char* value : {"footway", "steps", "corridor", "elevator", "motorway"})
    EXPECT_FALSE(keeps("bike", {{"highway", value}})) << value;
  EXPECT_FALSE(keeps("bike", {{"highway", "residential"}, {"bicycle", "no"}}));
  EXPECT_TRUE(keeps("drive", {{"highway", "motorway"}}));
  EXPECT_TRUE(keeps("drive", {{"highway", "residential"}}));
  for (const char* value : {"service", "footway", "path", "track", "steps", "cycleway"})
    EXPECT_FALSE(keeps("drive", {{"highway", value}})) << value;
  EXPECT_FALSE(keeps("drive", {{"highway", "residential"}, {"motor_vehicle", "no"}}));
  EXPECT_FALSE(keeps("drive", {{"highway", "tertiary"}, {"service", "driveway"}}));
  for (const char* value : {"cycleway", "motorway", "footway", "service", "steps"})
    EXPECT_TRUE(keeps("all", {{"highway", value}})) << value;
  EXPECT_FALSE(keeps("all", {{"highway", "proposed"}}));
  EXPECT_FALSE(keeps("all", {{"highway", "service"}, {"service", "private"}}));
  EXPECT_THROW(OsmTagFilter::network("skate"), ContractError);
  for (const std::string& name : OsmTagFilter::network_names())
    EXPECT_EQ(OsmTagFilter::parse(OsmTagFilter::network(name).to_string()), OsmTagFilter::network(name)) << name;
}

TEST(OsmTagFilter, ExclusionsInTheTextSyntax) {
  const auto filter = OsmTagFilter::parse("highway, access!~private|no , area!~");
  EXPECT_EQ(filter.to_string(), "highway,access!~private|no,area!~");
  EXPECT_TRUE(filter.matches({{"highway", "path"}}));
  EXPECT_FALSE(filter.matches({{"highway", "path"}, {"access", "no"}}));
  EXPECT_FALSE(filter.matches({{"highway", "path"}, {"area", "no"}}));  // no values: the key excludes
  EXPECT_THROW(OsmTagFilter::parse("access!~private"), InputError);   // nothing to keep
  EXPECT_THROW(OsmTagFilter::parse("highway,access!~private||no"), InputError);
}

TEST(Osm, WayBecomesLineInTheLocalFrame) {
  const auto result = parse(osm(footway(7, {1, 2, 3}, {{"name", "Main walk"}})));
  ASSERT_EQ(result.lines.size(), 1u);
  const SourceLine& line = result.lines[0];
  EXPECT_EQ(line.id, "osm:way/7");
  EXPECT_EQ(line.name, "Main walk");
  EXPECT_FALSE(line.oneway);
  EXPECT_FALSE(line.width);
  EXPECT_FALSE(line.level);
  ASSERT_EQ(line.points.size(), 3u);
  // Origin: centre of the bounding box of the used nodes 1, 2, 3 (not of <bounds>).
  ASSERT_TRUE(result.origin);
  EXPECT_NEAR(result.origin->lat, 30.0005, 1e-12);
  EXPECT_NEAR(result.origin->lon, -97.0005, 1e-12);
  // Node 3 is 0.0005 degree west and north of the origin: at 30 N a degree of longitude is
  // about 96.49 km, of latitude 110.85 km.
  EXPECT_NEAR(line.points[2].x(), -48.24, 0.05);
  EXPECT_NEAR(line.points[2].y(), 55.43, 0.05);
  // 0.001 degree of latitude is about 110.9 m; node 1 -> 2 runs north.
  EXPECT_NEAR(line.points[1].y() - line.points[0].y(), 110.85, 0.2);
  EXPECT_NEAR(line.points[1].x() - line.points[0].x(), 0.0, 1e-2);  // tangent plane: not exactly 0
  EXPECT_EQ(result.report.nodes_read, 4u);
  EXPECT_EQ(result.report.ways_read, 1u);
  EXPECT_EQ(result.report.ways_kept, 1u);
  EXPECT_EQ(result.report.lines, 1u);
}

TEST(Osm, RequestedOriginIsUsed) {
  OsmOptions options;
  options.origin = model::GeoOrigin{30.0, -97.0, 0.0};
  const auto result = parse(osm(footway(7, {1, 2})), options);
  ASSERT_TRUE(result.origin);
  EXPECT_EQ(result.origin->lat, 30.0);
  EXPECT_NEAR(result.lines[0].points[0].norm(), 0.0, 1e-9);  // node 1 is the origin
  options.origin = model::GeoOrigin{95.0, 0.0, 0.0};
  EXPECT_THROW(parse(osm(footway(7, {1, 2})), options), ContractError);
}

TEST(Osm, TagFilterDropsAndCounts) {
  const std::string ways = footway(1, {1, 2}) + way(2, {2, 3}, {{"highway", "primary"}}) +
                           way(3, {3, 4}, {{"indoor", "corridor"}}) + way(4, {1, 4}, {{"barrier", "fence"}});
  OsmOptions pedestrian;  // the old narrow filter, which keeps indoor=corridor
  pedestrian.filter = OsmTagFilter::pedestrian();
  auto result = parse(osm(ways), pedestrian);
  ASSERT_EQ(result.lines.size(), 2u);
  EXPECT_EQ(result.lines[0].id, "osm:way/1");
  EXPECT_EQ(result.lines[1].id, "osm:way/3");
  EXPECT_EQ(dropped(result, osm_drop::filtered_by_tags), 2u);
  EXPECT_EQ(result.report.ways_read, 4u);

  OsmOptions options;
  options.filter = OsmTagFilter::parse("highway=primary,barrier");
  result = parse(osm(ways), options);
  ASSERT_EQ(result.lines.size(), 2u);
  EXPECT_EQ(result.lines[0].id, "osm:way/2");
  EXPECT_EQ(result.lines[1].id, "osm:way/4");
}

TEST(Osm, OnewayAndReverse) {
  const auto result = parse(osm(footway(1, {1, 2}, {{"oneway", "yes"}}) + footway(2, {1, 2}, {{"oneway", "-1"}}) +
                                footway(3, {1, 2}, {{"oneway", "no"}}) + footway(4, {1, 2}, {{"oneway", "1"}}) +
                                footway(5, {1, 2}, {{"oneway", "true"}}) +
                                footway(6, {1, 2}, {{"oneway", "reversible"}})));
  ASSERT_EQ(result.lines.size(), 6u);
  EXPECT_TRUE(result.lines[0].oneway);
  EXPECT_LT(result.lines[0].points[0].y(), result.lines[0].points[1].y());  // 1 -> 2, north
  EXPECT_TRUE(result.lines[1].oneway);
  EXPECT_GT(result.lines[1].points[0].y(), result.lines[1].points[1].y());  // reversed: 2 -> 1
  EXPECT_FALSE(result.lines[2].oneway);
  EXPECT_TRUE(result.lines[3].oneway);
  EXPECT_TRUE(result.lines[4].oneway);
  EXPECT_FALSE(result.lines[5].oneway);
}

TEST(Osm, WidthLevelAndName) {
  const auto result = parse(osm(footway(1, {1, 2}, {{"width", "2"}, {"level", "-1;0"}}) +
                                footway(2, {1, 2}, {{"width", "2 m"}, {"level", "UG1"}}) +
                                footway(3, {1, 2}, {{"width", "2.5m"}}) + footway(4, {1, 2}, {{"width", "6'"}}) +
                                footway(5, {1, 2}, {{"width", "narrow"}}) + footway(6, {1, 2}, {{"width", "0"}})));
  ASSERT_EQ(result.lines.size(), 6u);
  EXPECT_EQ(result.lines[0].width, 2.0);
  EXPECT_EQ(result.lines[0].level, "-1;0");
  EXPECT_EQ(result.lines[1].width, 2.0);
  EXPECT_EQ(result.lines[1].level, "UG1");
  EXPECT_EQ(result.lines[2].width, 2.5);
  EXPECT_FALSE(result.lines[3].width);
  EXPECT_FALSE(result.lines[4].width);
  EXPECT_FALSE(result.lines[5].width);
  EXPECT_EQ(result.report.widths_ignored, 3u);
}

TEST(Osm, WidthValues) {
  EXPECT_EQ(parse_width_m(" 3.25 m "), 3.25);
  EXPECT_EQ(parse_width_m(".5"), 0.5);
  EXPECT_FALSE(parse_width_m("-2"));
  EXPECT_FALSE(parse_width_m("2 ft"));
  EXPECT_FALSE(parse_width_m("2;3"));
  EXPECT_FALSE(parse_width_m(""));
  EXPECT_FALSE(parse_width_m("inf"));
}

TEST(Osm, ClosedAreasDroppedClosedLoopsKept) {
  OsmOptions pedestrian;  // the old narrow filter: area=yes ways reach the closed-area rule
  pedestrian.filter = OsmTagFilter::pedestrian();
  const auto result = parse(osm(
      way(1, {1, 2, 3, 1}, {{"highway", "pedestrian"}, {"area", "yes"}}) +  // a square: area
      footway(2, {1, 2, 3, 1}) +                                            // closed footway: loop
      way(3, {1, 2, 3, 4, 1}, {{"highway", "service"}, {"amenity", "parking"}}) +  // parking outline
      way(4, {1, 2, 3, 1}, {{"indoor", "corridor"}}) +                      // SIT corridor outline
      way(5, {1, 2, 3, 1}, {{"highway", "pedestrian"}, {"building", "yes"}, {"area", "no"}}) +  // area=no wins
      footway(6, {1, 2, 3}, {{"area", "yes"}})), pedestrian);               // open: a line anyway
  ASSERT_EQ(result.lines.size(), 3u);
  EXPECT_EQ(result.lines[0].id, "osm:way/2");
  EXPECT_EQ(result.lines[0].points.size(), 4u);
  EXPECT_EQ(result.lines[0].points.front(), result.lines[0].points.back());
  EXPECT_EQ(result.lines[1].id, "osm:way/5");
  EXPECT_EQ(result.lines[2].id, "osm:way/6");
  EXPECT_EQ(dropped(result, osm_drop::closed_area), 3u);
}

TEST(Osm, WaysWithOneNodeDropped) {
  // Degenerate but harmless, and real extracts have them: dropped and counted, not an error.
  const auto result = parse(osm(footway(1, {1}) + footway(2, {2, 2}) + footway(3, {}) + footway(4, {1, 2})));
  ASSERT_EQ(result.lines.size(), 1u);
  EXPECT_EQ(dropped(result, osm_drop::fewer_than_two_nodes), 3u);
}

TEST(Osm, MissingNodesAreAnErrorOrCutTheWayWhenSkipping) {
  const std::string text = osm(footway(1, {1, 2, 99, 3, 4}) + footway(2, {1, 98, 3}));
  EXPECT_NE(error_of(text).find("way 1: refers to node 99, which is not in the file"), std::string::npos)
      << error_of(text);
  // 99 and 98 are not in the file (clipped extract): way 1 is cut into 1-2 and 3-4, way 2 keeps
  // no two consecutive nodes and is dropped.
  OsmOptions skip;
  skip.skip_bad_ways = true;
  const auto result = parse(text, skip);
  ASSERT_EQ(result.lines.size(), 2u);
  EXPECT_EQ(result.lines[0].id, "osm:way/1");
  EXPECT_EQ(result.lines[1].id, "osm:way/1");
  EXPECT_EQ(result.lines[0].points.size(), 2u);
  EXPECT_EQ(result.report.missing_node_refs, 2u);
  EXPECT_EQ(result.report.ways_kept, 1u);
  EXPECT_EQ(dropped(result, osm_drop::missing_nodes), 1u);
}

TEST(Osm, NodesAfterWaysAndUnsortedIdsAreFound) {
  const std::string text = "<osm>\n" + footway(1, {30, 10, 20}) +
                           " <node id=\"20\" lat=\"1\" lon=\"2\"/>\n <node id=\"10\" lat=\"1\" lon=\"1\"/>\n"
                           " <node id=\"30\" lat=\"2\" lon=\"1\"/>\n</osm>";
  const auto result = parse(text);
  ASSERT_EQ(result.lines.size(), 1u);
  EXPECT_NEAR(result.origin->lat, 1.5, 1e-12);
  EXPECT_NEAR(result.origin->lon, 1.5, 1e-12);
  EXPECT_GT(result.lines[0].points[0].y(), result.lines[0].points[1].y());  // 30 north of 10
}

TEST(Osm, DeletedObjectsAndRelationsIgnored) {
  const auto result = parse(osm(footway(1, {1, 2}) +
                                " <way id=\"2\" action=\"delete\"><nd ref=\"1\"/><nd ref=\"3\"/>"
                                "<tag k=\"highway\" v=\"footway\"/></way>\n"
                                " <relation id=\"5\"><member type=\"way\" ref=\"1\" role=\"\"/></relation>\n"));
  EXPECT_EQ(result.lines.size(), 1u);
  EXPECT_EQ(result.report.ways_read, 1u);
  EXPECT_EQ(result.report.relations_skipped, 1u);
}

TEST(Osm, LatLonOutOfRangeNamesFileLineAndNode) {
  const std::string bad_lat = osm(footway(1, {1, 2}), " <node id=\"123\" lat=\"91.5\" lon=\"10\"/>\n");
  EXPECT_EQ(error_of(bad_lat), "test.osm:10: node 123: lat 91.5 out of range [-90, 90]");
  const std::string bad_lon = osm("", " <node id=\"124\" lat=\"1\" lon=\"-180.5\"/>\n");
  EXPECT_EQ(error_of(bad_lon), "test.osm:10: node 124: lon -180.5 out of range [-180, 180]");
  EXPECT_EQ(error_of(osm("", " <node id=\"125\" lat=\"north\" lon=\"1\"/>\n")),
            "test.osm:10: node 125: attribute lat=\"north\" is not a number");
  EXPECT_EQ(error_of(osm("", " <node id=\"126\" lon=\"1\"/>\n")), "test.osm:10: node 126: missing attribute 'lat'");
  EXPECT_EQ(error_of(osm(" <way id=\"8\">\n  <nd/>\n </way>\n")), "test.osm:11: way 8 <nd>: missing attribute 'ref'");
}

TEST(Osm, TruncatedAndMalformedXmlAreClearErrors) {
  const std::string whole = osm(footway(1, {1, 2}));
  EXPECT_NE(error_of(whole.substr(0, whole.find("</way>") + 3)).find("test.osm:10: the element <way> opened here is not closed"),
            std::string::npos);
  EXPECT_NE(error_of(whole.substr(0, whole.find("</osm>"))).find("the root <osm> is not closed"), std::string::npos);
  EXPECT_NE(error_of(whole.substr(0, whole.find("lon=\"-97.000\"/>") + 8)).find("test.osm:4: the element <node>"),
            std::string::npos);
  EXPECT_NE(error_of("").find("no <osm> element"), std::string::npos);
  EXPECT_NE(error_of("<gpx></gpx>").find("root element is <gpx>, expected <osm>"), std::string::npos);
  EXPECT_NE(error_of(std::string("<osm>\0\1\2", 8)).find("binary data"), std::string::npos);
  // Malformed inside an element: tinyxml2's error with the line inside the element.
  EXPECT_NE(error_of(osm(" <way id=\"8\">\n  <nd ref=\"1\"/>\n  <tag k=\"a\" v=\"b\">\n </way>\n")).find("test.osm:12: <way>: malformed XML: closing tag does not match"),
            std::string::npos);
  EXPECT_NE(error_of("<osm>\n</node>\n</osm>").find("test.osm:2: unexpected closing tag </node>"), std::string::npos);
}

TEST(Osm, CommentsEntitiesAndQuotedAngleBrackets) {
  const auto result = parse(osm("<!-- a <way> in a comment </way> -->\n" +
                                footway(1, {1, 2}, {{"name", "Smith &amp; Sons &gt; 2"}, {"note", "a>b"}})));
  ASSERT_EQ(result.lines.size(), 1u);
  EXPECT_EQ(result.lines[0].name, "Smith & Sons > 2");
}

TEST(Osm, TextLargerThanOneChunkStreamsWithProgress) {
  // About 12 MB: crosses the reader's 4 MB chunks several times, elements split across them.
  std::string text = "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n";
  const int n = 60000;
  for (int i = 1; i <= n; ++i)
    text += " <node id=\"" + std::to_string(i) + "\" lat=\"" + std::to_string(10.0 + i * 1e-6) +
            "\" lon=\"20.0\" user=\"someone with a long name\" uid=\"12345\" visible=\"true\" version=\"3\" "
            "changeset=\"2185759\" timestamp=\"2009-08-18T07:24:17Z\"/>\n";
  std::string ways;
  for (int i = 1; i + 1 <= n; i += 2)
    ways += " <way id=\"" + std::to_string(i) + "\">\n  <nd ref=\"" + std::to_string(i) + "\"/>\n  <nd ref=\"" +
            std::to_string(i + 1) + "\"/>\n  <tag k=\"highway\" v=\"footway\"/>\n </way>\n";
  text += ways + "</osm>\n";
  ASSERT_GT(text.size(), 12'000'000u);
  std::vector<std::size_t> calls;
  OsmOptions options;
  options.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, text.size());
    calls.push_back(done);
  };
  const auto result = parse(text, options);
  EXPECT_EQ(result.report.nodes_read, static_cast<std::size_t>(n));
  EXPECT_EQ(result.lines.size(), static_cast<std::size_t>(n / 2));
  EXPECT_EQ(result.report.missing_node_refs, 0u);
  ASSERT_GE(calls.size(), 4u);
  EXPECT_EQ(calls.back(), text.size());
  EXPECT_TRUE(std::is_sorted(calls.begin(), calls.end()));
  // The last way, read across a chunk boundary or not, joins nodes n-1 and n: 0.111 m apart.
  EXPECT_NEAR((result.lines.back().points[1] - result.lines.back().points[0]).norm(), 0.1106, 0.001);
}

TEST(Osm, ReadsFilesAndNamesThem) {
  const auto path = std::filesystem::temp_directory_path() / "routegraph-test-osm-truncated.osm";
  const std::string whole = osm(footway(1, {1, 2}));
  {
    std::ofstream(path, std::ios::binary) << whole;
  }
  EXPECT_EQ(read_osm_lines(path).lines.size(), 1u);
  {
    std::ofstream(path, std::ios::binary) << whole.substr(0, whole.size() / 2);
  }
  try {
    read_osm_lines(path);
    ADD_FAILURE() << "truncated file read without error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), path.string());
    EXPECT_TRUE(error.line());
    EXPECT_NE(std::string(error.what()).find("truncated"), std::string::npos) << error.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(read_osm_lines(path), InputError);  // missing file
}

TEST(Osm, BridgesTunnelsAndLayersGiveTheLineItsLayer) {
  const auto result = parse(osm(way(10, {1, 2}, {{"highway", "footway"}, {"bridge", "yes"}}) +
                                way(11, {2, 3}, {{"highway", "footway"}, {"tunnel", "building_passage"}}) +
                                way(12, {3, 4}, {{"highway", "footway"}, {"layer", "-2"}, {"bridge", "yes"}}) +
                                way(13, {4, 1}, {{"highway", "footway"}, {"bridge", "no"}, {"layer", "x"}})));
  ASSERT_EQ(result.lines.size(), 4u);
  EXPECT_EQ(result.lines[0].layer, 1);   // bridge
  EXPECT_EQ(result.lines[1].layer, -1);  // tunnel
  EXPECT_EQ(result.lines[2].layer, -2);  // layer wins
  EXPECT_EQ(result.lines[3].layer, 0);   // bridge=no, a layer that is no number
}

}  // namespace
}  // namespace routegraph::importers
