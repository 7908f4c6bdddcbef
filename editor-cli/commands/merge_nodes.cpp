// routegraph merge-nodes GRAPH KEEP REMOVE (-o OUT | --in-place)
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct MergeNodesOptions {
  OutputTarget target;
  std::string keep, remove;
};

int run_merge_nodes(const MergeNodesOptions& options, const Context& context) {
  model::Graph graph = load_graph(options.target.graph);
  const std::size_t dropped = model::merge_nodes(graph, options.keep, options.remove);
  return save_edited(graph, options.target, context,
                     "merged node " + options.remove + " into " + options.keep + " (dropped " +
                         counted(dropped, "corridor") + " that became loops)");
}

}  // namespace

Registration register_merge_nodes(CLI::App& app, const Context& context) {
  return register_command<MergeNodesOptions>(
      app, context, "merge-nodes", "Merge node REMOVE into node KEEP, re-attaching its corridors",
      [](CLI::App& sub, MergeNodesOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("KEEP", o.keep, "node that stays")->required();
        sub.add_option("REMOVE", o.remove, "node that goes; its corridors move to KEEP")->required();
      },
      run_merge_nodes);
}

}  // namespace routegraph::cli
