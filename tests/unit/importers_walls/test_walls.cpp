// SVG wall plans -> route graphs: small plans with known answers, the bad inputs, and a real
// map round trip (the free space of the gdc-2 occupancy import drawn as a wall plan).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "routegraph/error.hpp"
#include "routegraph/importers/walls/walls.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::importers {
namespace {

using ::testing::HasSubstr;

std::filesystem::path write_plan(const std::string& name, const std::string& body, const std::string& root = "") {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("routegraph-walls-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(folder);
  const auto path = folder / (name + ".svg");
  std::ofstream(path) << "<svg xmlns=\"http://www.w3.org/2000/svg\"" << root << ">\n" << body << "</svg>\n";
  return path;
}

WallPlanOptions metres() {
  WallPlanOptions options;
  options.scale_m_per_unit = 1.0;  // one user unit = 1 m
  return options;
}

std::map<std::string, int> degrees(const model::Graph& graph) {
  std::map<std::string, int> degree;
  for (const auto& node : graph.nodes) degree[node.id] = 0;
  for (const auto& corridor : graph.corridors) ++degree[corridor.from], ++degree[corridor.to];
  return degree;
}

void expect_quality(const OccupancyImport& result) {
  EXPECT_GE(result.quality.worst_free_share, 0.99) << result.quality.worst_free_corridor;
  EXPECT_TRUE(result.quality.connected);
  EXPECT_TRUE(result.quality.passed);
  EXPECT_FALSE(validation::validate(result.graph).has_errors());
}

TEST(WallPlan, LCorridorIsOneCornerNode) {
  // An L of 2 m corridors as the (unmarked) boundary: the largest closed shape. SVG y down,
  // so the corner (19, 1) of the drawing is (19, -1) in the graph.
  const auto plan = write_plan("l", R"svg(<polygon points="0,0 20,0 20,20 18,20 18,2 0,2" fill="none" stroke="black" stroke-width="0.1"/>)svg");
  std::vector<std::string> stages;
  const WallsImport result = import_walls(plan, metres(), {}, [&](std::string_view stage, double) { stages.emplace_back(stage); });
  EXPECT_EQ(result.plan.boundary, "polygon#1");
  EXPECT_EQ(result.plan.boundary_from, "largest closed shape");
  EXPECT_NEAR(result.plan.width_m, 20.0, 1e-9);
  const model::Graph& graph = result.occupancy.graph;
  ASSERT_EQ(graph.nodes.size(), 3u);
  ASSERT_EQ(graph.corridors.size(), 2u);
  for (const auto& [id, degree] : degrees(graph))
    if (degree == 2) {
      const std::string& corner_id = id;  // clang 14 cannot capture a structured binding
      const auto& corner = *std::find_if(graph.nodes.begin(), graph.nodes.end(), [&](const auto& n) { return n.id == corner_id; });
      EXPECT_NEAR(corner.position.x(), 19.0, 0.5);
      EXPECT_NEAR(corner.position.y(), -1.0, 0.5);
    }
  // 2 m minus the 0.1 m stroke; the cap narrows a leg whose straight line cuts the corner.
  for (const auto& corridor : graph.corridors) {
    EXPECT_LE(*corridor.width, 1.95) << corridor.id;
    EXPECT_GE(*corridor.width, 1.4) << corridor.id;
  }
  expect_quality(result.occupancy);
  EXPECT_EQ(stages.front(), "read");
  EXPECT_EQ(stages[1], "rasterise");
  EXPECT_EQ(stages.back(), "done");
}

TEST(WallPlan, CorridorWithTwoRoomsThroughDoors) {
  // A 20 x 10 m floor: a 2 m corridor along the top (SVG y 0..2), two 10 x 8 m rooms below it,
  // each entered by a 1 m door (gaps in the corridor wall at x 4..5 and 14..15).
  const auto plan = write_plan("rooms", R"svg(
  <rect id="outline" data-role="boundary" x="0" y="0" width="20" height="10" fill="#eee" stroke="black" stroke-width="0.2"/>
  <g stroke="black" stroke-width="0.1" fill="none">
    <polyline points="0,2 4,2"/><polyline points="5,2 14,2"/><polyline points="15,2 20,2"/>
    <line x1="10" y1="2" x2="10" y2="10"/>
    <path data-role="ignore" d="M 4 2 A 1 1 0 0 1 5 3"/>
  </g>)svg");
  const WallsImport result = import_walls(plan, metres());
  EXPECT_EQ(result.plan.boundary, "rect#outline");
  EXPECT_EQ(result.plan.boundary_from, "data-role");
  EXPECT_EQ(result.plan.walls, 4u);
  EXPECT_EQ(result.plan.ignored, 1u);
  EXPECT_EQ(result.plan.obstacles, 0u);
  const model::Graph& graph = result.occupancy.graph;
  expect_quality(result.occupancy);
  // The corridor: one line of nodes along y = -1 spanning most of the 20 m.
  double corridor_min_x = 1e9, corridor_max_x = -1e9;
  int in_left_room = 0, in_right_room = 0;
  for (const auto& node : graph.nodes) {
    if (std::abs(node.position.y() + 1.0) < 0.4) {
      corridor_min_x = std::min(corridor_min_x, node.position.x());
      corridor_max_x = std::max(corridor_max_x, node.position.x());
    }
    if (node.position.y() < -2.5) (node.position.x() < 10 ? in_left_room : in_right_room)++;
  }
  EXPECT_LT(corridor_min_x, 2.0);
  EXPECT_GT(corridor_max_x, 18.0);
  EXPECT_GE(in_left_room, 1);
  EXPECT_GE(in_right_room, 1);
  // Each door is a passage: the rooms hang from the corridor, nothing crosses the room wall.
  for (const auto& corridor : graph.corridors) {
    const auto points = model::corridor_polyline(graph, corridor);
    const bool left = points.front().x() < 10 && points.back().x() < 10;
    const bool right = points.front().x() > 10 && points.back().x() > 10;
    const bool in_rooms = points.front().y() < -2.5 && points.back().y() < -2.5;
    if (in_rooms) EXPECT_TRUE(left || right) << corridor.id;
  }
}

TEST(WallPlan, RingAroundAFilledBlock) {
  // A 24 m square with a filled 18 m block inside (SVG's default fill is black): a 3 m ring.
  const auto plan = write_plan("ring", R"svg(<rect x="0" y="0" width="24" height="24" fill="none" stroke="black" stroke-width="0.1"/>
  <rect x="3" y="3" width="18" height="18" stroke="none"/>)svg");
  const WallsImport result = import_walls(plan, metres());
  EXPECT_EQ(result.plan.obstacles, 1u);
  ASSERT_EQ(result.occupancy.free_space.size(), 1u);
  EXPECT_EQ(result.occupancy.free_space[0].holes.size(), 1u);
  const model::Graph& graph = result.occupancy.graph;
  EXPECT_GE(graph.nodes.size(), 4u);
  EXPECT_EQ(graph.corridors.size(), graph.nodes.size());
  for (const auto& [id, degree] : degrees(graph)) EXPECT_EQ(degree, 2) << id;
  for (const auto& corridor : graph.corridors) {
    EXPECT_LE(*corridor.width, 3.0) << corridor.id;
    EXPECT_GE(*corridor.width, 2.2) << corridor.id;
  }
  expect_quality(result.occupancy);
}

TEST(WallPlan, RoundPillarIsAnObstacle) {
  // A 24 m square hall with a round pillar of radius 4 m in the middle (a <circle>, filled by
  // SVG's default): the pillar's cells are occupied, the free space gets one hole and the
  // graph is a ring around it.
  const auto plan = write_plan("pillar", R"svg(<rect x="0" y="0" width="24" height="24" fill="none" stroke="black" stroke-width="0.1"/>
  <circle cx="12" cy="12" r="4"/>)svg");
  const WallPlanRaster raster = read_wall_plan(plan, metres());
  EXPECT_EQ(raster.report.obstacles, 1u);
  const OccupancyMap& map = raster.map;
  const auto cell_at = [&](double x, double y) {  // plan metres, y up
    const model::Vec2 g = model::Vec2(x, y) - map.origin;
    return map.at(static_cast<int>(g.x() / map.resolution_m), static_cast<int>(g.y() / map.resolution_m));
  };
  EXPECT_EQ(cell_at(12.0, -12.0), Cell::occupied);   // the centre
  EXPECT_EQ(cell_at(15.5, -12.0), Cell::occupied);   // inside the rim
  EXPECT_EQ(cell_at(16.5, -12.0), Cell::free);       // just outside
  const WallsImport result = import_walls(plan, metres());
  ASSERT_EQ(result.occupancy.free_space.size(), 1u);
  EXPECT_EQ(result.occupancy.free_space[0].holes.size(), 1u);
  for (const auto& [id, degree] : degrees(result.occupancy.graph)) EXPECT_EQ(degree, 2) << id;
  expect_quality(result.occupancy);
}

TEST(WallPlan, LineFromFarAwayIsDefinedBehaviour) {
  // Fuzz finding (fuzz_wall_plan): a wall whose end lies at x = 1e122 made the cell index
  // 4.8e119, cast to int (undefined behaviour; the sanitized build aborts on it).
  const auto plan = write_plan("far", R"svg(<rect data-role="boundary" x="0" y="0" width="24" height="24" fill="none" stroke="black" stroke-width="0.1"/>
  <line x1="1e122" y1="12" x2="12" y2="12" stroke="black" stroke-width="0.5"/>)svg");
  const WallPlanRaster raster = read_wall_plan(plan, metres());
  const OccupancyMap& map = raster.map;
  const auto cell_at = [&](double x, double y) {  // plan metres, y up
    const model::Vec2 g = model::Vec2(x, y) - map.origin;
    return map.at(static_cast<int>(g.x() / map.resolution_m), static_cast<int>(g.y() / map.resolution_m));
  };
  // Defined behaviour and the rest of the plan intact. (Whether cells on the wall are occupied
  // is not asserted: a distance to a segment 1e122 long has no precision left.)
  EXPECT_EQ(cell_at(6.0, -12.0), Cell::free);  // before its near end
  EXPECT_EQ(cell_at(18.0, -6.0), Cell::free);
  EXPECT_EQ(cell_at(0.0, -12.0), Cell::occupied);  // the boundary
}

TEST(WallPlan, ControlPointsGeoReferenceTheGraph) {
  // The L of LCorridorIsOneCornerNode placed by two control points 20 m apart east-west (about
  // 0.000256 deg of longitude at 30 deg N): the graph is in ENU metres at the first and carries
  // that origin.
  const auto plan = write_plan("l", R"svg(<polygon points="0,0 20,0 20,20 18,20 18,2 0,2" fill="none" stroke="black" stroke-width="0.1"/>)svg");
  WallPlanOptions options;
  options.control_points = {{{0, 0}, 30.0, -97.0}, {{20, 0}, 30.0, -97.0 + 20.0 / 96486.0}};
  const WallsImport result = import_walls(plan, options);
  ASSERT_TRUE(result.plan.origin);
  const model::Graph& graph = result.occupancy.graph;
  ASSERT_TRUE(graph.origin);
  EXPECT_NEAR(graph.origin->lat, 30.0, 1e-9);
  EXPECT_NEAR(graph.origin->lon, -97.0, 1e-9);
  EXPECT_NEAR(result.plan.scale_m_per_unit, 1.0, 0.01);
  EXPECT_EQ(graph.nodes.size(), 3u);
}

TEST(WallPlan, TransformsViewBoxAndMarkedLength) {
  // The L of the first test drawn in a group scaled by 2 and moved by (100, 50); a scale bar
  // (ignored as a wall) of 10 drawn units = 20 root units gives 10 m: 0.5 m per root unit.
  // The stroke of 0.25 group units is 0.5 root units = 0.25 m.
  const auto plan = write_plan("transform", R"svg(
  <g transform="translate(100,50) scale(2)">
    <polygon points="0,0 20,0 20,20 18,20 18,2 0,2" fill="none" stroke="black" stroke-width="0.25"/>
    <line data-role="ignore" data-length-m="10" x1="0" y1="30" x2="10" y2="30"/>
  </g>)svg");
  const WallsImport result = import_walls(plan, {});
  EXPECT_NEAR(result.plan.scale_m_per_unit, 0.5, 1e-9);
  EXPECT_EQ(result.plan.scale_from, "data-length-m on line#2");
  const model::Graph& graph = result.occupancy.graph;
  ASSERT_EQ(graph.nodes.size(), 3u);
  // Corner (19, 1) in group units -> root (138, 52) -> metres (69, -26).
  bool corner = false;
  for (const auto& [id, degree] : degrees(graph))
    if (degree == 2)
      for (const auto& node : graph.nodes)
        if (node.id == id) {
          corner = true;
          EXPECT_NEAR(node.position.x(), 69.0, 0.5);
          EXPECT_NEAR(node.position.y(), -26.0, 0.5);
        }
  EXPECT_TRUE(corner);
  // 2 m corridor minus a 0.125 m half stroke on either side.
  for (const auto& corridor : graph.corridors) EXPECT_NEAR(*corridor.width, 1.75, 0.3) << corridor.id;
}

TEST(WallPlan, WallsThinnerThanACellDoNotLeak) {
  // Two rooms side by side separated by a hairline wall without a door: two free components,
  // and no corridor crosses the wall.
  const auto plan = write_plan("hairline", R"svg(<rect data-role="boundary" x="0" y="0" width="20" height="4" fill="none" stroke-width="0.01" stroke="black"/>
  <line x1="8.02" y1="0" x2="8.02" y2="4" stroke="black" stroke-width="0.001"/>)svg");
  const WallsImport result = import_walls(plan, metres());
  EXPECT_EQ(result.occupancy.free_space.size(), 2u);
  const model::Graph& graph = result.occupancy.graph;
  ASSERT_FALSE(graph.corridors.empty());
  for (const auto& corridor : graph.corridors) {
    const auto points = model::corridor_polyline(graph, corridor);
    EXPECT_EQ(points.front().x() < 8.02, points.back().x() < 8.02) << corridor.id;
  }
}

void expect_input_error(const std::string& body, const std::string& wanted, const WallPlanOptions& options = metres()) {
  const auto plan = write_plan("bad", body);
  try {
    import_walls(plan, options);
    ADD_FAILURE() << "no error for " << body;
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr(wanted));
    EXPECT_THAT(error.what(), HasSubstr("bad.svg"));
    EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos);
  }
}

