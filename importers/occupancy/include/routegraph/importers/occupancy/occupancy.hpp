#pragma once
// Occupancy-grid maps (ROS map_server YAML + PGM) -> route graphs with corridor widths.
//
// Pipeline: read the map; free / occupied / unknown cells (unknown counts as wall); remove
// speckle (small free components and small obstacle islands); optionally erode by the robot
// radius; trace the free space as polygons with holes (marching squares) and simplify them
// (CGAL Polyline_simplification_2); medial axis of the free space (CGAL segment Voronoi
// diagram, routegraph::geometry::medial_axis); prune spurs, merge junction clusters, straighten
// chains (Douglas-Peucker) into straight corridor lines whose width is twice the clearance;
// the route graph from those lines (importers::build_graph); a quality report.
//
// Frame: the map frame of map_server, metres: the map's `origin` is the pose of the lower-left
// corner of the lower-left cell; x along the image rows (rightwards), y up the image. The
// graph carries no geo origin (the caller may set one).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// Classification of one map cell (map_server trinary semantics).
enum class Cell : std::uint8_t { free, occupied, unknown };

/// A map_server map as read: cells bottom row first, and the map's placement.
struct OccupancyMap {
  std::string source;              ///< the YAML file (for messages)
  std::string image;               ///< the image file, resolved against the YAML's folder
  int width = 0, height = 0;       ///< cells; both >= 1
  double resolution_m = 0.0;       ///< metres per cell, > 0
  model::Vec2 origin{0.0, 0.0};    ///< metres, map frame: lower-left corner of cell (0, 0)
  double origin_yaw_rad = 0.0;     ///< map_server origin yaw, radians, counter-clockwise
  std::vector<Cell> cells;         ///< width * height, index = row * width + column, row 0 = bottom

  Cell at(int column, int row) const { return cells[static_cast<std::size_t>(row) * width + column]; }
  /// Map-frame metres of a point given in grid metres (x = column * resolution, y = row *
  /// resolution, from the lower-left corner of cell (0, 0)).
  model::Vec2 to_map(const model::Vec2& grid_m) const;
};

/// Reads a map_server YAML file and its image (PGM P5 or P2, maxval 1..65535). Keys: image,
/// resolution, origin [x, y, yaw], negate, occupied_thresh, free_thresh (all required), mode
/// (optional: trinary (default) or scale classify alike; raw reads values as occupancy %).
/// A cell's occupancy is p = (maxval - value) / maxval (negate 0) or value / maxval (negate 1):
/// free if p < free_thresh, occupied if p > occupied_thresh, otherwise unknown.
/// Throws InputError naming the file and line or key: unreadable file, missing or malformed
/// key, resolution <= 0, thresholds outside [0, 1], image missing, PGM header malformed or
/// larger than the data, values above maxval, a map without a free cell.
OccupancyMap read_occupancy_map(const std::filesystem::path& yaml_path);

/// build_graph settings for skeleton lines: BuildOptions defaults except snap_tolerance_m 0
/// (skeleton lines share their end points exactly), straighten_tolerance_m 0.3 (stay close to
/// the skeleton) and min_fragment_m 0.5 (spurs are pruned before).
BuildOptions skeleton_build_options();

