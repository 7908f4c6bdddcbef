// routegraph rename GRAPH OLD NEW (-o OUT | --in-place)
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct RenameOptions {
  OutputTarget target;
  std::string old_id, new_id;
};

int run_rename(const RenameOptions& options, const Context& context) {
  model::Graph graph = load_graph(options.target.graph);
  model::rename_element(graph, options.old_id, options.new_id);
  return save_edited(graph, options.target, context, "renamed " + options.old_id + " to " + options.new_id);
}

}  // namespace

Registration register_rename(CLI::App& app, const Context& context) {
  return register_command<RenameOptions>(
      app, context, "rename", "Rename a node (corridor references follow) or a corridor",
      [](CLI::App& sub, RenameOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("OLD", o.old_id, "node or corridor id (nodes are looked up first)")->required();
        sub.add_option("NEW", o.new_id, "new id (must be free)")->required();
      },
      run_rename);
}

}  // namespace routegraph::cli
