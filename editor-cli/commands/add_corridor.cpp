// routegraph add-corridor GRAPH --from A --to B [--id ID] [--width W] [--length L] [--oneway]
//   [--name NAME] [--via X,Y ...] (-o OUT | --in-place)
#include "commands/commands.hpp"
#include "routegraph/model/edit.hpp"

namespace routegraph::cli {
namespace {

struct AddCorridorOptions {
  OutputTarget target;
  std::string id, from, to;
  std::optional<double> width, length;  // metres
  bool oneway = false;
  std::optional<std::string> name;
  std::vector<std::string> via;  // "X,Y" inner vertices, in order
};

int run_add_corridor(const AddCorridorOptions& options, const Context& context) {
  std::vector<model::Vec2> inner;  // parsed first: a bad point is a usage error whatever the graph
  for (const std::string& point : options.via) inner.push_back(parse_xy(point, "--via"));
  model::Graph graph = load_graph(options.target.graph);
  model::Corridor corridor;
  corridor.id = options.id;
  corridor.from = options.from;
  corridor.to = options.to;
  corridor.width = options.width;
  corridor.measured_length = options.length;
  corridor.oneway = options.oneway;
  corridor.name = options.name;
  const std::string id = model::add_corridor(graph, std::move(corridor), inner);
  return save_edited(graph, options.target, context, "added corridor " + id);
}

}  // namespace

Registration register_add_corridor(CLI::App& app, const Context& context) {
  return register_command<AddCorridorOptions>(
      app, context, "add-corridor", "Add a corridor between two existing nodes",
      [](CLI::App& sub, AddCorridorOptions& o) {
        add_edit_arguments(sub, o.target);
        sub.add_option("--from", o.from, "node where the corridor starts")->required();
        sub.add_option("--to", o.to, "node where it ends")->required();
        sub.add_option("--id", o.id, "corridor id (default FROM-TO, made unique)");
        sub.add_option("--width", o.width, "free width, metres")->check(positive_metres());
        sub.add_option("--length", o.length, "measured length, metres (overrides the geometry)")
            ->check(positive_metres());
        sub.add_flag("--oneway", o.oneway, "may only be driven from FROM to TO");
        sub.add_option("--name", o.name, "human label");
        sub.add_option("--via", o.via, "inner vertex X,Y in metres (repeat, in order)")->allow_extra_args(false);
      },
      run_add_corridor);
}

}  // namespace routegraph::cli
