// routegraph add-node GRAPH --id ID --x X --y Y [--name NAME] [--level LEVEL] (-o OUT | --in-place)
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct AddNodeOptions {
  OutputTarget target;
  std::string id;
  double x = 0.0, y = 0.0;  // metres, local frame
  std::optional<std::string> name, level;
};

int run_add_node(const AddNodeOptions& options, const Context& context) {
  model::Graph graph = load_graph(options.target.graph);
  model::add_node(graph, {options.id, options.name, {options.x, options.y}, options.level});
  return save_edited(graph, options.target, context, "added node " + options.id);
}

}  // namespace

Registration register_add_node(CLI::App& app, const Context& context) {
  return register_command<AddNodeOptions>(
      app, context, "add-node", "Add a node at local coordinates (metres, x east, y north)",
      [](CLI::App& sub, AddNodeOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("--id", o.id, "id of the new node (unique among nodes)")->required();
        sub.add_option("--x", o.x, "x in metres (east)")->required()->check(finite_number());
        sub.add_option("--y", o.y, "y in metres (north)")->required()->check(finite_number());
        sub.add_option("--name", o.name, "human label");
        sub.add_option("--level", o.level, "building level, free text (\"0\", \"UG1\")");
      },
      run_add_node);
}

}  // namespace routegraph::cli
