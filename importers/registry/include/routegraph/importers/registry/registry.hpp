#pragma once
// One import pipeline (issue 13): every kind of input the importers read, as an explicit list
// of Importer entries (no static-initializer registration; the list is importers() in
// registry.cpp, in --help order). An import of any kind is one call:
//
//   importers::ImportOptions options;            // every default is in here
//   options.build.snap_tolerance_m = 1.0;        // what the caller changes
//   importers::ImportResult r = importers::find_importer("osm")->run("campus.osm", options);
//
// ImportResult holds the graph (named, geo-referenced as the kind and options say), the
// report as JSON data (one to_json per report type, report_json.hpp) and the pictures to draw
// over it. Each Importer lists the options it reads (OptionSpec): the CLI builds `routegraph
// import KIND` from them, the man page is checked against them, and a caller setting an option
// of another kind can be told which kind owns it.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "routegraph/importers/occupancy/occupancy.hpp"
#include "routegraph/importers/osm/osm.hpp"
#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/importers/polylines/stages.hpp"
#include "routegraph/importers/svg/svg_lines.hpp"
#include "routegraph/importers/trajectory/trajectory.hpp"
#include "routegraph/importers/walls/walls.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/graph.hpp"
#include "routegraph/error.hpp"

namespace routegraph::importers {

/// Report data: keys in the order they are written.
using ReportJson = nlohmann::ordered_json;

/// Where the graph's local frame sits on the earth: --origin LAT,LON (line kinds: the frame's
/// origin) or LAT,LON[,YAW_DEG] (occupancy, walls: the map frame's (0, 0), YAW_DEG the heading
/// of its x axis, degrees counter-clockwise from east).
struct GeoPlacement {
  model::GeoOrigin geo;
  double yaw_deg = 0.0;
};

/// Every option of every kind, with its default. A kind reads the shared options and its own
/// (Importer::options lists which); the rest is ignored by it.
struct ImportOptions {
  // --- shared by every kind
  std::optional<double> default_width_m;  ///< metres: width of corridors the input gives none
  std::string graph_name;                 ///< Graph::name; empty: the kind's name, else the input's stem
  /// The kinds that read them:
  std::optional<GeoPlacement> origin;     ///< osm, geojson, occupancy, walls: geo-reference
  bool skip_bad_lines = false;            ///< osm: cut ways at missing nodes; trajectory: skip bad lines
  /// Progress of long work in [0, 1]; may be empty.
  std::function<void(double fraction)> progress;
  /// Stages run on the graph of every kind after its import, in order (stages.hpp: e.g.
  /// cleanup_pipeline(build), keep_largest_component, straighten); import_file runs them and
  /// reports each under "stages". Empty (the default): none.
  Pipeline stages;

  // --- osm, geojson, svg: the topology builder (importers/polylines); indoorgml: as authored
  BuildOptions build;                     ///< keep_largest_component is set from keep_all_components
  bool keep_all_components = false;
  std::string osm_network = "walk";       ///< osm: OSMnx network preset (OsmTagFilter::network)
  std::optional<OsmTagFilter> osm_tags;   ///< osm: --tags; set, it overrides osm_network
  SvgLineOptions svg;                     ///< svg: scale, control points, curve flattening
  std::optional<std::string> indoorgml_level;      ///< indoorgml: only this level
  std::optional<int> indoorgml_utm_zone;           ///< indoorgml: UTM zone without a CRS
  bool indoorgml_node_crossings = false;           ///< indoorgml: node crossings within each level

  // --- occupancy, walls
  OccupancyOptions occupancy;
  WallPlanOptions walls;  ///< walls: scale, curve flattening, resolution, wall thickness

  // --- trajectory
  TrajectoryOptions trajectory;  ///< graph_name and default_width_m come from the shared ones
};

/// A typed place in ImportOptions that an option writes to.
using OptionTarget = std::variant<double*, std::optional<double>*, std::optional<int>*, std::optional<std::string>*, bool*>;

/// One option an importer reads (a command-line option of `routegraph import KIND`).
struct OptionSpec {
  std::string name;        ///< "--snap"
  std::string value_name;  ///< "METRES", "LAT,LON", ... (empty for a flag)
  std::string help;        ///< what it means, units first ("metres: ..."); no default in it
  /// Where a typed option goes in an ImportOptions; or, for text that is parsed (LAT,LON, a tag
  /// filter), `parse` instead.
  std::function<OptionTarget(ImportOptions&)> target;
  /// Parses one occurrence of a text option into the options; throws UsageError naming the
  /// option for bad text. Set exactly when `target` is not.
  std::function<void(ImportOptions&, const std::string& text)> parse;
  bool repeatable = false;       ///< parse: may be given several times (--control)
  std::optional<double> min, max;///< numbers: allowed range (inclusive)
  bool positive = false;         ///< numbers: must be > 0
  /// Shown as the default in help instead of the value in a default ImportOptions (for
  /// defaults that depend on other options); empty: that value, if the target has one.
  std::string default_note;
};

/// What an import made.
struct ImportResult {
  model::Graph graph;
  ReportJson report = ReportJson::object();  ///< the kind's report entries, in report order
  std::vector<io::SvgOverlay> overlays;      ///< drawn over the graph (e.g. the free space)
  std::vector<std::string> notes;            ///< lines worth telling a user (quality not passed)
};

/// A kind of input.
struct Importer {
  std::string name;     ///< KIND on the command line
  std::string summary;  ///< one line: what INPUT is and what becomes of it
  std::string input;    ///< what INPUT is, for usage lines ("OSM XML file (.osm, .osm.gz)")
  std::vector<OptionSpec> options;  ///< the kind's own options (shared ones: shared_options())
  /// INPUT -> graph and report. Throws InputError for bad input, UsageError for option values
  /// that make no sense together, ContractError for values out of range.
  std::function<ImportResult(const std::filesystem::path& input, const ImportOptions& options)> run;
};

/// Every importer, in help order: trajectory, osm, geojson, svg, indoorgml, occupancy, walls,
/// nav2, rmf.
const std::vector<Importer>& importers();
/// The importer of that name, nullptr if none.
const Importer* find_importer(std::string_view name);
/// "trajectory, osm, ...": the names, for messages.
std::string importer_names();
/// The options every kind reads: --default-width, --name.
const std::vector<OptionSpec>& shared_options();
/// The kinds (in help order) whose options list `name` ("--min-width" -> {"occupancy", "walls"}).
std::vector<std::string> kinds_with_option(std::string_view name);
/// The default shown in help for `option`: its default_note, else the value in a default
/// ImportOptions ("0.5", "20"); empty if it has none (an unset optional, a flag).
std::string default_text(const OptionSpec& option);

/// Runs the importer `kind` (find_importer) on `input`, then options.stages on its graph: the
/// one call every caller makes. Throws UsageError for an unknown kind, else as Importer::run
/// and the stages.
ImportResult import_file(std::string_view kind, const std::filesystem::path& input, const ImportOptions& options = {});

}  // namespace routegraph::importers
