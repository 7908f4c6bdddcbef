// routegraph convert IN -o OUT: native XML <-> GeoJSON, chosen by the extensions.
#include "commands/commands.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::cli {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
};

int run_convert(const ConvertOptions& options, const Context& context) {
  const model::Graph graph = load_graph(options.input);
  io::write_graph(graph, options.output);
  note(context, "converted " + options.input + " -> " + options.output + " (" +
                    counted(graph.nodes.size(), "node") + ", " + counted(graph.corridors.size(), "corridor") + ")");
  return kExitOk;
}

}  // namespace

Registration register_convert(CLI::App& app, const Context& context) {
  return register_command<ConvertOptions>(
      app, context, "convert", "Convert a graph between native XML and GeoJSON (by file extension)",
      [](CLI::App& sub, ConvertOptions& o) {
        add_graph_argument(sub, o.input, "IN");
        sub.add_option("-o,--output", o.output, "output graph file (.rgx/.xml, .geojson/.json)")
            ->required()
            ->check(graph_path_validator());
      },
      run_convert);
}

}  // namespace routegraph::cli
