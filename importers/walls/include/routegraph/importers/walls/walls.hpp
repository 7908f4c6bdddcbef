#pragma once
// SVG wall plans -> route graphs: the plan is rasterised into an occupancy grid (inside the
// boundary free, walls and solid obstacles occupied) and imported by import_occupancy, so that
// the skeleton, widths, quality report and room collapsing of occupancy maps apply unchanged.
//
// Reading a plan (read_svg_shapes: every line, polyline, polygon, rect and path with its
// transforms; root user units, y down), by the role of each shape: the attribute data-role on
// the shape or its nearest enclosing group, else class containing the word, else id:
//   boundary  the outer boundary: a closed shape (polygon, rect, path closed with Z); several
//             boundaries are united, subpaths of one element combine even-odd (a courtyard is
//             a second subpath). Unmarked plans: the closed shape of largest area that
//             contains every vertex of the other shapes.
//   wall      (default) a wall: every segment of the outline, stroked stroke-width thick
//             (scaled by the element's transform and the plan scale); without stroke-width
//             WallPlanOptions::default_wall_thickness_m; stroke="none" draws none. Closed walls
//             whose fill is not "none" (SVG's default fill is black) are also solid obstacles.
//   obstacle  solid (filled) whatever its fill: pillars, furniture, shafts.
//   ignore    not part of the plan (door arcs, dimensions, notes).
// Doors are gaps between walls. Walls are at least one cell thick so that none leaks.
//
// Frame: svg_placement.hpp: graph x = s * svg_x, graph y = -s * svg_y (SVG y points down, the
// graph's y up), metres; with two control points the ENU frame at the first one.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/importers/occupancy/occupancy.hpp"
#include "routegraph/importers/svg/svg_placement.hpp"

namespace routegraph::importers {

struct WallPlanOptions {
  /// Metres per root user unit (> 0); unset: from data-length-m marks (svg_placement.hpp).
  std::optional<double> scale_m_per_unit;
  /// Empty, or two control points: geo-referencing (they fix the scale).
  std::vector<SvgControlPoint> control_points;
  /// Curve flattening tolerance (root user units); circles and ellipses are read (pillars).
  SvgReadOptions read{.flatten_tolerance = 0.1, .circles = true};
  /// Raster cell size, metres, > 0. 0.05 m resolves 0.1 m walls and the 0.7 m+ doors a robot
  /// uses; the import time grows with the inverse square.
  double resolution_m = 0.05;
  /// Thickness of walls without stroke-width, metres, >= 0 (SVG's own default is 1 user unit,
  /// which means nothing in metres). 0.1 m is a light partition wall.
  double default_wall_thickness_m = 0.1;
  /// Largest raster, cells: larger plans are an InputError (raise resolution_m).
  std::size_t max_cells = 60'000'000;
};

/// What the plan reader found, for the import report.
struct WallPlanReport {
  std::string boundary;             ///< "tag#id" of the (first) boundary
  std::string boundary_from;        ///< "data-role", "largest closed shape"
  /// Shape elements: boundaries, stroked walls that are not obstacles, solid obstacles, ignored.
  std::size_t boundaries = 0, walls = 0, obstacles = 0, ignored = 0;
  double scale_m_per_unit = 0.0;
  std::string scale_from;           ///< as SvgPlacement::scale_from
  double rotation_deg = 0.0;
  std::optional<model::GeoOrigin> origin;  ///< with control points
  double width_m = 0.0, height_m = 0.0;    ///< the boundary's bounding box
};

/// A plan as an occupancy grid: free inside the boundary, occupied elsewhere (walls, obstacles,
/// outside). map.source is the SVG file, map.image empty; map frame = the plan's frame.
struct WallPlanRaster {
  OccupancyMap map;
  WallPlanReport report;
};

/// Rasterises shapes already read. Throws InputError naming `source` (and the line and element
/// where one is at fault) for: no shape that is a wall or boundary, no scale, a marked boundary
/// that is not closed or of zero area, an unknown data-role, a bad stroke-width, no boundary
/// (nothing marked and the largest closed shape does not contain the others), a raster larger
/// than max_cells, no free cell (walls and obstacles fill the boundary). ContractError for
/// options out of range (and as place_svg_drawing).
WallPlanRaster rasterize_wall_plan(const SvgDrawing& drawing, const std::string& source,
                                   const WallPlanOptions& options = {});

/// read_svg_shapes + rasterize_wall_plan.
WallPlanRaster read_wall_plan(const std::filesystem::path& path, const WallPlanOptions& options = {});

struct WallsImport {
  OccupancyImport occupancy;  ///< graph (plan frame, metres), free space, quality, stats
  WallPlanReport plan;
};

/// read_wall_plan + import_occupancy. With control points the graph is geo-referenced (origin =
/// the first control point, frame ENU there). Progress stages: "read", "rasterise", then those
/// of import_occupancy. Throws as both.
WallsImport import_walls(const std::filesystem::path& path, const WallPlanOptions& plan_options = {},
                         const OccupancyOptions& options = {}, const OccupancyProgress& progress = {});

}  // namespace routegraph::importers
