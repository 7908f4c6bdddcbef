#pragma once
// IndoorGML 1.0.3 reader: the navigation network (the dual graph of States and Transitions
// in MultiLayeredGraph/SpaceLayer/nodes|edges) as SourceLines for build_graph (polylines.hpp).
// The primal space (CellSpace solids) is not read.
//
// Coordinates. gml:pos / gml:posList hold 2 or 3 numbers per point in the file's CRS (the
// srsName of the geometry or of an ancestor, often absent). They are taken as
//   - geographic (latitude, longitude[, height], EPSG axis order) if srsName names EPSG 4326
//     or 4979: converted to the ENU frame (geo::LocalFrame) at the bounding-box centre of the
//     states, which becomes the result's GeoOrigin;
//   - UTM if srsName names EPSG 326zz/327zz (WGS 84) or 258zz (ETRS89), or the caller gives
//     a zone: easting, northing[, height]; converted through lat/lon to the ENU frame at the
//     geodetic position of the offset point (see below), which becomes the GeoOrigin
//     (so grid convergence and the UTM scale factor are removed);
//   - otherwise a local metric frame, x east, y north, z up (FJK-Haus: no srsName, UTM-sized
//     numbers): x, y minus the offset point.
// Offset point: IndoorGmlOptions::offset, else the bounding-box minimum of the states' x, y
// rounded down to whole metres, so that local coordinates are small.
//
// Levels: z (the third coordinate) of the States. States whose z differ by less than
// level_z_tolerance_m share a level; levels are numbered upwards from lowest_level in order of
// height. A transition whose two states share a level carries it; one between levels (stairs,
// lifts) carries none. 2D files have no levels. NOTE: build_graph works in the plane, so
// the floors of a multi-storey file lie on top of each other and cross; use only_level to
// import one floor at a time. A vertical transition (lift) collapses to one point in the
// plane; build_graph drops it and reports it.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "routegraph/importers/polylines.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// A State (node of the navigation network), as in the file.
struct IndoorState {
  std::string id;                          ///< gml:id
  std::optional<std::string> name;         ///< gml:name
  std::optional<Eigen::Vector3d> position; ///< file CRS; z 0 for 2D files; unset: no gml:Point
  std::optional<std::string> duality;      ///< referenced CellSpace id, without '#'
  int line = 0;                            ///< line in the file
};

/// A Transition (edge of the navigation network), as in the file.
struct IndoorTransition {
  std::string id;                     ///< gml:id
  std::string from, to;               ///< State ids of its two connects, in file order
  std::vector<Eigen::Vector3d> curve; ///< gml:LineString, file CRS; empty if it has none
  std::optional<double> weight;       ///< <weight>, if present
  int line = 0;
};

struct IndoorNetwork {
  std::vector<IndoorState> states;             ///< file order, all SpaceLayers
  std::vector<IndoorTransition> transitions;   ///< file order, all SpaceLayers
  std::optional<std::string> srs_name;         ///< first srsName found on the network, if any
  bool three_d = false;                        ///< positions carry a z
};

/// Reads the navigation network. Throws InputError (file, line, element, what) for unreadable
/// files, malformed or truncated XML, a root that is not IndoorFeatures, no State at all ("no
/// navigation network"), a Transition whose connects are not exactly two or name an unknown
/// State, a bad or non-finite coordinate, and duplicate State ids.
IndoorNetwork read_indoorgml_network(const std::filesystem::path& path);
/// The same for text in memory; `source` names it in errors.
IndoorNetwork parse_indoorgml_network(std::string_view text, const std::string& source);

struct IndoorGmlOptions {
  /// Subtracted from x, y (file CRS units) of local and UTM files; unset: see above.
  std::optional<model::Vec2> offset;
  /// UTM zone (1..60) of the coordinates when srsName does not say; unset: srsName decides.
  std::optional<int> utm_zone;
  bool utm_north = true;                     ///< hemisphere of utm_zone
  double level_z_tolerance_m = 1.0;          ///< > 0; states closer in z share a level
  int lowest_level = 0;                      ///< number of the lowest level
  std::optional<std::string> only_level;     ///< keep only transitions within this level
  /// A transition that runs back along another one (same states reversed, same curve
  /// reversed) is merged into it: IndoorGML files often list each passage once per direction.
  bool merge_reverse_pairs = true;
};

struct IndoorGmlLines {
  /// One per Transition (after merging reverse pairs), in file order. id
  /// "indoorgml:<transition id>[+<reverse id>]:<from state>-<to state>"; name: the two states'
  /// gml:names "a - b" if both have one; points: the curve in local metres, with the states'
  /// positions added at the ends when the curve does not reach them (> 1 mm away), and
  /// reversed if it runs from the second state to the first.
  std::vector<SourceLine> lines;
  std::size_t states = 0;                 ///< States read
  std::size_t transitions = 0;            ///< Transitions read
  std::size_t merged_reverse = 0;         ///< Transitions merged into their reverse twin
  model::Vec2 offset{0.0, 0.0};           ///< offset point used (file CRS units)
  std::optional<model::GeoOrigin> origin; ///< set for geographic and UTM files
  std::vector<double> level_heights;      ///< z of each level, lowest first (level lowest_level + k)
};

/// Lines from a network read before. Throws ContractError for options out of range and
/// InputError(source) if a transition has neither a curve nor positions for its states, or if
/// no line remains (e.g. only_level names no level).
IndoorGmlLines indoorgml_lines(const IndoorNetwork& network, const std::string& source,
                               const IndoorGmlOptions& options = {});
/// read_indoorgml_network + indoorgml_lines.
IndoorGmlLines read_indoorgml_lines(const std::filesystem::path& path, const IndoorGmlOptions& options = {});

}  // namespace routegraph::importers
