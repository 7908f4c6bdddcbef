#pragma once
// Stages of the occupancy importer, shared between its translation units (not installed).
// Grid metres: x = column * resolution, y = row * resolution from the lower-left corner of
// cell (0, 0); OccupancyMap::to_map turns them into map-frame metres.
#include <cstdint>
#include <functional>
#include <vector>

#include "routegraph/geometry/skeleton.hpp"
#include "routegraph/importers/occupancy/occupancy.hpp"

namespace routegraph::importers::occupancy_detail {

/// A binary free-space grid with the map's size and resolution; outside the grid is wall.
struct FreeGrid {
  int width = 0, height = 0;
  double resolution_m = 0.0;
  std::vector<std::uint8_t> free;  ///< 1 free, 0 wall; index row * width + column

  bool is_free(int column, int row) const {
    return column >= 0 && row >= 0 && column < width && row < height &&
           free[static_cast<std::size_t>(row) * width + column] != 0;
  }
  /// Free cell under a point in grid metres (false outside the grid).
  bool is_free_at(const model::Vec2& grid_m) const;
};

/// Free cells of the map (unknown and occupied are wall).
FreeGrid free_grid(const OccupancyMap& map);

/// Fills obstacle islands (8-connected wall components not touching the border) smaller than
/// min_obstacle_cells, then drops 4-connected free components smaller than min_free_cells.
/// Returns {islands filled, free components dropped}.
std::pair<std::size_t, std::size_t> remove_speckle(FreeGrid& grid, std::size_t min_free_cells,
                                                   std::size_t min_obstacle_cells);

/// Clearance of every cell centre: Euclidean distance to the nearest wall cell's boundary
/// (distance between centres minus half a cell), metres; 0 on wall cells. Index like FreeGrid.
std::vector<float> clearance_field(const FreeGrid& grid);

/// Makes wall every free cell whose clearance is below radius_m; returns how many.
std::size_t erode(FreeGrid& grid, const std::vector<float>& clearance, double radius_m);

/// One traced outline: free space on its left; counter-clockwise = outer boundary of a free
/// component, clockwise = a hole. component: the 4-connected free component it bounds.
struct TracedRing {
  geometry::Ring points;  ///< grid metres, collinear runs merged
  bool outer = false;
  int component = 0;
};

/// Marching squares over the cell centres (saddles keep free cells apart, so free space is
/// 4-connected and rings never touch).
std::vector<TracedRing> trace_rings(const FreeGrid& grid);

/// Whether the straight segment between two points (grid metres) stays in free space.
using SegmentTest = std::function<bool(const model::Vec2&, const model::Vec2&)>;

/// Clearance (metres) of the free space the skeleton was made from at a point (grid metres);
/// 0 on walls.
using ClearanceAt = std::function<double(const model::Vec2&)>;

/// Medial-axis graph -> straight corridor lines (grid metres) with width = 2 x clearance:
/// spur pruning, junction-cluster merging, Douglas-Peucker straightening (a straight piece
/// is split further where it would leave free space). A piece's width is 2 x the median
/// skeleton clearance it straightens, capped at 2 x the band_clearance_percentile of the
/// clearance sampled along the straight piece itself (line_clearance), so that the band
/// stays in free space where the line runs off-centre or past a narrowing (sampled every
/// sample_step_m; never below min_width_m). line_clearance may be empty: no cap.
struct CorridorStats {
  std::size_t spurs_pruned = 0, junctions_merged = 0;
  std::size_t widths_capped = 0;  ///< pieces whose width the line's own clearance lowered
};
std::vector<SourceLine> corridor_lines(const geometry::MedialAxis& axis, const OccupancyOptions& options,
                                       const SegmentTest& segment_free, const ClearanceAt& line_clearance,
                                       double sample_step_m, CorridorStats& stats);

/// Room collapsing (OccupancyOptions::collapse_rooms): the medial axis without its vertices of
/// clearance <= door_max_width_m / 2 falls apart into wide regions, its narrow vertices into
/// narrow pieces; a piece touching two regions or more is a door. The region with the most
/// doors (then the longest skeleton) is the corridor network; every other region with a door
/// whose largest clearance is at least room_min_width_m / 2 is a room, if the straight segment
/// from its vertex of largest clearance to the room-side vertex of each door is free. A
/// room's edges, and those of narrow pieces touching only it, are replaced by edges from
/// that vertex to its door vertices (the other vertices are left without edges). Returns
/// the number of rooms collapsed. Edges between wide vertices that pass a narrow point of
/// line_clearance (sampled every sample_step_m; a door in a thin wall) are split there first.
std::size_t collapse_rooms(geometry::MedialAxis& axis, const OccupancyOptions& options, const SegmentTest& segment_free,
                           const ClearanceAt& line_clearance, double sample_step_m);

/// Clearance at a point (grid metres) from a clearance field: the value of the cell under it.
double clearance_at(const FreeGrid& grid, const std::vector<float>& clearance, const model::Vec2& grid_m);

/// The quality report of a graph (map frame) against the cleaned grid and its clearance.
QualityReport assess_quality(const model::Graph& graph, const OccupancyMap& map, const FreeGrid& cleaned,
                             const std::vector<float>& clearance, const OccupancyOptions& options);

}  // namespace routegraph::importers::occupancy_detail
