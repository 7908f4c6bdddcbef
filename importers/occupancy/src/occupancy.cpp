// The occupancy-grid import pipeline (stages in free_space.cpp, corridors.cpp, quality.cpp;
// the CGAL medial axis and simplification in routegraph::geometry).
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "internal.hpp"
#include "routegraph/error.hpp"

namespace routegraph::importers {
namespace {

using namespace occupancy_detail;

void check_options(const OccupancyOptions& o) {
  auto non_negative = [](double value, const char* name) {
    if (!std::isfinite(value) || value < 0.0)
      throw ContractError(std::string("import_occupancy: ") + name + " must be finite and >= 0");
  };
  non_negative(o.min_width_m, "min_width_m");
  non_negative(o.prune_factor, "prune_factor");
  non_negative(o.robot_radius_m, "robot_radius_m");
  non_negative(o.min_free_area_m2, "min_free_area_m2");
  non_negative(o.min_obstacle_area_m2, "min_obstacle_area_m2");
  non_negative(o.simplify_tolerance_m, "simplify_tolerance_m");
  non_negative(o.junction_merge_factor, "junction_merge_factor");
  non_negative(o.straighten_tolerance_m, "straighten_tolerance_m");
  non_negative(o.coverage_radius_m, "coverage_radius_m");
  non_negative(o.corridor_max_width_m, "corridor_max_width_m");
  non_negative(o.door_max_width_m, "door_max_width_m");
  non_negative(o.room_min_width_m, "room_min_width_m");
  if (!(o.band_clearance_percentile >= 0.0 && o.band_clearance_percentile <= 1.0))
    throw ContractError("import_occupancy: band_clearance_percentile must be in [0, 1]");
  if (!(o.quality_sample_step_m > 0.0) || !std::isfinite(o.quality_sample_step_m))
    throw ContractError("import_occupancy: quality_sample_step_m must be finite and > 0");
}

std::size_t cells_for_area(double area_m2, double resolution_m) {
  return static_cast<std::size_t>(std::ceil(area_m2 / (resolution_m * resolution_m)));
}

std::vector<model::Vec2> to_map(const OccupancyMap& map, const std::vector<model::Vec2>& grid_points) {
  std::vector<model::Vec2> points;
  points.reserve(grid_points.size());
  for (const model::Vec2& p : grid_points) points.push_back(map.to_map(p));
  return points;
}

}  // namespace

BuildOptions skeleton_build_options() {
  BuildOptions options;
  options.snap_tolerance_m = 0.0;
  options.straighten_tolerance_m = 0.3;
  options.min_fragment_m = 0.5;
  return options;
}

OccupancyImport import_occupancy(const OccupancyMap& map, const OccupancyOptions& options,
                                 const OccupancyProgress& progress) {
  check_options(options);
  if (map.width < 1 || map.height < 1 || !(map.resolution_m > 0.0) ||
      map.cells.size() != static_cast<std::size_t>(map.width) * map.height)
    throw ContractError("import_occupancy: map size, resolution or cells inconsistent");
  auto report = [&](std::string_view stage, double fraction) {
    if (progress) progress(stage, fraction);
  };
  OccupancyImport result;
  OccupancyStats& stats = result.stats;
  for (Cell cell : map.cells)
    (cell == Cell::free ? stats.free_cells : cell == Cell::occupied ? stats.occupied_cells : stats.unknown_cells)++;

  report("clean", 0.0);
  FreeGrid grid = free_grid(map);
  const std::size_t min_free_cells = cells_for_area(options.min_free_area_m2, map.resolution_m);
  std::tie(stats.obstacle_islands_filled, stats.speckle_free_components) =
      remove_speckle(grid, min_free_cells, cells_for_area(options.min_obstacle_area_m2, map.resolution_m));
  const FreeGrid cleaned = grid;
  const std::vector<float> clearance = clearance_field(cleaned);
  if (options.robot_radius_m > 0.0) {
    stats.eroded_cells = erode(grid, clearance, options.robot_radius_m);
    stats.speckle_free_components += remove_speckle(grid, min_free_cells, 0).second;
  }
  if (std::find(grid.free.begin(), grid.free.end(), 1) == grid.free.end())
    throw InputError(map.source, "no free space left after removing speckle (min_free_area_m2) and eroding by "
                                 "robot_radius_m");

  report("trace", 0.15);
  const std::vector<TracedRing> traced = trace_rings(grid);
  std::vector<geometry::Ring> rings;
  rings.reserve(traced.size());
  for (const TracedRing& ring : traced) {
    rings.push_back(ring.points);
    stats.ring_vertices_traced += ring.points.size();
  }
  stats.rings = rings.size();

  report("simplify", 0.25);
  rings = geometry::simplify_rings(rings, options.simplify_tolerance_m);
  for (const auto& ring : rings) stats.ring_vertices_simplified += ring.size();

  report("skeleton", 0.45);
  geometry::MedialAxis axis = geometry::medial_axis(
      rings, [&](const model::Vec2& p) { return grid.is_free_at(p); }, {options.min_width_m / 2.0});
  stats.skeleton_vertices = axis.vertices.size();
  stats.skeleton_edges = axis.edges.size();

  const auto segment_free = [&](const model::Vec2& a, const model::Vec2& b) {
    const int steps = static_cast<int>(std::ceil((b - a).norm() / (0.5 * map.resolution_m)));
    for (int k = 0; k <= steps; ++k)
      if (!grid.is_free_at(a + (b - a) * (steps ? double(k) / steps : 0.0))) return false;
    return true;
  };
  // The clearance of the eroded space: the cleaned map's minus the robot radius.
  const auto line_clearance = [&](const model::Vec2& p) {
    return std::max(0.0, clearance_at(cleaned, clearance, p) - options.robot_radius_m);
  };
  if (options.collapse_rooms) {
    report("rooms", 0.55);
    stats.rooms_collapsed = collapse_rooms(axis, options, segment_free, line_clearance, 0.5 * map.resolution_m);
  }

  report("corridors", 0.6);
  CorridorStats corridor_stats;
  result.corridor_lines =
      corridor_lines(axis, options, segment_free, line_clearance, 0.5 * map.resolution_m, corridor_stats);
  stats.spurs_pruned = corridor_stats.spurs_pruned;
  stats.junctions_merged = corridor_stats.junctions_merged;
  stats.widths_capped = corridor_stats.widths_capped;
  stats.corridor_lines = result.corridor_lines.size();
  if (result.corridor_lines.empty())
    throw InputError(map.source, "no corridor found: no passage is at least min_width_m wide");
  for (SourceLine& line : result.corridor_lines) line.points = to_map(map, line.points);

  report("graph", 0.7);
  BuildResult built = build_graph(result.corridor_lines, options.build);
  result.graph = std::move(built.graph);
  stats.build = std::move(built.report);

  std::map<int, FreeSpacePolygon> polygons;
  for (std::size_t i = 0; i < traced.size(); ++i) {
    FreeSpacePolygon& polygon = polygons[traced[i].component];
    if (traced[i].outer)
      polygon.outer = to_map(map, rings[i]);
    else
      polygon.holes.push_back(to_map(map, rings[i]));
  }
  for (auto& [component, polygon] : polygons) result.free_space.push_back(std::move(polygon));

  report("quality", 0.85);
  result.quality = assess_quality(result.graph, map, cleaned, clearance, options);
  report("done", 1.0);
  return result;
}

OccupancyImport import_occupancy(const std::filesystem::path& yaml_path, const OccupancyOptions& options,
                                 const OccupancyProgress& progress) {
  if (progress) progress("read", 0.0);
  return import_occupancy(read_occupancy_map(yaml_path), options, progress);
}

}  // namespace routegraph::importers
