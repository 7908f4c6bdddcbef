// occupancy: a ROS map_server occupancy grid -> free-space polygons -> medial axis -> straight
// corridors with widths (importers/occupancy); walls: an SVG wall plan rasterised into such a
// grid (importers/walls), then the same. Both share the occupancy options and report; the
// overlay is the map's free space; --origin geo-references the map (plan) frame.
#include <cmath>

#include "internal.hpp"
#include "routegraph/model/planar.hpp"
#include "routegraph/importers/registry/report_json.hpp"

namespace routegraph::importers::detail {
namespace {

std::vector<OptionSpec> occupancy_options() {
  const auto& o = [](ImportOptions& options) -> OccupancyOptions& { return options.occupancy; };
  return {
      non_negative("--min-width", "METRES", "metres: narrower passages are not corridors",
                   [o](ImportOptions& x) { return &o(x).min_width_m; }),
      non_negative("--prune-factor", "FACTOR", "leaf branches shorter than this times their clearance are spurs and removed",
                   [o](ImportOptions& x) { return &o(x).prune_factor; }),
      non_negative("--robot-radius", "METRES", "metres: erode the free space by this first",
                   [o](ImportOptions& x) { return &o(x).robot_radius_m; }),
      non_negative("--min-free-area", "M2", "m^2: smaller free components are speckle",
                   [o](ImportOptions& x) { return &o(x).min_free_area_m2; }),
      non_negative("--min-obstacle-area", "M2", "m^2: smaller obstacle islands become free",
                   [o](ImportOptions& x) { return &o(x).min_obstacle_area_m2; }),
      non_negative("--simplify", "METRES", "metres: free-space outline tolerance",
                   [o](ImportOptions& x) { return &o(x).simplify_tolerance_m; }),
      typed("--collapse-rooms", "", "replace each room (reached only through doors) by one node joined through its doors",
            [o](ImportOptions& x) { return &o(x).collapse_rooms; }),
      non_negative("--door-max-width", "METRES", "metres: widest passage that is a door",
                   [o](ImportOptions& x) { return &o(x).door_max_width_m; }),
      non_negative("--room-min-width", "METRES", "metres: narrower rooms (largest inscribed circle) are not collapsed",
                   [o](ImportOptions& x) { return &o(x).room_min_width_m; }),
      origin_option(true, "LAT,LON[,YAW_DEG] of the map frame's (0, 0), YAW_DEG the heading of its x axis from east"),
  };
}

// With a yaw the positions turn into east-north axes, so that the local frame is ENU.
void georeference(model::Graph& graph, const GeoPlacement& origin) {
  const double a = model::deg_to_rad(origin.yaw_deg), c = std::cos(a), s = std::sin(a);
  const auto turn = [&](model::Vec2& p) { p = model::Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()); };
  if (origin.yaw_deg != 0.0) {
    for (model::Node& node : graph.nodes) turn(node.position);
    for (model::Corridor& corridor : graph.corridors)
      for (model::Vec2& p : corridor.geometry) turn(p);
  }
  graph.origin = origin.geo;
}

// The map's free space as grey outlines (in the graph's frame: turned like it).
io::SvgOverlay free_space_overlay(const OccupancyImport& result, const std::optional<GeoPlacement>& origin) {
  io::SvgOverlay walls{"free-space", "free space (outline of the cleaned map)", {}, "#7f7f7f", 1.0};
  const double a = origin ? model::deg_to_rad(origin->yaw_deg) : 0.0, c = std::cos(a), s = std::sin(a);
  const model::Vec2 gap(std::nan(""), std::nan(""));
  const auto ring = [&](const std::vector<model::Vec2>& points) {
    if (points.size() < 2) return;
    if (!walls.points.empty()) walls.points.push_back(gap);
    for (const model::Vec2& p : points) walls.points.emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    walls.points.push_back(walls.points[walls.points.size() - points.size()]);  // closed
  };
  for (const auto& polygon : result.free_space) {
    ring(polygon.outer);
    for (const auto& hole : polygon.holes) ring(hole);
  }
  return walls;
}

OccupancyOptions with_default_width(const ImportOptions& options) {
  OccupancyOptions occupancy = options.occupancy;
  if (options.default_width_m) occupancy.build.default_width_m = options.default_width_m;
  return occupancy;
}

OccupancyProgress stage_progress(const ImportOptions& options) {
  if (!options.progress) return {};
  return [&options](std::string_view, double fraction) { options.progress(fraction); };
}

// The graph, the overlay and the report entries of an occupancy import (after the reader's).
ImportResult finish(OccupancyImport&& result, const ImportOptions& options, ReportJson reader = ReportJson::object()) {
  ImportResult imported;
  imported.overlays.push_back(free_space_overlay(result, options.origin));
  imported.report = std::move(reader);
  const ReportJson counts = to_json(result);  // a named object: items() of a temporary would dangle
  for (const auto& [key, value] : counts.items()) imported.report[key] = value;
  if (!result.quality.passed)
    imported.notes.push_back("quality: NOT passed (a corridor leaves free space or the graph is not connected; see the report)");
  imported.graph = std::move(result.graph);
  if (options.origin) georeference(imported.graph, *options.origin);
  return imported;
}

}  // namespace

Importer occupancy_importer() {
  Importer importer{"occupancy",
                    "a ROS map_server occupancy grid (YAML + PGM): skeleton of the free space -> corridors with widths",
                    "map_server YAML file (its image beside it)", occupancy_options(), {}};
  importer.run = [](const std::filesystem::path& input, const ImportOptions& options) {
    return finish(import_occupancy(input, with_default_width(options), stage_progress(options)), options);
  };
  return importer;
}

Importer walls_importer() {
  OptionSpec scale = positive("--scale", "METRES", "metres per user unit of the root <svg> (after transforms and viewBox)",
                              [](ImportOptions& o) { return &o.walls.scale_m_per_unit; });
  scale.default_note = "from data-length-m marks";
  std::vector<OptionSpec> own{
      scale,
      positive("--flatten", "UNITS", "curve flattening tolerance, user units",
               [](ImportOptions& o) { return &o.walls.read.flatten_tolerance; }),
      positive("--resolution", "METRES", "metres per raster cell", [](ImportOptions& o) { return &o.walls.resolution_m; }),
      non_negative("--wall-thickness", "METRES", "metres: walls without stroke-width",
                   [](ImportOptions& o) { return &o.walls.default_wall_thickness_m; })};
  for (OptionSpec& option : occupancy_options()) own.push_back(std::move(option));
  Importer importer{"walls", "an SVG wall plan (walls, boundary, obstacles; doors are gaps): rasterised, then as occupancy",
                    "SVG wall plan", std::move(own), {}};
  importer.run = [](const std::filesystem::path& input, const ImportOptions& options) {
    WallsImport result = import_walls(input, options.walls, with_default_width(options), stage_progress(options));
    ReportJson reader = to_json(result.plan);
    reader["resolution_m"] = options.walls.resolution_m;
    return finish(std::move(result.occupancy), options, std::move(reader));
  };
  return importer;
}

}  // namespace routegraph::importers::detail
