// routegraph move-node GRAPH ID --x X --y Y (-o OUT | --in-place)
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct MoveNodeOptions {
  OutputTarget target;
  std::string id;
  double x = 0.0, y = 0.0;  // metres, local frame
};

int run_move_node(const MoveNodeOptions& options, const Context& context) {
  model::Graph graph = load_graph(options.target.graph);
  model::move_node(graph, options.id, {options.x, options.y});
  return save_edited(graph, options.target, context,
                     "moved node " + options.id + " to " + format_fixed(options.x, 3) + "," + format_fixed(options.y, 3));
}

}  // namespace

Registration register_move_node(CLI::App& app, const Context& context) {
  return register_command<MoveNodeOptions>(
      app, context, "move-node", "Move a node; corridor geometries ending there follow",
      [](CLI::App& sub, MoveNodeOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("ID", o.id, "node id")->required();
        sub.add_option("--x", o.x, "new x in metres (east)")->required()->check(finite_number());
        sub.add_option("--y", o.y, "new y in metres (north)")->required()->check(finite_number());
      },
      run_move_node);
}

}  // namespace routegraph::cli
