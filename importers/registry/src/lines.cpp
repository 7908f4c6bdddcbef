// The line kinds: osm, geojson, svg. A reader (importers/osm, geojson, svg) makes lines, the
// topology builder (importers/polylines) the graph; the builder's options are the same for
// the three kinds. indoorgml (here too, for its reader's kinship) takes the network as
// authored (importers/indoorgml indoorgml_graph), without the builder.
#include "internal.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/geojson/geojson_lines.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"
#include "routegraph/importers/registry/option_text.hpp"
#include "routegraph/importers/registry/report_json.hpp"

namespace routegraph::importers::detail {
namespace {

std::vector<OptionSpec> builder_options() {
  OptionSpec bend = typed("--bend-deg", "DEG", "degrees: a line turning by more than this gets a node, corridors are straight",
                          [](ImportOptions& o) { return &o.build.bend_threshold_deg; });
  bend.min = 0.1;
  bend.max = 179.9;
  return {non_negative("--snap", "METRES", "metres: a line end this close to another line joins it there; 0 off",
                       [](ImportOptions& o) { return &o.build.snap_tolerance_m; }),
          non_negative("--consolidate", "METRES",
                       "metres: junctions this close become one node, as OSMnx consolidate_intersections; 0 off",
                       [](ImportOptions& o) { return &o.build.consolidate_tolerance_m; }),
          bend,
          non_negative("--straighten", "METRES", "metres: how far a straight corridor may be from its line",
                       [](ImportOptions& o) { return &o.build.straighten_tolerance_m; }),
          non_negative("--min-fragment", "METRES", "metres: shorter dead ends are dropped",
                       [](ImportOptions& o) { return &o.build.min_fragment_m; }),
          typed("--keep-all-components", "", "keep every connected component (default: only the largest)",
                [](ImportOptions& o) { return &o.keep_all_components; })};
}

OptionSpec line_origin() {
  return origin_option(false, "LAT,LON of the local frame's origin (default: the data's centre)");
}

std::optional<model::GeoOrigin> geo_origin(const ImportOptions& options) {
  if (!options.origin) return std::nullopt;
  return options.origin->geo;
}

// The builder's part of every line kind: graph, geo-reference, report entries after the reader's.
// The builder's own errors (no corridor left) name the input file, like the reader's.
ImportResult build(const std::filesystem::path& input, const std::vector<SourceLine>& lines,
                   const std::optional<model::GeoOrigin>& origin, const ImportOptions& options, ReportJson reader) {
  BuildOptions build = options.build;
  build.keep_largest_component = !options.keep_all_components;
  if (options.default_width_m) build.default_width_m = options.default_width_m;
  BuildResult built;
  ImportResult result;
  try {
    built = build_graph(lines, build);
  } catch (const InputError& error) {
    if (error.source() != "lines") throw;
    throw InputError(input.string(), error.line(), error.element(),
                     error.message() + (lines.empty() ? " (the file has no line to import)" : ""));
  }
  result.graph = std::move(built.graph);
  result.report = std::move(reader);
  if (origin) result.graph.origin = *origin;
  const ReportJson counts = to_json(built.report);  // a named object: items() of a temporary would dangle
  for (const auto& [key, value] : counts.items()) result.report[key] = value;
  return result;
}

Importer line_kind(std::string name, std::string summary, std::string input, std::vector<OptionSpec> own) {
  Importer importer{std::move(name), std::move(summary), std::move(input), builder_options(), {}};
  importer.options.insert(importer.options.end(), own.begin(), own.end());
  return importer;
}

}  // namespace

Importer osm_importer() {
  OptionSpec tags;
  tags.name = "--tags";
  tags.value_name = "FILTER";
  tags.help = "ways to keep, 'key=value|value,key,key!~value' (overrides --network)";
  tags.default_note = "none: the --network preset";
  tags.parse = [](ImportOptions& o, const std::string& text) { o.osm_tags = OsmTagFilter::parse(text); };
  OptionSpec network;
  network.name = "--network";
  network.value_name = "walk|bike|drive|all";
  network.help = "the ways of OSMnx's network_type filter of that name";
  network.default_note = ImportOptions{}.osm_network;
  network.parse = [](ImportOptions& o, const std::string& text) {
    const auto& names = OsmTagFilter::network_names();
    if (std::find(names.begin(), names.end(), text) == names.end())
      throw UsageError("--network '" + text + "': expected walk, bike, drive or all");
    o.osm_network = text;
  };
  OptionSpec skip = typed("--skip-bad-lines", "", "cut ways at nodes missing from the file (counted) instead of failing",
                          [](ImportOptions& o) { return &o.skip_bad_lines; });
  Importer importer = line_kind("osm", "OpenStreetMap XML (.osm): ways of an OSMnx network (--network, --tags) -> corridors",
                                "OpenStreetMap XML file (.osm or .osm.gz)", {network, tags, line_origin(), skip});
  importer.run = [](const std::filesystem::path& input, const ImportOptions& options) {
    OsmOptions osm;
    osm.skip_bad_ways = options.skip_bad_lines;
    osm.filter = options.osm_tags ? *options.osm_tags : OsmTagFilter::network(options.osm_network);
    osm.origin = geo_origin(options);
    if (options.progress)
      osm.progress = [&](std::size_t done, std::size_t total) {
        if (total > 0) options.progress(static_cast<double>(done) / static_cast<double>(total));
      };
    OsmLines read = read_osm_lines(input, osm);
    ReportJson reader{{"network", options.osm_tags ? "tags" : options.osm_network}, {"tag_filter", osm.filter.to_string()}};
    const ReportJson counts = to_json(read.report);
    for (const auto& [key, value] : counts.items()) reader[key] = value;
    return build(input, read.lines, read.origin, options, std::move(reader));
  };
  return importer;
}

Importer geojson_importer() {
  Importer importer = line_kind("geojson", "GeoJSON LineString / MultiLineString features in WGS84 -> corridors",
                                "GeoJSON file of lines (not a graph GeoJSON)", {line_origin()});
  importer.run = [](const std::filesystem::path& input, const ImportOptions& options) {
    GeojsonLinesOptions geojson;
    geojson.origin = geo_origin(options);
    GeojsonLines read = read_geojson_lines(input, geojson);
    // A finished graph (node and corridor features with ids) is read as it is, not rebuilt.
    if (read.report.looks_like_graph_geojson)
      throw InputError(input.string(), "a graph GeoJSON (nodes and corridors), not lines: read it as it is, e.g. "
                                       "`routegraph convert " + input.string() + " -o graph.rgx`");
    return build(input, read.lines, read.origin, options, to_json(read.report));
  };
  return importer;
}

Importer svg_importer() {
  OptionSpec scale = positive("--scale", "METRES", "metres per user unit of the root <svg> (after transforms and viewBox)",
                              [](ImportOptions& o) { return &o.svg.scale_m_per_unit; });
  scale.default_note = "from data-length-m marks";
  OptionSpec control;
  control.name = "--control";
  control.value_name = "X,Y=LAT,LON";
  control.help = "twice: geo-reference the drawing (fixes the scale)";
  control.repeatable = true;
  control.parse = [](ImportOptions& o, const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw UsageError("--control '" + text + "': expected X,Y=LAT,LON");
    const model::Vec2 svg = parse_xy(text.substr(0, eq), "--control X,Y");
    const std::vector<double> geo = parse_latlon(text.substr(eq + 1), "--control", "X,Y=LAT,LON", 0);
    o.svg.control_points.push_back({svg, geo[0], geo[1]});
  };
  OptionSpec flatten = positive("--flatten", "UNITS", "curve flattening tolerance, user units",
                                [](ImportOptions& o) { return &o.svg.read.flatten_tolerance; });
  Importer importer = line_kind("svg", "SVG centre lines (line, polyline, polygon, rect, path; --scale or data-length-m)",
                                "SVG drawing of centre lines", {scale, control, flatten});
  importer.run = [](const std::filesystem::path& input, const ImportOptions& options) {
    if (!options.svg.control_points.empty() && options.svg.control_points.size() != 2)
      throw UsageError("--control: give exactly two control points (or none)");
    SvgLines read = read_svg_lines(input, options.svg);
    return build(input, read.lines, read.origin, options, to_json(read));
  };
  return importer;
}

Importer indoorgml_importer() {
  OptionSpec level = typed("--level", "LEVEL", "import only this level (its States and the Transitions within it)",
                           [](ImportOptions& o) { return &o.indoorgml_level; });
  level.default_note = "every level";
  OptionSpec zone = typed("--utm-zone", "ZONE", "UTM zone (1-60) of coordinates without a CRS",
                          [](ImportOptions& o) { return &o.indoorgml_utm_zone; });
  zone.min = 1;
  zone.max = 60;
  OptionSpec crossings = typed("--node-crossings", "",
                               "add a node where Transitions of one level cross in the plan (never across levels)",
                               [](ImportOptions& o) { return &o.indoorgml_node_crossings; });
  // As authored: States are nodes, Transitions corridors; the topology builder is not used,
  // so its options are not this kind's.
  Importer importer{"indoorgml", "IndoorGML 1.0.3 navigation network as authored (States -> nodes, Transitions -> corridors, levels, lifts, stairs)",
                    "IndoorGML 1.0.3 file", {level, zone, crossings}, {}};
  importer.run = [](const std::filesystem::path& input, const ImportOptions& options) {
    IndoorGmlOptions gml;
    gml.only_level = options.indoorgml_level;
    gml.utm_zone = options.indoorgml_utm_zone;
    gml.node_crossings = options.indoorgml_node_crossings;
    IndoorGmlGraph read = read_indoorgml_graph(input, gml);
    ImportResult result;
    result.report = to_json(read);  // before the graph moves out: the report lists its levels
    result.graph = std::move(read.graph);
    if (options.default_width_m)
      for (model::Corridor& c : result.graph.corridors)
        if (!c.width) c.width = options.default_width_m;
    return result;
  };
  return importer;
}

}  // namespace routegraph::importers::detail
