// `routegraph import occupancy MAP.yaml`: a ROS map_server occupancy grid -> free-space polygons
// -> medial axis -> straight corridors with widths (importers/occupancy); `routegraph import
// walls PLAN.svg`: an SVG wall plan rasterised into such a grid (importers/walls), then the
// same. Both share the occupancy options and the report. --svg draws the graph over the free
// space; --origin geo-references the map (plan) frame.
#include <cmath>
#include <numbers>

#include "commands/import.hpp"
#include "progress.hpp"
#include "routegraph/importers/occupancy.hpp"
#include "routegraph/importers/walls.hpp"

namespace routegraph::cli::import {
namespace {

struct OccupancyState {
  importers::OccupancyOptions options;
  importers::WallPlanOptions plan;  // walls: resolution and wall thickness
  CLI::App* sub = nullptr;          // walls reads the svg kind's --scale and --flatten from it
};

// LAT,LON[,YAW_DEG]: the map frame's (0, 0) and the heading of its x axis (degrees
// counter-clockwise from east, default 0).
struct MapOrigin {
  model::GeoOrigin geo;
  double yaw_deg = 0.0;
};

std::optional<MapOrigin> parse_map_origin(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::vector<double> v = parse_latlon(text, "--origin", "LAT,LON[,YAW_DEG]", 1);
  return MapOrigin{{v[0], v[1], 0.0}, v.size() == 3 ? v[2] : 0.0};
}

// With a yaw the positions turn into east-north axes, so that the local frame is ENU.
void georeference(model::Graph& graph, const MapOrigin& origin) {
  const double a = origin.yaw_deg * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  const auto turn = [&](model::Vec2& p) { p = model::Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()); };
  if (origin.yaw_deg != 0.0) {
    for (model::Node& node : graph.nodes) turn(node.position);
    for (model::Corridor& corridor : graph.corridors)
      for (model::Vec2& p : corridor.geometry) turn(p);
  }
  graph.origin = origin.geo;
  graph.georeferenced = true;
}

// The map's free space as grey outlines, for --svg (in the graph's frame: turned like it).
io::SvgOverlay free_space_overlay(const importers::OccupancyImport& result, const std::optional<MapOrigin>& origin) {
  io::SvgOverlay walls{"free-space", "free space (outline of the cleaned map)", {}, "#7f7f7f", 1.0};
  const double a = origin ? origin->yaw_deg * std::numbers::pi / 180.0 : 0.0, c = std::cos(a), s = std::sin(a);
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

importers::OccupancyOptions occupancy_options(const OccupancyState& state, const CommonOptions& common) {
  importers::OccupancyOptions options = state.options;
  if (common.default_width_m) options.build.default_width_m = common.default_width_m;
  return options;
}

// The graph, the --svg overlay and the report entries of an occupancy import (after `r`'s
// reader entries).
Imported finish(importers::OccupancyImport&& result, const std::optional<MapOrigin>& origin, const CommonOptions& common,
                const Context& context, Json reader = Json::object()) {
  Imported imported;
  imported.graph = std::move(result.graph);
  if (!common.svg.empty()) imported.overlays.push_back(free_space_overlay(result, origin));
  if (origin) georeference(imported.graph, *origin);
  const auto& s = result.stats;
  const auto& q = result.quality;
  Json& r = imported.report;
  r = std::move(reader);
  r["free_cells"] = s.free_cells;
  r["occupied_cells"] = s.occupied_cells;
  r["unknown_cells"] = s.unknown_cells;
  r["speckle_removed"] = s.speckle_free_components;
  r["obstacle_islands_filled"] = s.obstacle_islands_filled;
  r["eroded_cells"] = s.eroded_cells;
  r["free_space_rings"] = s.rings;
  r["skeleton_edges"] = s.skeleton_edges;
  r["spurs_pruned"] = s.spurs_pruned;
  r["junctions_merged"] = s.junctions_merged;
  r["widths_capped"] = s.widths_capped;
  r["rooms_collapsed"] = s.rooms_collapsed;
  r["corridor_lines"] = s.corridor_lines;
  r["quality"] = Json{{"free_share", q.free_share},
                      {"worst_free_share", q.worst_free_share},
                      {"worst_free_corridor", q.worst_free_corridor},
                      {"width_consistent_share", q.width_consistent_share},
                      {"band_free_share", q.band_free_share},
                      {"components", q.components},
                      {"coverage", q.coverage},
                      {"passed", q.passed}};
  if (!q.passed)
    note(context, "quality: NOT passed (a corridor leaves free space or the graph is not connected; see the report)");
  return imported;
}

Imported run_occupancy(const OccupancyState& state, const std::string& input, const CommonOptions& common,
                       const Context& context) {
  const std::optional<MapOrigin> origin = parse_map_origin(common.origin);  // usage errors first
  Progress progress(context.quiet, "importing " + input, 1000);
  importers::OccupancyImport result =
      importers::import_occupancy(input, occupancy_options(state, common), [&](std::string_view, double fraction) {
        progress.update(static_cast<std::size_t>(1000 * fraction));
      });
  progress.finish();
  return finish(std::move(result), origin, common, context);
}

// The svg kind's option of that name, if given (walls shares --scale and --flatten with it).
std::optional<double> shared_number(const OccupancyState& state, const char* name) {
  const CLI::Option* option = state.sub ? state.sub->get_option_no_throw(name) : nullptr;
  if (!option || option->count() == 0) return std::nullopt;
  return option->as<double>();
}

Imported run_walls(const OccupancyState& state, const std::string& input, const CommonOptions& common,
                   const Context& context) {
  const std::optional<MapOrigin> origin = parse_map_origin(common.origin);
  if (const CLI::Option* control = state.sub ? state.sub->get_option_no_throw("--control") : nullptr; control && control->count())
    throw UsageError("--control is for the svg kind; geo-reference a wall plan with --origin LAT,LON[,YAW_DEG]");
  importers::WallPlanOptions plan = state.plan;
  plan.scale_m_per_unit = shared_number(state, "--scale");
  if (const auto flatten = shared_number(state, "--flatten")) plan.read.flatten_tolerance = *flatten;
  Progress progress(context.quiet, "importing " + input, 1000);
  importers::WallsImport result = importers::import_walls(
      input, plan, occupancy_options(state, common),
      [&](std::string_view, double fraction) { progress.update(static_cast<std::size_t>(1000 * fraction)); });
  progress.finish();
  const importers::WallPlanReport& p = result.plan;
  Json reader{{"scale_m_per_unit", p.scale_m_per_unit}, {"scale_from", p.scale_from},
              {"boundary", p.boundary},                 {"boundary_from", p.boundary_from},
              {"boundaries", p.boundaries},             {"walls", p.walls},
              {"obstacles", p.obstacles},               {"ignored", p.ignored},
              {"plan_width_m", p.width_m},              {"plan_height_m", p.height_m},
              {"resolution_m", plan.resolution_m}};
  return finish(std::move(result.occupancy), origin, common, context, std::move(reader));
}

}  // namespace

std::vector<Kind> occupancy_kinds() {
  auto state = std::make_shared<OccupancyState>();
  Kind kind, walls;
  kind.name = "occupancy";
  kind.what = "a ROS map_server occupancy grid (YAML + PGM): skeleton of the free space -> corridors with widths";
  kind.add_options = [state](CLI::App& sub) {
    auto* g = sub.add_option_group("occupancy", "options of the occupancy kind (importers/occupancy/README.md)");
    auto& o = state->options;
    g->add_option("--min-width", o.min_width_m, "metres: narrower passages are not corridors (default 0.5)")
        ->check(CLI::NonNegativeNumber);
    g->add_option("--prune-factor", o.prune_factor,
                  "leaf branches shorter than this times their clearance are spurs and removed (default 2)")
        ->check(CLI::NonNegativeNumber);
    g->add_option("--robot-radius", o.robot_radius_m, "metres: erode the free space by this first (default 0)")
        ->check(CLI::NonNegativeNumber);
    g->add_option("--min-free-area", o.min_free_area_m2, "m^2: smaller free components are speckle (default 1)")
        ->check(CLI::NonNegativeNumber);
    g->add_option("--min-obstacle-area", o.min_obstacle_area_m2,
                  "m^2: smaller obstacle islands become free (default 0.05)")
        ->check(CLI::NonNegativeNumber);
    g->add_option("--simplify", o.simplify_tolerance_m, "metres: free-space outline tolerance (default 0.1)")
        ->check(CLI::NonNegativeNumber);
    g->add_flag("--collapse-rooms", o.collapse_rooms,
                "replace each room (reached only through doors) by one node joined through its doors");
    g->add_option("--door-max-width", o.door_max_width_m, "metres: widest passage that is a door (default 1.2)")
        ->check(CLI::NonNegativeNumber);
    g->add_option("--room-min-width", o.room_min_width_m,
                  "metres: narrower rooms (largest inscribed circle) are not collapsed (default 2)")
        ->check(CLI::NonNegativeNumber);
  };
  kind.run = [state](const std::string& input, const CommonOptions& common, const Context& context) {
    return run_occupancy(*state, input, common, context);
  };
  walls.name = "walls";
  walls.what = "an SVG wall plan (walls, boundary, obstacles; doors are gaps): rasterised, then as occupancy";
  walls.add_options = [state](CLI::App& sub) {
    state->sub = &sub;
    auto* g = sub.add_option_group("walls", "options of the walls kind (importers/walls/README.md); also --scale, "
                                            "--flatten and the occupancy options");
    g->add_option("--resolution", state->plan.resolution_m, "metres per raster cell (default 0.05)")
        ->check(CLI::PositiveNumber);
    g->add_option("--wall-thickness", state->plan.default_wall_thickness_m,
                  "metres: walls without stroke-width (default 0.1)")
        ->check(CLI::NonNegativeNumber);
    if (CLI::Option* scale = sub.get_option_no_throw("--scale"))
      scale->description("svg, walls: metres per user unit of the root <svg> (after transforms and viewBox)");
  };
  walls.run = [state](const std::string& input, const CommonOptions& common, const Context& context) {
    return run_walls(*state, input, common, context);
  };
  return {kind, walls};
}

}  // namespace routegraph::cli::import
