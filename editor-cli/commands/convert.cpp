// routegraph convert IN -o OUT: native XML <-> GeoJSON, chosen by the extensions.
#include <cmath>
#include <optional>

#include "commands/commands.hpp"
#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"

namespace routegraph::cli {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
};

// The first number of the graph that is not finite, as (element, what), if any: the native
// reader accepts nan and inf (validate reports them), but convert does not pass them on.
std::optional<std::pair<std::string, std::string>> first_non_finite(const model::Graph& graph) {
  auto bad = [](double v) { return !std::isfinite(v); };
  if (graph.origin && (bad(graph.origin->lat) || bad(graph.origin->lon) || bad(graph.origin->alt)))
    return std::pair<std::string, std::string>{"origin", "latitude, longitude or altitude"};
  for (const auto& level : graph.levels)
    if (level.elevation && bad(*level.elevation)) return std::pair<std::string, std::string>{"level '" + level.id + "'", "elevation"};
  for (const auto& node : graph.nodes)
    if (bad(node.position.x()) || bad(node.position.y())) return std::pair<std::string, std::string>{"node '" + node.id + "'", "position"};
  for (const auto& c : graph.corridors) {
    const std::string element = "corridor '" + c.id + "'";
    if (c.width && bad(*c.width)) return std::pair<std::string, std::string>{element, "width"};
    if (c.measured_length && bad(*c.measured_length)) return std::pair<std::string, std::string>{element, "length"};
    for (const auto& p : c.geometry)
      if (bad(p.x()) || bad(p.y())) return std::pair<std::string, std::string>{element, "geometry point"};
  }
  return std::nullopt;
}

int run_convert(const ConvertOptions& options, const Context& context) {
  const model::Graph graph = load_graph(options.input);
  if (const auto problem = first_non_finite(graph))
    throw InputError(options.input, std::nullopt, problem->first,
                     problem->second + " is not a finite number (nan or inf); convert writes finite numbers only");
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