/// Tuning of import_occupancy. Lengths in metres, areas in square metres.
struct OccupancyOptions {
  /// Narrowest passage kept: medial-axis vertices with clearance below min_width_m / 2 are
  /// dropped (a 0.5 m gap is narrower than any door a robot uses; half-open doors in SLAM
  /// maps measure 0.6 m and more). Measured after erosion by robot_radius_m.
  double min_width_m = 0.5;
  /// A leaf branch of the medial axis shorter than prune_factor x the clearance where it
  /// joins the rest is a spur (a niche, a wall bump, a corner) and is removed. 2 removes
  /// niches up to about a corridor half-width deep and keeps real dead-end corridors.
  double prune_factor = 2.0;
  /// Free space is eroded by this radius before the skeleton (widths then are the widths left
  /// for the robot's centre). 0: no erosion.
  double robot_radius_m = 0.0;
  /// Free components smaller than this are dropped (SLAM speckle, free cells seen through
  /// walls); 1 m^2 is smaller than any room worth a node.
  double min_free_area_m2 = 1.0;
  /// Obstacle islands (not touching the map border) smaller than this become free (laser
  /// noise, chair legs); 0.05 m^2 is a 22 cm square.
  double min_obstacle_area_m2 = 0.05;
  /// Free-space outlines are simplified to within this distance (CGAL
  /// Polyline_simplification_2); 0.1 m removes the cell staircase at 0.05 m cells.
  double simplify_tolerance_m = 0.1;
  /// Two junctions are one if the chain between them is shorter than junction_merge_factor x
  /// the smaller of their clearances (a crossing of two corridors leaves a cluster of Voronoi
  /// vertices); a cluster is represented by its junction of largest clearance.
  double junction_merge_factor = 1.0;
  /// Douglas-Peucker tolerance for straightening medial-axis chains into straight corridors.
  double straighten_tolerance_m = 0.3;
  /// Width cap, in [0, 1]: a straight piece's width (2 x the median skeleton clearance) is
  /// capped at 2 x this percentile of the clearance sampled every half cell along the piece
  /// itself, so that its band stays in free space where the line runs off the skeleton (halls,
  /// gentle bends) or past a narrowing; never below min_width_m. 0.1 lets a tenth of the
  /// line's length (door frames, a pillar) be narrower than the band; 0 = the narrowest point,
  /// 1 = no cap.
  double band_clearance_percentile = 0.1;
  /// Room collapsing (off by default). A room is free space that the corridor network reaches
  /// only through doors, i.e. passages at most door_max_width_m wide: on the medial axis
  /// without its door-narrow vertices, every region other than the one with the most doors
  /// (then the longest skeleton: the corridor network) that is at least room_min_width_m wide (its largest inscribed
  /// circle) and has a door. Its skeleton is replaced by one node at the centre of its largest
  /// inscribed circle, joined in a straight line to each door (a room whose centre does not
  /// see a door in a straight line through free space is left as it is). Before spur pruning.
  bool collapse_rooms = false;
  /// Widest passage that counts as a door, metres: 1.2 m is a wide single door (a double door
  /// is 1.6 m+); corridors must be wider than this for their rooms to come apart.
  double door_max_width_m = 1.2;
  /// Narrowest room, metres (diameter of its largest inscribed circle): 2 m; narrower
  /// regions behind a door (closets, niches) keep their skeleton.
  double room_min_width_m = 2.0;
  /// Topology builder settings for the corridor lines (see skeleton_build_options).
  BuildOptions build = skeleton_build_options();
  /// Quality report: sampling step along corridors and the coverage radius.
  double quality_sample_step_m = 0.1;
  double coverage_radius_m = 1.0;
  /// Quality report: free space wider than this is a hall or a room, not corridor-like (see
  /// coverage in QualityReport).
  double corridor_max_width_m = 4.0;
};

/// Called between pipeline stages: stage name ("read", "clean", "trace", "simplify",
/// "skeleton", "rooms" (with collapse_rooms), "corridors", "graph", "quality", "done") and the share of the work done, [0, 1].
using OccupancyProgress = std::function<void(std::string_view stage, double fraction)>;

/// Free space as a polygon with holes, map frame, metres. Outer ring counter-clockwise,
/// holes clockwise; rings are closed implicitly (last point joins the first).
struct FreeSpacePolygon {
  std::vector<model::Vec2> outer;
  std::vector<std::vector<model::Vec2>> holes;
};

