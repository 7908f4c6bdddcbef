#pragma once
// IndoorGML 1.0.3 reader: the navigation network (the dual graph of States and Transitions
// in MultiLayeredGraph/SpaceLayer/nodes|edges) and the cells of the primal space (CellSpace,
// TransitionSpace, GeneralSpace, ...: id, name, description, class, function, usage, level;
// not their solids).
//
// Two ways to use it:
//   - indoorgml_graph: the graph as authored (routegraph import indoorgml). Every State is a
//     node (id = gml:id), every Transition a corridor (id = gml:id) with its curve as the
//     corridor's geometry; reverse pairs merged; no node added unless
//     IndoorGmlOptions::node_crossings asks for nodes where Transitions of one level cross.
//     Transitions between levels are vertical links (Corridor::vertical).
//   - indoorgml_lines: one SourceLine per Transition for build_graph (polylines.hpp), for
//     callers that want the topology builder's rules (crossings, snaps, bends as nodes).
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
// Levels, for each State, the first of:
//   1. the `level` of its dual cell (IndoorGML 2.0 CellSpace/level), as written;
//   2. `storey="F1"` (or floor=, level=) in the gml:description of the State, then of its
//      dual cell (the key="value": convention of the PNU / InFactory writers);
//   3. its z: States whose z differ by less than level_z_tolerance_m share a level; levels are
//      numbered upwards from lowest_level in order of height.
// A level's elevation is the mean z of its States (file units, metres for metric CRSs; unset
// for 2D files). A Transition whose two States share a level lies on it; one between two
// levels is a vertical link.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// A State (node of the navigation network), as in the file.
struct IndoorState {
  std::string id;                          ///< gml:id
  std::optional<std::string> name;         ///< gml:name
  std::optional<Eigen::Vector3d> position; ///< file CRS; z 0 for 2D files; unset: no gml:Point
  std::optional<std::string> duality;      ///< referenced CellSpace id, without '#'
  std::optional<std::string> description;  ///< gml:description (e.g. `type="elevator":`)
  int line = 0;                            ///< line in the file
};

/// A cell of the primal space (CellSpace or one of its navigation subtypes), without geometry.
struct IndoorCell {
  std::string id;                           ///< gml:id
  std::string type;                         ///< element name: CellSpace, TransitionSpace, GeneralSpace, ...
  std::optional<std::string> name;          ///< gml:name
  std::optional<std::string> description;   ///< gml:description (e.g. `storey="F1":`)
  std::optional<std::string> cell_class;    ///< navi class (a code or a word, e.g. "stair")
  std::optional<std::string> function;      ///< navi function
  std::optional<std::string> usage;         ///< navi usage
  std::optional<std::string> level;         ///< IndoorGML 2.0 CellSpace level
  int line = 0;
};

/// A Transition (edge of the navigation network), as in the file.
struct IndoorTransition {
  std::string id;                     ///< gml:id
  std::string from, to;               ///< State ids of its two connects, in file order
  std::vector<Eigen::Vector3d> curve; ///< gml:LineString, file CRS; empty if it has none
  std::optional<double> weight;       ///< <weight>, if present
  std::optional<std::string> name;        ///< gml:name
  std::optional<std::string> description; ///< gml:description
  int line = 0;
};

struct IndoorNetwork {
  std::vector<IndoorState> states;             ///< file order, all SpaceLayers
  std::vector<IndoorTransition> transitions;   ///< file order, all SpaceLayers
  std::vector<IndoorCell> cells;               ///< file order, the primal space's cells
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
  std::optional<std::string> only_level;     ///< keep only this level (its States, its Transitions)
  /// A Transition that runs back along another one is merged into it: IndoorGML files often
  /// list each passage once per direction. indoorgml_lines: same States reversed and the same
  /// curve reversed. indoorgml_graph: ids `X` and `X-REVERSE`, or the same States reversed.
  bool merge_reverse_pairs = true;
  /// indoorgml_graph only: Transitions of one level that cross in the plan get a node at the
  /// crossing (ids x1, x2, ...), splitting them (pieces T1/1, T1/2, ...); never across
  /// levels, never on vertical links. Default off: the graph as authored.
  bool node_crossings = false;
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

struct IndoorGmlGraph {
  /// Nodes: every State (of only_level, if given), id = gml:id, name = gml:name, position in
  /// local metres, level as above; then crossing nodes x1, ... (node_crossings). Corridors:
  /// one per Transition after merging reverse pairs, id = the first one's gml:id, two-way,
  /// name "<state name> - <state name>" when both States have one, provenance
  /// "indoorgml:<id>" of every Transition merged, geometry the curve (turned round if drawn
  /// from the second State, the States' points added where it stops more than 1 mm short;
  /// none when it is the straight segment). Vertical links (States on different levels):
  /// Corridor::vertical with kind and shaft (below), measured_length the 3D length of the
  /// curve (a lift is a point in the plan). Graph::levels: every level, lowest first.
  model::Graph graph;
  std::size_t states = 0;               ///< States read
  std::size_t transitions = 0;          ///< Transitions read
  std::size_t merged_reverse = 0;       ///< Transitions merged into their reverse twin
  std::size_t vertical_links = 0;       ///< corridors between levels
  std::size_t crossings = 0;            ///< nodes made by node_crossings (0 without it)
  std::size_t isolated_states = 0;      ///< States without any Transition (kept as nodes)
  std::vector<double> level_heights;    ///< elevation of each level with one, lowest first
};

/// The kind of a vertical link between States a and b, from (first match) the dual cells'
/// class, function and usage, then the cells' and the States' descriptions and names, then
/// the Transition's description and name, as words: "elevator"/"lift" -> lift, "escalator",
/// "stair" -> stairs, "ramp"; without any: lift when the two States are within 0.1 m in the
/// plan, else stairs. `shaft`: the gml:name of the cell that gave the kind, else empty
/// (indoorgml_graph then names each group of linked vertical links "<kind>-<k>").
model::VerticalLink vertical_link_of(const IndoorNetwork& network, const IndoorTransition& transition,
                                     double plan_distance_m);

/// The graph as authored (see IndoorGmlGraph). Throws as indoorgml_lines (no Transition left:
/// InputError; options out of range: ContractError); a State with neither a position nor a
/// curve ending at it is an InputError naming it.
IndoorGmlGraph indoorgml_graph(const IndoorNetwork& network, const std::string& source,
                               const IndoorGmlOptions& options = {});
/// read_indoorgml_network + indoorgml_graph.
IndoorGmlGraph read_indoorgml_graph(const std::filesystem::path& path, const IndoorGmlOptions& options = {});

}  // namespace routegraph::importers
