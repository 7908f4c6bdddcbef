// routegraph set GRAPH ID PROPERTY VALUE   (a node's or corridor's property)
// routegraph set GRAPH PROPERTY VALUE      (a graph property: name, origin)
// An empty VALUE ("") clears an optional property.
#include "commands/commands.hpp"
#include "routegraph/geo/local_frame.hpp"

namespace routegraph::cli {
namespace {

struct SetOptions {
  OutputTarget target;
  std::vector<std::string> words;  // [ID] PROPERTY VALUE
};

std::optional<std::string> text_or_none(const std::string& value) {
  return value.empty() ? std::nullopt : std::optional<std::string>(value);
}

std::optional<double> metres_or_none(const std::string& value, const std::string& what) {
  return value.empty() ? std::nullopt : std::optional<double>(parse_positive(value, what));
}

// "LAT,LON[,ALT]" in degrees and metres; "" removes the origin.
std::optional<model::GeoOrigin> parse_origin(const std::string& value) {
  if (value.empty()) return std::nullopt;
  const std::vector<double> v = parse_latlon(value, "origin", "LAT,LON[,ALT]", 1);
  return model::GeoOrigin{v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

std::string set_graph_property(model::Graph& graph, const std::string& property, const std::string& value) {
  if (property == "name") {
    graph.name = value;
  } else if (property == "origin") {
    graph.origin = parse_origin(value);
    graph.georeferenced = graph.origin.has_value();
  } else {
    throw UsageError("set: unknown graph property '" + property +
                     "' (graph: name, origin; element: set GRAPH ID PROPERTY VALUE)");
  }
  return "set graph " + property;
}

// Node properties: name, level. Corridor properties: name, width, length, oneway.
// Nodes are looked up first, as everywhere, but only for node properties.
std::string set_element_property(model::Graph& graph, const std::string& id, const std::string& property,
                                 const std::string& value) {
  const bool node_property = property == "name" || property == "level";
  const bool corridor_property = property == "name" || property == "width" || property == "length" ||
                                 property == "oneway";
  if (!node_property && !corridor_property)
    throw UsageError("set: unknown property '" + property + "' (node: name, level; corridor: name, width, "
                     "length, oneway)");
  model::Node* node = node_property ? graph.find_node(id) : nullptr;
  model::Corridor* corridor = node ? nullptr : graph.find_corridor(id);
  if (node) {
    (property == "name" ? node->name : node->level) = text_or_none(value);
    return "set " + property + " of node " + id;
  }
  if (!corridor || !corridor_property) {
    const bool other_kind = graph.find_node(id) || graph.find_corridor(id);
    throw ContractError(other_kind ? "'" + id + "' has no property '" + property + "'"
                                   : "no node or corridor '" + id + "'");
  }
  if (property == "name") corridor->name = text_or_none(value);
  else if (property == "width") corridor->width = metres_or_none(value, "width");
  else if (property == "length") corridor->measured_length = metres_or_none(value, "length");
  else corridor->oneway = parse_bool(value, "oneway");
  return "set " + property + " of corridor " + id;
}

int run_set(const SetOptions& options, const Context& context) {
  const auto& w = options.words;
  model::Graph graph = load_graph(options.target.graph);
  const std::string summary =
      w.size() == 2 ? set_graph_property(graph, w[0], w[1]) : set_element_property(graph, w[0], w[1], w[2]);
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
