// routegraph export FORMAT GRAPH -o OUT: pictures (svg, dot), graph GeoJSON, and the formats of
// other tools (core/interop: nav2, rmf, rmf-building, graphml, node-link, lif), each checked by
// its target's lint before anything is written.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>

#include "commands/commands.hpp"
#include "routegraph/interop/interop.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::cli {
namespace {

struct ExportOptions {
  std::string format;
  std::string graph;
  std::string output;
  double scale = 0.0;  // svg: pixels per metre, 0 = automatic
  std::string level;   // svg: draw only this level (empty: one panel per level)
  bool junction_angles = false;
  bool no_labels = false;
  interop::ExportOptions interop;
  bool local = false;  // graphml: no UTM
};

std::vector<std::string> format_names() {
  std::vector<std::string> names{"svg", "dot", "geojson"};
  for (interop::Target target : interop::targets()) names.emplace_back(interop::to_string(target));
  return names;
}

/// ISO 8601 UTC of SOURCE_DATE_EPOCH (reproducible builds) or of now.
std::string export_timestamp() {
  std::time_t now = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) now = static_cast<std::time_t>(std::strtoll(epoch, nullptr, 10));
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

int run_export(ExportOptions options, const Context& context) {
  const model::Graph graph = load_graph(options.graph);
  std::string content;
  if (options.format == "svg") {
    io::SvgOptions svg;
    svg.pixels_per_metre = options.scale;
    svg.junction_angles = options.junction_angles;
    svg.node_labels = !options.no_labels;
    if (!options.level.empty()) {
      const bool named = std::any_of(graph.nodes.begin(), graph.nodes.end(),
                                     [&](const model::Node& n) { return n.level == options.level; });
      if (!named && !graph.find_level(options.level))
        throw UsageError("--level " + options.level + ": no node of " + options.graph + " is on that level");
      svg.level = options.level;
    }
    content = io::write_svg(graph, svg);
  } else if (options.format == "dot") {
    content = io::write_dot(graph);
  } else if (options.format == "geojson") {
    content = io::write_geojson(graph);
  } else {
    const interop::Target target = interop::parse_target(options.format);
    options.interop.graphml.utm = !options.local;
    options.interop.lif.timestamp = export_timestamp();
    content = interop::export_graph(graph, target, options.interop);  // lints first: LintError, nothing written
    for (const std::string& line : interop::export_notes(graph, target)) note(context, options.format + ": " + line);
  }
  io::write_file_atomic(options.output, content);
  note(context, "exported " + options.format + " to " + options.output);
  return kExitOk;
}

}  // namespace

Registration register_export(CLI::App& app, const Context& context) {
  return register_command<ExportOptions>(
      app, context, "export",
      "Write a graph as SVG, DOT, GeoJSON or for Nav2, Open-RMF, OSMnx/networkx, VDA 5050 LIF",
      [](CLI::App& sub, ExportOptions& o) {
        sub.add_option("FORMAT", o.format, "svg, dot, geojson, nav2, rmf, rmf-building, graphml, node-link or lif")
            ->required()
            ->check(CLI::IsMember(format_names()));
        add_graph_argument(sub, o.graph);
        sub.add_option("-o,--output", o.output, "file to write (any extension)")->required();
        sub.add_option("--scale", o.scale, "svg: pixels per metre (default: longer side about 1200 px)")
            ->check(CLI::PositiveNumber);
        sub.add_flag("--junction-angles", o.junction_angles, "svg: write each junction's turn angle");
        sub.add_flag("--no-labels", o.no_labels, "svg: no node labels");
        sub.add_option("--level", o.level, "svg: draw only this level (default: one panel per level)");
        sub.add_option("--frame", o.interop.nav2.frame, "nav2: the nodes' TF frame (default: map)");
        sub.add_option("--turn-penalty", o.interop.nav2.turn_penalty_m,
                       "nav2: metres added to the cost of edges leaving a junction (default: 0)")
            ->check(CLI::NonNegativeNumber);
        sub.add_option("--speed-limit", o.interop.nav2.speed_limit_percent,
                       "nav2: speed_limit (percent of the maximum speed) on every edge (default: none)")
            ->check(CLI::Range(0.0, 100.0));
        sub.add_option("--building-name", o.interop.rmf.building_name, "rmf, rmf-building: building name (default: the graph's)");
        sub.add_option("--lift-size", o.interop.rmf.lift_size_m, "rmf, rmf-building: lift cabin width and depth, metres (default: 2)")
            ->check(CLI::PositiveNumber);
        sub.add_flag("--local", o.local, "graphml: local metres and no CRS instead of UTM");
        sub.add_option("--vehicle-type", o.interop.lif.vehicle_type, "lif: vehicleTypeId (default: routegraph)");
      },
      [](const ExportOptions& o, const Context& context) { return run_export(o, context); });
}

}  // namespace routegraph::cli
