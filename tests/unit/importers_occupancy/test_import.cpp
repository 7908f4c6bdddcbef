// Occupancy maps -> route graphs: synthetic maps with known answers and the two real maps.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>

#include "map_writer.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/occupancy/occupancy.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::importers {
namespace {

using test::MapWriter;

std::map<std::string, int> degrees(const model::Graph& graph) {
  std::map<std::string, int> degree;
  for (const auto& node : graph.nodes) degree[node.id] = 0;
  for (const auto& corridor : graph.corridors) ++degree[corridor.from], ++degree[corridor.to];
  return degree;
}

const model::Node* node_of_degree(const model::Graph& graph, int wanted) {
  const auto degree = degrees(graph);
  for (const auto& node : graph.nodes)
    if (degree.at(node.id) == wanted) return &node;
  return nullptr;
}

void expect_quality(const OccupancyImport& result) {
  EXPECT_GE(result.quality.worst_free_share, 0.99) << result.quality.worst_free_corridor;
  EXPECT_TRUE(result.quality.connected);
  EXPECT_GE(result.quality.width_consistent_share, 0.99);
  EXPECT_TRUE(result.quality.passed);
}

TEST(OccupancyImport, PlusCrossingIsOneFourWayNode) {
  // Two 2 m wide corridors crossing at (15, 15).
  const auto yaml = MapWriter(30, 30).carve(2, 14, 28, 16).carve(14, 2, 16, 28).write("plus");
  std::vector<std::string> stages;
  const OccupancyImport result = import_occupancy(yaml, {}, [&](std::string_view stage, double) { stages.emplace_back(stage); });
  ASSERT_EQ(result.graph.nodes.size(), 5u);
  ASSERT_EQ(result.graph.corridors.size(), 4u);
  const model::Node* centre = node_of_degree(result.graph, 4);
  ASSERT_NE(centre, nullptr);
  EXPECT_NEAR(centre->position.x(), 15.0, 0.3);
  EXPECT_NEAR(centre->position.y(), 15.0, 0.3);
  for (const auto& corridor : result.graph.corridors) {
    ASSERT_TRUE(corridor.width);
    EXPECT_NEAR(*corridor.width, 2.0, 0.25) << corridor.id;
    EXPECT_GT(model::corridor_length(result.graph, corridor), 10.0) << corridor.id;
  }
  expect_quality(result);
  EXPECT_GT(result.quality.coverage, 0.95);
  EXPECT_EQ(result.free_space.size(), 1u);
  EXPECT_EQ(stages.front(), "read");
  EXPECT_EQ(stages.back(), "done");
  EXPECT_FALSE(validation::validate(result.graph).has_errors());
}

TEST(OccupancyImport, LCornerIsOneCornerNode) {
  const auto yaml = MapWriter(22, 22).carve(2, 2, 20, 4).carve(18, 2, 20, 20).write("corner");
  const OccupancyImport result = import_occupancy(yaml);
  ASSERT_EQ(result.graph.nodes.size(), 3u);
  ASSERT_EQ(result.graph.corridors.size(), 2u);
  const model::Node* corner = node_of_degree(result.graph, 2);
  ASSERT_NE(corner, nullptr);
  EXPECT_NEAR(corner->position.x(), 19.0, 0.5);
  EXPECT_NEAR(corner->position.y(), 3.0, 0.5);
  expect_quality(result);
}

TEST(OccupancyImport, RingAroundABlockIsALoop) {
  // A 3 m wide ring corridor around a 14 m block; the outline has one hole.
  const auto yaml = MapWriter(24, 24).carve(2, 2, 22, 22).carve(5, 5, 19, 19, 0).write("ring");
  const OccupancyImport result = import_occupancy(yaml);
  ASSERT_EQ(result.free_space.size(), 1u);
  EXPECT_EQ(result.free_space[0].holes.size(), 1u);
  EXPECT_GE(result.graph.nodes.size(), 4u);
  EXPECT_EQ(result.graph.corridors.size(), result.graph.nodes.size());  // one cycle
  for (const auto& [id, degree] : degrees(result.graph)) EXPECT_EQ(degree, 2) << id;
  // 3.05 m of free space; the straight pieces cut the (simplified) corners by up to 0.3 m, so
  // the capped widths are what the band has room for: at most the ring's width.
  for (const auto& corridor : result.graph.corridors) {
    EXPECT_LE(*corridor.width, 3.1) << corridor.id;
    EXPECT_GE(*corridor.width, 2.3) << corridor.id;
  }
  EXPECT_GE(result.quality.band_free_share, 0.99);
  expect_quality(result);
}

TEST(OccupancyImport, SmallNicheIsPruned) {
  // A 2 m corridor with a 1 m wide, 0.6 m deep niche in its upper wall.
  const auto yaml = MapWriter(30, 20).carve(2, 9, 28, 11).carve(14, 10, 15, 11.6).write("niche");
  const OccupancyImport result = import_occupancy(yaml);
  EXPECT_EQ(result.graph.nodes.size(), 2u);
  EXPECT_EQ(result.graph.corridors.size(), 1u);
  EXPECT_GT(result.stats.spurs_pruned, 0u);
  expect_quality(result);
  // Without pruning the niche is a branch.
  OccupancyOptions unpruned;
  unpruned.prune_factor = 0.0;
  EXPECT_GT(import_occupancy(yaml, unpruned).graph.nodes.size(), 2u);
}

TEST(OccupancyImport, RobotRadiusNarrowsWidthsAndSpeckleIsIgnored) {
  // A 2 m corridor with a free speckle beside it and a tiny obstacle inside it.
  MapWriter writer(30, 10);
  writer.carve(2, 4, 28, 6).carve(10, 1, 10.3, 1.3).carve(20, 5, 20.1, 5.1, 0);
  const auto yaml = writer.write("speckle");
  const OccupancyImport plain = import_occupancy(yaml);
  EXPECT_EQ(plain.stats.speckle_free_components, 1u);
  EXPECT_EQ(plain.stats.obstacle_islands_filled, 1u);
  ASSERT_EQ(plain.graph.corridors.size(), 1u);
  OccupancyOptions options;
  options.robot_radius_m = 0.4;
  const OccupancyImport eroded = import_occupancy(yaml, options);
  ASSERT_EQ(eroded.graph.corridors.size(), 1u);
  EXPECT_NEAR(*eroded.graph.corridors[0].width, *plain.graph.corridors[0].width - 0.8, 0.15);
  EXPECT_GT(eroded.stats.eroded_cells, 0u);
}

TEST(OccupancyImport, ObstaclesConnectDiagonallyAndFreeSpaceDoesNot) {
  // Two 2 x 2-cell obstacles in a corridor touching only at a corner are one island (obstacles
  // are 8-connected); two 2 x 2-cell free specks in the wall touching only at a corner are two
  // (free space is 4-connected).
  MapWriter writer(30, 10);
  writer.carve(2, 4, 28, 6).carve(5.0, 5.0, 5.1, 5.1, 0).carve(5.1, 5.1, 5.2, 5.2, 0);
  writer.carve(10.0, 1.0, 10.1, 1.1).carve(10.1, 1.1, 10.2, 1.2);
  const OccupancyImport result = import_occupancy(writer.write("diagonal-touch"));
  EXPECT_EQ(result.stats.obstacle_islands_filled, 1u);
  EXPECT_EQ(result.stats.speckle_free_components, 2u);
  ASSERT_EQ(result.graph.corridors.size(), 1u);
}

TEST(OccupancyImport, HolesBelongToTheirOwnFreeRegion) {
  // Left: a room around a 4 x 2 m block (one hole); right: a comb of five teeth joined at the
  // bottom, whose rows cross the free space up to five times (one region, no hole).
  MapWriter writer(40, 12);
  writer.carve(1, 1, 13, 11).carve(5, 5, 9, 7, 0);
  writer.carve(16, 1, 38, 3);
  for (int tooth = 0; tooth < 5; ++tooth) writer.carve(16 + 4.5 * tooth, 1, 18 + 4.5 * tooth, 11);
  const OccupancyImport result = import_occupancy(writer.write("regions"));
  ASSERT_EQ(result.free_space.size(), 2u);
  for (const FreeSpacePolygon& polygon : result.free_space) {
    double min_x = 1e9;
    for (const model::Vec2& p : polygon.outer) min_x = std::min(min_x, p.x());
    if (min_x < 10.0) {
      ASSERT_EQ(polygon.holes.size(), 1u);
      for (const model::Vec2& p : polygon.holes[0]) {
        EXPECT_GE(p.x(), 4.9);
        EXPECT_LE(p.x(), 9.1);
      }
    } else {
      EXPECT_TRUE(polygon.holes.empty());
    }
  }
  EXPECT_FALSE(validation::validate(result.graph).has_errors());
}

TEST(OccupancyImport, WidthIsCappedWhereTheBandWouldLeaveFreeSpace) {
  // A 3 m corridor pinched to 1.5 m for 4 m of its 26 m: one straight skeleton chain whose
  // median clearance is 1.5 m. Its band must not cross the pinch's walls.
  MapWriter writer(30, 10);
  writer.carve(2, 3.5, 28, 6.5).carve(13, 3.4, 17, 4.25, 0).carve(13, 5.75, 17, 6.6, 0);
  const auto yaml = writer.write("pinch");
  const OccupancyImport capped = import_occupancy(yaml);
  ASSERT_EQ(capped.graph.corridors.size(), 1u);
  ASSERT_TRUE(capped.graph.corridors[0].width);
  EXPECT_NEAR(*capped.graph.corridors[0].width, 1.5, 0.15);
  EXPECT_EQ(capped.stats.widths_capped, 1u);
  EXPECT_GE(capped.quality.band_free_share, 0.99);
  EXPECT_GE(capped.quality.worst_free_share, 0.99);
  // Without the cap (the median of the skeleton alone) the band is twice the pinch.
  OccupancyOptions uncapped;
  uncapped.band_clearance_percentile = 1.0;
  const OccupancyImport median = import_occupancy(yaml, uncapped);
  ASSERT_EQ(median.graph.corridors.size(), 1u);
  EXPECT_NEAR(*median.graph.corridors[0].width, 3.0, 0.25);
  EXPECT_EQ(median.stats.widths_capped, 0u);
  EXPECT_LT(median.quality.band_free_share, 0.9);
}

// A 2 m corridor (y 12..14) with three 6 x 8.8 m rooms below it, each entered through a 0.9 m
// door in the middle of its top wall and furnished with a 1 m table off its centre.
std::string corridor_with_rooms() {
  MapWriter writer(40, 20);
  writer.carve(2, 12, 38, 14);
  for (double x : {4.0, 15.0, 26.0})
    writer.carve(x, 3, x + 6, 11.8).carve(x + 2.55, 11.8, x + 3.45, 12).carve(x + 4.5, 4, x + 5.5, 5, 0);
  return writer.write("rooms");
}

TEST(OccupancyImport, RoomsCollapseToOneNodeThroughTheirDoor) {
  const auto yaml = corridor_with_rooms();
  auto in_room = [](const model::Vec2& p) { return p.y() < 11.8; };
  const OccupancyImport plain = import_occupancy(yaml);
  std::size_t plain_room_nodes = 0;
  for (const auto& node : plain.graph.nodes) plain_room_nodes += in_room(node.position);
  EXPECT_GE(plain_room_nodes, 9u);  // loops around the tables: several nodes per room
  EXPECT_EQ(plain.stats.rooms_collapsed, 0u);

  OccupancyOptions options;
  options.collapse_rooms = true;
  std::vector<std::string> stages;
  const OccupancyImport collapsed = import_occupancy(yaml, options, [&](std::string_view stage, double) { stages.emplace_back(stage); });
  EXPECT_EQ(collapsed.stats.rooms_collapsed, 3u);
  EXPECT_NE(std::find(stages.begin(), stages.end(), "rooms"), stages.end());
  const model::Graph& graph = collapsed.graph;
  const auto degree = degrees(graph);
  std::map<std::string, model::Vec2> position;
  for (const auto& node : graph.nodes) position[node.id] = node.position;
  // One node per room, a dead end joined to the corridor below the room's door.
  std::vector<double> room_x;
  for (const auto& node : graph.nodes)
    if (in_room(node.position)) {
      room_x.push_back(node.position.x());
      EXPECT_EQ(degree.at(node.id), 1) << node.id;
      for (const auto& corridor : graph.corridors)
        if (corridor.from == node.id || corridor.to == node.id) {
          const model::Vec2 door_side = position[corridor.from == node.id ? corridor.to : corridor.from];
          EXPECT_GT(door_side.y(), 12.0) << corridor.id;
          EXPECT_LT(door_side.y(), 14.0) << corridor.id;
        }
    }
  ASSERT_EQ(room_x.size(), 3u);
  std::sort(room_x.begin(), room_x.end());
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(room_x[k], 4.0 + 11.0 * k + 3.0, 2.0);
  // Corridor: two dead ends, three T-junctions at the doors.
  EXPECT_EQ(graph.nodes.size(), 8u);
  EXPECT_EQ(graph.corridors.size(), 7u);
  expect_quality(collapsed);
  EXPECT_FALSE(validation::validate(graph).has_errors());
}

TEST(OccupancyImport, TooNarrowAndBadOptions) {
  const auto yaml = MapWriter(10, 10).carve(2, 4.8, 8, 5.2).write("narrow");  // 0.4 m gap
  EXPECT_THROW(import_occupancy(yaml), InputError);
  OccupancyOptions bad;
  bad.prune_factor = -1;
  EXPECT_THROW(import_occupancy(yaml, bad), ContractError);
  bad = {};
  bad.quality_sample_step_m = 0;
  EXPECT_THROW(import_occupancy(yaml, bad), ContractError);
  bad = {};
  bad.band_clearance_percentile = 1.5;
  EXPECT_THROW(import_occupancy(yaml, bad), ContractError);
}

// Real maps: the figures are printed for the import report and asserted loosely.
struct RealMap {
  const char* file;
  std::size_t min_nodes, max_nodes;
  double min_length_m, min_coverage;
};

void import_real(const RealMap& expected) {
  const std::filesystem::path yaml = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "maps" / expected.file;
  if (!std::filesystem::exists(yaml)) GTEST_SKIP() << yaml << " is absent";
  const OccupancyImport result = import_occupancy(yaml.string());
  const auto& s = result.stats;
  const auto& q = result.quality;
  double length = 0.0;
  for (const auto& corridor : result.graph.corridors) length += model::corridor_length(result.graph, corridor);
  std::cout << expected.file << ": cells free " << s.free_cells << " occupied " << s.occupied_cells << " unknown "
            << s.unknown_cells << "; speckle " << s.speckle_free_components << " islands " << s.obstacle_islands_filled
            << "; rings " << s.rings << " vertices " << s.ring_vertices_traced << " -> " << s.ring_vertices_simplified
            << "; skeleton " << s.skeleton_vertices << " v " << s.skeleton_edges << " e; spurs " << s.spurs_pruned
            << " merged " << s.junctions_merged << " lines " << s.corridor_lines << "\n  graph " << result.graph.nodes.size()
            << " nodes " << result.graph.corridors.size() << " corridors " << length << " m; free " << q.free_share
            << " worst " << q.worst_free_share << " (" << q.worst_free_corridor << ") widths " << q.width_consistent_share
            << " band " << q.band_free_share << " capped " << s.widths_capped << " components " << q.components << " coverage " << q.coverage << " of " << q.corridor_like_cells << "\n";
  EXPECT_GE(result.graph.nodes.size(), expected.min_nodes);
  EXPECT_LE(result.graph.nodes.size(), expected.max_nodes);
  EXPECT_GE(q.worst_free_share, 0.99) << q.worst_free_corridor;
  EXPECT_TRUE(q.connected);
  EXPECT_GE(q.width_consistent_share, 0.9);
  EXPECT_GE(q.free_share, 0.999);
  EXPECT_GE(q.band_free_share, 0.95);  // the width cap: 0.98 (gdc-2), 0.97 (intel); 0.32 / 0.50 without
  EXPECT_GE(result.graph.corridors.size(), result.graph.nodes.size());  // loops around obstacles
  EXPECT_GE(length, expected.min_length_m);
  EXPECT_GE(q.coverage, expected.min_coverage);
  EXPECT_FALSE(validation::validate(result.graph).has_errors());
}

// Measured (this importer, defaults): gdc-2 145 nodes, 170 corridors, 537 m, coverage 0.92;
// intel (0.05 m cells, registered to drives/intel-corrected.log.gz) 187 nodes, 213 corridors,
// 392 m, coverage 0.87. (At the old 0.1 m cells: 348 nodes, 414 corridors, 841 m, 0.76.)
TEST(OccupancyImport, GatesDellComplexFloor2) { import_real({"gdc-2.yaml", 80, 300, 450.0, 0.85}); }
TEST(OccupancyImport, IntelResearchLab) { import_real({"intel.yaml", 100, 380, 330.0, 0.8}); }

// With --robot-radius the widths are those left for the robot's centre, and the quality report
// must judge them against the map less that radius (it once judged them against the whole
// clearance: widths consistent 0.26, coverage 0.47 on intel with 0.3 m at the old 0.1 m cells).
// 0.15 m on today's 0.05 m map is the same robot relative to the corridors (0.3 m there: 37
// nodes, coverage 0.50).
TEST(OccupancyImport, QualityWithARobotRadiusJudgesTheErodedSpace) {
  const std::filesystem::path yaml = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "maps" / "intel.yaml";
  if (!std::filesystem::exists(yaml)) GTEST_SKIP() << yaml << " is absent";
  OccupancyOptions options;
  options.robot_radius_m = 0.15;
  const OccupancyImport result = import_occupancy(yaml.string(), options);
  EXPECT_TRUE(result.quality.passed);
  EXPECT_GE(result.quality.width_consistent_share, 0.9);  // measured 1.00
  EXPECT_GE(result.quality.band_free_share, 0.95);        // measured 0.985
  EXPECT_GE(result.quality.coverage, 0.7);                // measured 0.72
}

// CGAL breaks ties by memory address in places; the importer must not depend on that.
TEST(OccupancyImport, SameMapSameGraphWithinOneProcess) {
  const std::filesystem::path yaml = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "maps" / "intel.yaml";
  if (!std::filesystem::exists(yaml)) GTEST_SKIP() << yaml << " is absent";
  const OccupancyImport first = import_occupancy(yaml.string());
  const OccupancyImport second = import_occupancy(yaml.string());
  ASSERT_EQ(first.corridor_lines.size(), second.corridor_lines.size());
  for (std::size_t i = 0; i < first.corridor_lines.size(); ++i) {
    ASSERT_EQ(first.corridor_lines[i].points, second.corridor_lines[i].points) << i;
    ASSERT_EQ(first.corridor_lines[i].width, second.corridor_lines[i].width) << i;
  }
  EXPECT_EQ(first.graph.nodes.size(), second.graph.nodes.size());
}

}  // namespace
}  // namespace routegraph::importers
