// `routegraph import osm|geojson|svg|indoorgml IN`: lines from a reader (importers/osm, geojson,
// svg, indoorgml) -> the topology builder (importers/polylines) -> route graph. The builder's
// options are shared by the four kinds.
#include <algorithm>
#include <cmath>
#include <map>

#include "commands/import.hpp"
#include "progress.hpp"
#include "routegraph/importers/geojson_lines.hpp"
#include "routegraph/importers/indoorgml.hpp"
#include "routegraph/importers/osm.hpp"
#include "routegraph/importers/polylines.hpp"
#include "routegraph/importers/svg_lines.hpp"

namespace routegraph::cli::import {
namespace {

struct LinesState {
  importers::BuildOptions build;
  bool keep_all_components = false;
  std::string tags;                         // osm tag filter
  std::optional<double> scale;              // svg metres per root user unit
  std::vector<std::string> controls;        // svg "X,Y=LAT,LON" (two)
  std::optional<double> flatten;            // svg curve tolerance, root user units
  std::optional<std::string> level;         // indoorgml only this level
  std::optional<int> utm_zone;              // indoorgml UTM zone of the coordinates
};

std::optional<model::GeoOrigin> parse_origin(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::vector<double> v = parse_latlon(text, "--origin", "LAT,LON", 0);
  return model::GeoOrigin{v[0], v[1], 0.0};
}

importers::SvgControlPoint parse_control(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw UsageError("--control '" + text + "': expected X,Y=LAT,LON");
  const model::Vec2 svg = parse_xy(text.substr(0, eq), "--control X,Y");
  const std::vector<double> geo = parse_latlon(text.substr(eq + 1), "--control", "X,Y=LAT,LON", 0);
  return {svg, geo[0], geo[1]};
}

Json counts_json(const std::map<std::string, std::size_t>& counts) {
  Json json = Json::object();
  for (const auto& [reason, count] : counts) json[reason] = count;
  return json;
}

// The builder's part of every kind: graph, georeference, report entries.
Imported build(std::vector<importers::SourceLine> lines, const std::optional<model::GeoOrigin>& origin,
               const LinesState& state, const CommonOptions& common, Json reader) {
  importers::BuildOptions options = state.build;
  options.keep_largest_component = !state.keep_all_components;
  if (common.default_width_m) options.default_width_m = common.default_width_m;
  importers::BuildReport report;
  Imported result;
  result.graph = importers::build_graph(lines, options, &report);
  result.report = std::move(reader);
  if (origin) {
    result.graph.origin = *origin;
    result.graph.georeferenced = true;
  }
  Json dropped = Json::array();
  std::map<std::string, std::size_t> by_reason;
  for (const auto& d : report.dropped) {
    dropped.push_back({{"id", d.id}, {"reason", d.reason}});
    ++by_reason[d.reason];
  }
  result.report["lines_in"] = report.lines_in;
  result.report["lines_used"] = report.lines_used;
  result.report["crossings"] = report.crossings;
  result.report["snapped_ends"] = report.snapped_ends;
  result.report["consolidated"] = report.consolidated;
  result.report["bends"] = report.bends;
  result.report["fragments_dropped"] = report.fragments_dropped;
  result.report["nodes_in_smaller_components"] = report.nodes_in_smaller_components;
  result.report["lines_dropped"] = counts_json(by_reason);
  result.report["dropped"] = dropped;  // every line by id: JSON only
  return result;
}

Imported run_osm(const LinesState& state, const std::string& input, const CommonOptions& common,
                 const Context& context) {
  importers::OsmOptions options;
  options.skip_bad_ways = common.skip_bad_lines;
  if (!state.tags.empty()) options.filter = importers::OsmTagFilter::parse(state.tags);
  options.origin = parse_origin(common.origin);
  Progress progress(context.quiet, "reading " + input, 0);
  options.progress = [&](std::size_t done, std::size_t total) {
    if (total > 0) progress.update(static_cast<std::size_t>(1000.0 * static_cast<double>(done) / total));
  };
  importers::OsmImport osm = importers::read_osm(input, options);
  progress.finish();
  const importers::OsmReport& r = osm.report;
  Json reader{{"tag_filter", options.filter.to_string()},
              {"nodes_read", r.nodes_read},
              {"ways_read", r.ways_read},
              {"ways_kept", r.ways_kept},
              {"ways_dropped", counts_json(r.ways_dropped)},
              {"relations_skipped", r.relations_skipped},
              {"missing_node_refs", r.missing_node_refs},
              {"widths_ignored", r.widths_ignored}};
  return build(std::move(osm.lines), osm.origin, state, common, std::move(reader));
}

Imported run_geojson(const LinesState& state, const std::string& input, const CommonOptions& common, const Context&) {
  importers::GeojsonLinesOptions options;
  options.origin = parse_origin(common.origin);
  importers::GeojsonLinesImport geojson = importers::read_geojson_lines(input, options);
  // A finished graph (node and corridor features with ids) is read as it is, not rebuilt.
  if (geojson.report.looks_like_graph_geojson)
    throw InputError(input, "a graph GeoJSON (nodes and corridors), not lines: read it as it is, e.g. "
                            "`routegraph convert " + input + " -o graph.rgx`");
  const importers::GeojsonLinesReport& r = geojson.report;
  Json reader{{"features", r.features}, {"lines", r.lines}, {"skipped", counts_json(r.skipped)},
              {"widths_ignored", r.widths_ignored}};
  return build(std::move(geojson.lines), geojson.origin, state, common, std::move(reader));
}

Imported run_svg(const LinesState& state, const std::string& input, const CommonOptions& common, const Context&) {
  importers::SvgLineOptions options;
  options.scale_m_per_unit = state.scale;
  for (const std::string& c : state.controls) options.control_points.push_back(parse_control(c));
  if (!options.control_points.empty() && options.control_points.size() != 2)
    throw UsageError("--control: give exactly two control points (or none)");
  if (state.flatten) options.read.flatten_tolerance = *state.flatten;
  importers::SvgLines svg = importers::read_svg_lines(input, options);
  Json reader{{"lines", svg.lines.size()}, {"scale_m_per_unit", svg.scale_m_per_unit}, {"scale_from", svg.scale_from},
              {"rotation_deg", svg.rotation_deg}};
  return build(std::move(svg.lines), svg.origin, state, common, std::move(reader));
}

Imported run_indoorgml(const LinesState& state, const std::string& input, const CommonOptions& common,
                       const Context&) {
  importers::IndoorGmlOptions options;
  options.only_level = state.level;
  options.utm_zone = state.utm_zone;
  importers::IndoorGmlLines gml = importers::read_indoorgml_lines(input, options);
  Json reader{{"states", gml.states}, {"transitions", gml.transitions}, {"merged_reverse", gml.merged_reverse},
              {"lines", gml.lines.size()}, {"level_heights_m", gml.level_heights}};
  return build(std::move(gml.lines), gml.origin, state, common, std::move(reader));
}

void add_build_options(CLI::App& sub, LinesState& s) {
  auto* g = sub.add_option_group("lines", "options of the osm, geojson, svg and indoorgml kinds (topology builder)");
  g->add_option("--snap", s.build.snap_tolerance_m,
                "metres: a line end this close to another line joins it there (default 0.5; 0 off)")
      ->check(CLI::NonNegativeNumber);
  g->add_option("--consolidate", s.build.consolidate_tolerance_m,
                "metres: junctions this close become one node, as OSMnx consolidate_intersections (default 0: off)")
      ->check(CLI::NonNegativeNumber);
  g->add_option("--bend-deg", s.build.bend_threshold_deg,
                "degrees: a line turning by more than this gets a node, corridors are straight (default 20)")
      ->check(CLI::Range(0.1, 179.9));
  g->add_option("--straighten", s.build.straighten_tolerance_m,
                "metres: how far a straight corridor may be from its line (default 1)")
      ->check(CLI::NonNegativeNumber);
  g->add_option("--min-fragment", s.build.min_fragment_m, "metres: shorter dead ends are dropped (default 1)")
      ->check(CLI::NonNegativeNumber);
  g->add_flag("--keep-all-components", s.keep_all_components,
              "keep every connected component (default: only the largest)");
  g->add_option("--tags", s.tags,
                "osm: ways to keep, 'key=value|value,key' (default: the pedestrian network, see the man page)");
  g->add_option("--scale", s.scale, "svg: metres per user unit of the root <svg> (after transforms and viewBox)")
      ->check(positive_metres());
  g->add_option("--control", s.controls, "svg: X,Y=LAT,LON, twice: geo-reference the drawing (fixes the scale)");
  g->add_option("--flatten", s.flatten, "svg: curve flattening tolerance, user units (default 0.1)")
      ->check(positive_metres());
  g->add_option("--level", s.level, "indoorgml: import only this level (levels from the states' heights)");
  g->add_option("--utm-zone", s.utm_zone, "indoorgml: UTM zone (1-60) of coordinates without a CRS")
      ->check(CLI::Range(1, 60));
}

}  // namespace

std::vector<Kind> line_kinds() {
  auto state = std::make_shared<LinesState>();
  using Run = Imported (*)(const LinesState&, const std::string&, const CommonOptions&, const Context&);
  const auto kind = [&](std::string name, std::string what, Run run) {
    Kind k;
    k.name = std::move(name);
    k.what = std::move(what);
    k.run = [state, run](const std::string& input, const CommonOptions& common, const Context& context) {
      return run(*state, input, common, context);
    };
    return k;
  };
  std::vector<Kind> kinds{
      kind("osm", "OpenStreetMap XML (.osm): ways of the pedestrian network (--tags) -> corridors", run_osm),
      kind("geojson", "GeoJSON LineString / MultiLineString features in WGS84 -> corridors", run_geojson),
      kind("svg", "SVG centre lines (line, polyline, polygon, rect, path; --scale or data-length-m)", run_svg),
      kind("indoorgml", "IndoorGML 1.0.3 navigation network (States, Transitions)", run_indoorgml)};
  kinds.front().add_options = [state](CLI::App& sub) { add_build_options(sub, *state); };
  return kinds;
}

}  // namespace routegraph::cli::import