TEST(WallPlan, BadPlans) {
  expect_input_error(R"svg(<text x="1" y="1">nothing drawn</text>)svg", "no walls and no boundary");
  expect_input_error(R"svg(<line data-role="ignore" x1="0" y1="0" x2="1" y2="0"/>)svg", "no walls and no boundary");
  expect_input_error(R"svg(<rect x="0" y="0" width="10" height="10" fill="none"/>)svg", "no scale", WallPlanOptions{});
  expect_input_error(R"svg(<polyline data-role="boundary" points="0,0 10,0 10,10"/>)svg", "polyline#1: the boundary must be closed");
  expect_input_error(R"svg(<line x1="0" y1="0" x2="10" y2="0"/><line x1="0" y1="5" x2="10" y2="5"/>)svg", "no boundary");
  expect_input_error(R"svg(<rect x="0" y="0" width="10" height="10" fill="none"/><line x1="5" y1="5" x2="15" y2="5"/>)svg",
                     "line#2: lies outside the largest closed shape rect#1");
  expect_input_error(R"svg(<rect data-role="boundary" x="0" y="0" width="10" height="10"/><rect data-role="obstacle" x="-1" y="-1" width="12" height="12"/>)svg",
                     "no free space");
  expect_input_error(R"svg(<rect data-role="room" x="0" y="0" width="10" height="10"/>)svg", "data-role must be");
  expect_input_error(R"svg(<rect x="0" y="0" width="10" height="10" fill="none" stroke-width="thick"/>)svg", "stroke-width");
  WallPlanOptions huge = metres();
  huge.scale_m_per_unit = 1000.0;
  expect_input_error(R"svg(<rect x="0" y="0" width="10" height="10" fill="none"/>)svg", "cells", huge);
  WallPlanOptions bad = metres();
  bad.resolution_m = 0;
  EXPECT_THROW(import_walls(write_plan("ok", R"svg(<rect x="0" y="0" width="10" height="10" fill="none"/>)svg"), bad), ContractError);
}

