// routegraph split GRAPH CORRIDOR --at METRES --node NEWID [--second-id ID] (-o OUT | --in-place)
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct SplitOptions {
  OutputTarget target;
  std::string corridor, node;
  double at = 0.0;  // metres from the corridor's `from` end
  std::optional<std::string> second_id;
};

int run_split(const SplitOptions& options, const Context& context) {
  model::Graph graph = load_graph(options.target.graph);
  const std::string second =
      model::split_corridor(graph, options.corridor, options.at, options.node, options.second_id);
  return save_edited(graph, options.target, context,
                     "split " + options.corridor + " at " + format_fixed(options.at, 3) + " m into " +
                         options.corridor + " and " + second + " at new node " + options.node);
}

}  // namespace

Registration register_split(CLI::App& app, const Context& context) {
  return register_command<SplitOptions>(
      app, context, "split", "Split a corridor in two at a distance along it, inserting a node",
      [](CLI::App& sub, SplitOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("CORRIDOR", o.corridor, "corridor id")->required();
        sub.add_option("--at", o.at, "metres from the corridor's FROM end (0 < at < length)")
            ->required()
            ->check(positive_metres());
        sub.add_option("--node", o.node, "id of the new node")->required();
        sub.add_option("--second-id", o.second_id, "id of the second half (default CORRIDOR-2)");
      },
      run_split);
}

}  // namespace routegraph::cli
