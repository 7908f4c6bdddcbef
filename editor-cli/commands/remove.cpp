// routegraph remove GRAPH ID (-o OUT | --in-place): a node (with its corridors) or a corridor.
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct RemoveOptions {
  OutputTarget target;
  std::string id;
};

int run_remove(const RemoveOptions& options, const Context& context) {
  model::Graph graph = load_graph(options.target.graph);
  const bool is_node = graph.find_node(options.id) != nullptr;
  const std::size_t corridors = model::remove_element(graph, options.id);
  const std::string summary = is_node ? "removed node " + options.id + " and " + counted(corridors, "corridor")
                                      : "removed corridor " + options.id;
  return save_edited(graph, options.target, context, summary);
}

}  // namespace

Registration register_remove(CLI::App& app, const Context& context) {
  return register_command<RemoveOptions>(
      app, context, "remove", "Remove a node (and every corridor touching it) or a corridor",
      [](CLI::App& sub, RemoveOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("ID", o.id, "node or corridor id (nodes are looked up first)")->required();
      },
      run_remove);
}

}  // namespace routegraph::cli
