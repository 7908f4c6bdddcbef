// routegraph set GRAPH ID PROPERTY VALUE   (a node's or corridor's property)
// routegraph set GRAPH PROPERTY VALUE      (a graph property: name, origin)
// An empty VALUE ("") clears an optional property.
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct SetOptions {
  OutputTarget target;
  std::vector<std::string> words;  // [ID] PROPERTY VALUE
};

int run_set(const SetOptions& options, const Context& context) {
  const auto& w = options.words;
  model::Graph graph = load_graph(options.target.graph);
  std::string summary;
  try {  // the model's edit, shared with `routegraph edit`'s API
    summary = w.size() == 2 ? model::set_graph_property(graph, w[0], w[1])
                            : model::set_element_property(graph, w[0], w[1], w[2]);
  } catch (const model::ValueError& e) {
    throw UsageError(e.what());
  }
  return save_edited(graph, options.target, context, summary);
}

}  // namespace

Registration register_set(CLI::App& app, const Context& context) {
  return register_command<SetOptions>(
      app, context, "set",
      "Set a property of a node, a corridor or the graph",
      [](CLI::App& sub, SetOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("WORDS", o.words, "ID PROPERTY VALUE, or PROPERTY VALUE for the graph")
            ->required()
            ->expected(2, 3)
            ->type_name("[ID] PROPERTY VALUE");
        sub.footer(
            "Element properties: set GRAPH ID PROPERTY VALUE\n"
            "  node:     name TEXT, level TEXT\n"
            "  corridor: name TEXT, width METRES, length METRES (measured), oneway true|false\n"
            "Graph properties: set GRAPH PROPERTY VALUE\n"
            "  name TEXT, origin LAT,LON[,ALT] (degrees WGS84, metres)\n"
            "An empty VALUE (\"\") clears an optional property (name, level, width, length, origin).");
      },
      run_set);
}

}  // namespace routegraph::cli