// The free space of the gdc-2 occupancy import drawn as a wall plan (one boundary path per
// free component, its holes as further subpaths, even-odd) imports to about the same graph.
TEST(WallPlan, GdcFreeSpaceAsAWallPlanGivesTheOccupancyGraph) {
  const std::filesystem::path yaml = std::filesystem::path(ROUTEGRAPH_SHARED_DATA) / "maps" / "gdc-2.yaml";
  if (!std::filesystem::exists(yaml)) GTEST_SKIP() << yaml << " is absent";
  const OccupancyImport occupancy = import_occupancy(yaml.string());
  std::ostringstream body;
  body.precision(10);
  auto ring = [&](const std::vector<model::Vec2>& points) {
    for (std::size_t i = 0; i < points.size(); ++i) body << (i ? " L " : "M ") << points[i].x() << ' ' << -points[i].y();
    body << " Z ";
  };
  for (const FreeSpacePolygon& polygon : occupancy.free_space) {
    body << "<path data-role=\"boundary\" stroke=\"none\" d=\"";
    ring(polygon.outer);
    for (const auto& hole : polygon.holes) ring(hole);
    body << "\"/>\n";
  }
  const auto plan = write_plan("gdc-2-free-space", body.str());
  const WallsImport walls = import_walls(plan, metres());
  const model::Graph& a = occupancy.graph;
  const model::Graph& b = walls.occupancy.graph;
  std::cout << "occupancy " << a.nodes.size() << " nodes " << a.corridors.size() << " corridors " << model::total_length(a)
            << " m; walls " << b.nodes.size() << " nodes " << b.corridors.size() << " corridors " << model::total_length(b)
            << " m, coverage " << walls.occupancy.quality.coverage << ", boundaries " << walls.plan.boundaries << "\n";
  EXPECT_EQ(walls.plan.boundaries, occupancy.free_space.size());
  EXPECT_NEAR(double(b.nodes.size()), double(a.nodes.size()), 0.2 * a.nodes.size());
  EXPECT_NEAR(model::total_length(b), model::total_length(a), 0.1 * model::total_length(a));
  expect_quality(walls.occupancy);
  EXPECT_GE(walls.occupancy.quality.coverage, 0.85);
}

}  // namespace
}  // namespace routegraph::importers
