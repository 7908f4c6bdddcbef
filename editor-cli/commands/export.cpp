// routegraph export svg|dot|geojson GRAPH -o OUT: pictures and exchange formats.
#include "commands/commands.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::cli {
namespace {

struct ExportOptions {
  std::string format;  // svg, dot, geojson
  std::string graph;
  std::string output;
  double scale = 0.0;  // pixels per metre, 0 = automatic
  bool junction_angles = false;
  bool no_labels = false;
};

int run_export(const ExportOptions& options, const Context& context) {
  const model::Graph graph = load_graph(options.graph);
  std::string content;
  if (options.format == "svg") {
    io::SvgOptions svg;
    svg.pixels_per_metre = options.scale;
    svg.junction_angles = options.junction_angles;
    svg.node_labels = !options.no_labels;
    content = io::write_svg(graph, svg);
  } else if (options.format == "dot") {
    content = io::write_dot(graph);
  } else {
    content = io::write_geojson(graph);
  }
  io::write_file_atomic(options.output, content);
  note(context, "exported " + options.format + " to " + options.output);
  return kExitOk;
}

}  // namespace

Registration register_export(CLI::App& app, const Context& context) {
  return register_command<ExportOptions>(
      app, context, "export", "Write a graph as an SVG picture, a GraphViz DOT file or GeoJSON",
      [](CLI::App& sub, ExportOptions& o) {
        sub.add_option("FORMAT", o.format, "svg, dot or geojson")
            ->required()
            ->check(CLI::IsMember({"svg", "dot", "geojson"}));
        add_graph_argument(sub, o.graph);
        sub.add_option("-o,--output", o.output, "file to write (any extension)")->required();
        sub.add_option("--scale", o.scale, "svg: pixels per metre (default: longer side about 1200 px)")
            ->check(CLI::PositiveNumber);
        sub.add_flag("--junction-angles", o.junction_angles, "svg: write each junction's turn angle");
        sub.add_flag("--no-labels", o.no_labels, "svg: no node labels");
      },
      run_export);
}

}  // namespace routegraph::cli