/// Quality of the imported graph against the map, computed on the cleaned map (speckle
/// removed, not eroded): free share on the map itself; widths, band and corridor-like cells
/// against its clearance less robot_radius_m (the widths are the robot centre's). Shares are
/// in [0, 1].
struct QualityReport {
  /// Length-weighted share of corridor samples (every quality_sample_step_m) on free cells,
  /// and the worst corridor's share. Required: worst >= 0.99.
  double free_share = 0.0;
  double worst_free_share = 0.0;
  std::string worst_free_corridor;
  /// A corridor's width w is consistent if 2 x room - tol <= w <= 2 x passage + tol, tol =
  /// max(25 % of w, 4 cells): passage = the median of the clearance sampled along it, the
  /// clearance at a sample being the largest within straighten_tolerance_m of it (the
  /// skeleton the line straightens may lie that far off: not wider than the passage); room =
  /// the band_clearance_percentile of the clearance at the samples themselves (not narrower
  /// than the band the line has room for; see the width cap). Length-weighted share of
  /// consistent corridors.
  double width_consistent_share = 0.0;
  /// Band in free space: length-weighted share of corridor samples at which the clearance
  /// (of the cleaned map) is at least half the corridor's width minus one cell, i.e. the
  /// cross-section of the band drawn around the corridor line lies in free space there.
  double band_free_share = 0.0;
  /// Weakly connected components of the graph; connected = (components == 1).
  std::size_t components = 0;
  bool connected = false;
  /// Corridor-like free space: the centre cells of the passages, i.e. free cells with
  /// clearance c in [min_width_m / 2, corridor_max_width_m / 2] that are ridges of the
  /// clearance field (a maximum across some axis or diagonal) and the largest clearance
  /// within c / 2 of them (which drops the ridges of wall bumps and room corners): the centre
  /// lines of every passage a robot fits through that is not a wide hall.
  /// coverage = share of those cells within coverage_radius_m of a corridor.
  double coverage = 0.0;
  std::size_t corridor_like_cells = 0;
  /// All of the above hold: worst_free_share >= 0.99, connected.
  bool passed = false;
};

/// Counts of every stage, for the import report.
struct OccupancyStats {
  std::size_t free_cells = 0, occupied_cells = 0, unknown_cells = 0;  ///< as read
  std::size_t speckle_free_components = 0;   ///< small free components made wall
  std::size_t obstacle_islands_filled = 0;   ///< small obstacle islands made free
  std::size_t eroded_cells = 0;              ///< free cells lost to robot_radius_m
  std::size_t rings = 0, ring_vertices_traced = 0, ring_vertices_simplified = 0;
  std::size_t skeleton_vertices = 0, skeleton_edges = 0;  ///< medial axis as computed
  std::size_t spurs_pruned = 0, junctions_merged = 0;
  std::size_t widths_capped = 0;             ///< pieces whose width band_clearance_percentile lowered
  std::size_t rooms_collapsed = 0;           ///< rooms replaced by one node (collapse_rooms)
  std::size_t corridor_lines = 0;            ///< SourceLines given to build_graph
  BuildReport build;                         ///< what build_graph did
};

struct OccupancyImport {
  model::Graph graph;                        ///< map frame, metres; corridors with width
  std::vector<FreeSpacePolygon> free_space;  ///< cleaned (and eroded) free space, for drawing
  std::vector<SourceLine> corridor_lines;    ///< the straightened skeleton given to build_graph
  QualityReport quality;
  OccupancyStats stats;
};

/// Imports a map read by read_occupancy_map. Throws ContractError for options out of range
/// (negative or non-finite lengths, prune_factor < 0, sample step <= 0) and InputError(source =
/// the map's YAML) if no free space or no corridor remains.
OccupancyImport import_occupancy(const OccupancyMap& map, const OccupancyOptions& options = {},
                                 const OccupancyProgress& progress = {});

/// read_occupancy_map + import_occupancy.
OccupancyImport import_occupancy(const std::filesystem::path& yaml_path, const OccupancyOptions& options = {},
                                 const OccupancyProgress& progress = {});

}  // namespace routegraph::importers
