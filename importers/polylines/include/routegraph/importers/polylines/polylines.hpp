#pragma once
// The topology builder shared by every polyline importer (OSM, GeoJSON, SVG centre lines,
// IndoorGML, and the skeletons of floor plans): lines in the local frame -> a route graph of
// straight corridors with a node at every shared vertex, crossing, snapped near miss and bend.
//
// Frame: every coordinate is metres in the graph's local frame (x east, y north for
// geo-referenced inputs); readers convert before calling. CGAL is used inside (exact crossing
// predicates through routegraph::geometry), never in this header.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// One input line: an OSM way, a GeoJSON LineString, an SVG centre line, an IndoorGML
/// transition, a skeleton branch.
struct SourceLine {
  std::vector<model::Vec2> points;   ///< metres, local frame, in drawing order; >= 2 distinct
  std::string id;                    ///< provenance, e.g. "osm:way/123", "svg:path#hall-1"
  std::optional<double> width;       ///< metres, free width if the source says so
  bool oneway = false;               ///< true: only first -> last point may be driven
  std::optional<std::string> level;  ///< floor / level label, kept on the nodes of this line
  /// Vertical layer within a level (OSM layer, bridges above 0, tunnels below): lines on
  /// different layers cross without meeting (no crossing node, no snap); they still join at
  /// vertices they share.
  int layer = 0;
  std::optional<std::string> name;   ///< human label, kept on the corridors
};

/// Tuning of build_graph. Lengths in metres, angles in degrees. Every default is documented in
/// importers/polylines/README.md with its reason.
struct BuildOptions {
  /// A line end this close to another line (not sharing a vertex with it) snaps onto it: the
  /// other line is split at the projection and joined there (near misses in hand-drawn and
  /// mapped data). 0 disables snapping.
  double snap_tolerance_m = 0.5;
  /// Junction nodes (degree >= 3 or dead-end-free crossings) closer than this are merged into
  /// one node at their centroid, corridors between them removed (OSMnx
  /// consolidate_intersections with the same tolerance). 0 disables consolidation.
  double consolidate_tolerance_m = 0.0;
  /// A line that turns by more than this at an inner vertex gets a node there: route-graph
  /// corridors are straight, bends are corners. Smaller turns are merged into straight
  /// corridors (degree-2 nodes that are not bends are removed) as long as the straight corridor
  /// stays within straighten_tolerance_m of the line.
  double bend_threshold_deg = 20.0;
  /// Metres: how far a straightened corridor may be from the line it replaces.
  double straighten_tolerance_m = 1.0;
  /// Dead-end corridors shorter than this are dropped (slivers from crossings and snaps).
  double min_fragment_m = 1.0;
  /// Keep only the largest connected component (weakly connected), dropping the rest.
  bool keep_largest_component = true;
  /// Width for corridors whose lines carry none; unset: corridors without width.
  std::optional<double> default_width_m;
};

/// What build_graph did, for the import report.
struct BuildReport {
  std::size_t lines_in = 0;          ///< lines given
  std::size_t lines_used = 0;        ///< lines that contributed a corridor
  std::size_t crossings = 0;         ///< nodes made where lines cross without a shared vertex
  std::size_t snapped_ends = 0;      ///< line ends snapped onto another line
  std::size_t consolidated = 0;      ///< nodes merged away by consolidation
  std::size_t bends = 0;             ///< nodes made at bends of single lines
  std::size_t fragments_dropped = 0; ///< dead-end fragments shorter than min_fragment_m
  std::size_t nodes_in_smaller_components = 0;  ///< nodes dropped with keep_largest_component
  /// Lines dropped entirely, each with its id and why ("fewer than 2 distinct points",
  /// "not finite", "in a smaller connected component", ...).
  struct Dropped {
    std::string id, reason;
  };
  std::vector<Dropped> dropped;
};

/// What build_graph made.
struct BuildResult {
  model::Graph graph;
  BuildReport report;
};

/// Builds the route graph: nodes "n1", "n2", ... (first-seen order), corridors "c1", ... each
/// straight (no bend geometry: every bend is a node), two-way unless all of its source lines
/// are one-way in the same direction, with width (the lines' width, else default_width_m),
/// name and provenance (the ids of every line it came from, deduplicated, in input order) and
/// the level of its lines on its nodes. The result passes validation without errors.
/// Never throws for bad lines (they are dropped and reported); throws ContractError for
/// options out of range (negative or non-finite tolerances, bend_threshold_deg outside
/// (0, 180)) and InputError(source = "lines") if no corridor remains.
/// The clean-up after straightening is cleanup_pipeline (stages.hpp), run on the straight
/// corridors: the same stages any graph can be given.
BuildResult build_graph(const std::vector<SourceLine>& lines, const BuildOptions& options = {});

}  // namespace routegraph::importers
