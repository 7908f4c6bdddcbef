// The OSM reader on the real files in /work/shared/data/osm (skipped when absent), and the
// campus network through build_graph once importers/polylines exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "routegraph/importers/osm/osm.hpp"
#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/validation/issue.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::importers {
namespace {

std::filesystem::path shared_osm(const char* name) { return std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "osm" / name; }

#define REQUIRE_SHARED(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data file absent: " << (path)

double total_length(const std::vector<SourceLine>& lines) {
  double sum = 0.0;
  for (const auto& line : lines) sum += model::polyline_length(line.points);
  return sum;
}

TEST(OsmSharedData, TinyFile) {
  const auto path = shared_osm("tiny.osm");
  REQUIRE_SHARED(path);
  const auto result = read_osm_lines(path);
  EXPECT_EQ(result.report.nodes_read, 3u);
  EXPECT_EQ(result.report.ways_read, 1u);
  EXPECT_EQ(result.report.relations_skipped, 1u);
  ASSERT_EQ(result.lines.size(), 1u);
  EXPECT_EQ(result.lines[0].id, "osm:way/81116283");
  EXPECT_EQ(result.lines[0].name, "Harry Ransom Trail");
  // Origin: midway between the way's two nodes; the way is about 383 m long.
  ASSERT_TRUE(result.origin);
  EXPECT_NEAR(result.origin->lat, 0.5 * (30.3840168 + 30.3857290), 1e-9);
  EXPECT_NEAR(result.origin->lon, 0.5 * (-97.7282100 + -97.7316754), 1e-9);
  EXPECT_NEAR(model::polyline_length(result.lines[0].points), 383.4, 0.5);
  EXPECT_NEAR((result.lines[0].points[0] + result.lines[0].points[1]).norm(), 0.0, 0.01);
}

TEST(OsmSharedData, CampusLines) {
  const auto path = shared_osm("pickle-research-campus.osm");
  REQUIRE_SHARED(path);
  OsmOptions pedestrian;  // the figures of the old default filter (issue 4); walk: below
  pedestrian.filter = OsmTagFilter::pedestrian();
  const auto result = read_osm_lines(path, pedestrian);
  const auto& report = result.report;
  EXPECT_EQ(report.nodes_read, 11866u);
  EXPECT_EQ(report.ways_read, 1783u);
  EXPECT_EQ(report.relations_skipped, 20u);
  EXPECT_EQ(report.missing_node_refs, 0u);
  // Measured 2024: 1038 ways kept (mostly highway=service), 724 filtered, 20 closed areas
  // (parking lots and the like), 1 way of one node.
  EXPECT_EQ(report.ways_kept, 1038u);
  EXPECT_EQ(report.ways_dropped.at(osm_drop::filtered_by_tags), 724u);
  EXPECT_EQ(report.ways_dropped.at(osm_drop::closed_area), 20u);
  EXPECT_EQ(report.ways_dropped.at(osm_drop::fewer_than_two_nodes), 1u);
  EXPECT_EQ(report.ways_kept + report.ways_dropped.at(osm_drop::filtered_by_tags) + report.ways_dropped.at(osm_drop::closed_area) +
                report.ways_dropped.at(osm_drop::fewer_than_two_nodes),
            report.ways_read);
  EXPECT_NEAR(total_length(result.lines) / 1000.0, 164.4, 0.5);  // km
  // Every point within the campus' few kilometres of the origin.
  for (const auto& line : result.lines)
    for (const auto& p : line.points) ASSERT_LT(p.norm(), 6000.0) << line.id;

  // Only footways and paths: far fewer lines.
  OsmOptions walk;
  walk.filter = OsmTagFilter::parse("highway=footway|path|steps");
  const auto walkways = read_osm_lines(path, walk);
  EXPECT_GT(walkways.lines.size(), 20u);
  EXPECT_LT(walkways.lines.size(), 60u);
}

TEST(OsmSharedData, CampusBuildsAValidGraph) {
  const auto path = shared_osm("pickle-research-campus.osm");
  REQUIRE_SHARED(path);
  OsmOptions pedestrian;
  pedestrian.filter = OsmTagFilter::pedestrian();
  const auto result = read_osm_lines(path, pedestrian);
  auto [graph, build_report] = build_graph(result.lines, BuildOptions{});
  graph.origin = result.origin;
  const auto validation = validation::validate(graph);
  for (const auto& issue : validation.issues)
    EXPECT_NE(issue.severity, validation::Severity::error) << issue.check_id << " " << issue.element_id << ": " << issue.message;
  // Measured: the pedestrian filter leaves the service roads and paths that the filtered
  // tertiary/secondary roads joined: 1038 lines in many pieces; the largest piece has 278 of
  // them, ~910 nodes, ~1100 corridors, 39.6 km of the 164 km.
  EXPECT_GT(build_report.lines_used, 250u);
  EXPECT_GT(graph.corridors.size(), 900u);
  EXPECT_GT(graph.nodes.size(), 750u);
  double length = 0.0;
  for (const auto& corridor : graph.corridors) length += model::corridor_length(graph, corridor);
  EXPECT_GT(length / 1000.0, 35.0);
  EXPECT_LT(length / 1000.0, 45.0);
  std::set<std::string> sources;
  for (const auto& corridor : graph.corridors) sources.insert(corridor.provenance.begin(), corridor.provenance.end());
  EXPECT_EQ(sources.size(), build_report.lines_used);
  for (const auto& id : sources) EXPECT_EQ(id.rfind("osm:way/", 0), 0u) << id;

  // With every highway the campus is one network: nearly all of its ~310 km in one component.
  OsmOptions roads;
  roads.filter = OsmTagFilter::parse("highway");
  const auto all = read_osm_lines(path, roads);
  const model::Graph road_graph = build_graph(all.lines).graph;
  double road_length = 0.0;
  for (const auto& corridor : road_graph.corridors) road_length += model::corridor_length(road_graph, corridor);
  EXPECT_GT(road_length, 0.95 * total_length(all.lines));
  EXPECT_FALSE(validation::has_errors(validation::validate(road_graph).issues));
}

}  // namespace
}  // namespace routegraph::importers

namespace routegraph::importers {
namespace {

// The default since issue 14, OSMnx's walk filter: the roads join the paths, one network of
// about 259 km (OSMnx's graph_from_xml on the same ways: 259.0 km, docs/importers.md).
TEST(OsmSharedData, CampusWalkDefaultIsOneNetwork) {
  const auto path = shared_osm("pickle-research-campus.osm");
  REQUIRE_SHARED(path);
  const auto result = read_osm_lines(path);
  EXPECT_EQ(result.report.ways_read - result.report.ways_dropped.at(osm_drop::filtered_by_tags), 1187u);  // as OSMnx
  auto [graph, build_report] = build_graph(result.lines, BuildOptions{});
  EXPECT_NEAR(model::total_length(graph) / 1000.0, 258.8, 0.5);
  EXPECT_LT(build_report.nodes_in_smaller_components, 150u);
}

}  // namespace
}  // namespace routegraph::importers
