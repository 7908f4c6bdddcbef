// Checks of ids and references: everything else relies on them.
#include <tuple>

#include "checks.hpp"

namespace routegraph::validation::checks {
namespace {

// One error per id used more than once (at its first use), naming how often it is used.
template <typename Item>
void report_duplicates(const CheckContext& context, const std::vector<Item>& items, const char* what) {
  std::vector<std::string_view> ids;
  ids.reserve(items.size());
  for (const Item& item : items) ids.push_back(item.id);
  const std::vector<std::size_t> first = first_occurrences(ids);
  std::vector<std::size_t> uses(items.size(), 0);
  for (std::size_t i = 0; i < items.size(); ++i) ++uses[first[i]];
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    if (item.id.empty()) continue;  // id.empty reports these
    if (first[i] != i || uses[i] < 2) continue;  // reported at its first use, once
    context.report(Severity::error, item.id,
                   std::string(what) + " id '" + item.id + "' is used " + std::to_string(uses[i]) + " times");
  }
}

}  // namespace

void dangling_node(const CheckContext& context) {
  for (const model::Corridor& corridor : context.graph.corridors) {
    const auto& nodes = nodes_of(context, corridor);
    for (const auto& [end, node, index] : {std::tuple{"from", &corridor.from, nodes.from}, std::tuple{"to", &corridor.to, nodes.to}}) {
      if (index) continue;
      context.report(Severity::error, corridor.id,
                     "corridor '" + corridor.id + "': " + end + " node '" + *node + "' does not exist");
    }
  }
}

void duplicate_node_id(const CheckContext& context) { report_duplicates(context, context.graph.nodes, "node"); }

void duplicate_corridor_id(const CheckContext& context) {
  report_duplicates(context, context.graph.corridors, "corridor");
}

void empty_id(const CheckContext& context) {
  const auto& nodes = context.graph.nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id.empty())
      context.report(Severity::error, "",
                     "node #" + std::to_string(i + 1) + " at " + format_point(nodes[i].position) + " has an empty id");
  const auto& corridors = context.graph.corridors;
  for (std::size_t i = 0; i < corridors.size(); ++i)
    if (corridors[i].id.empty())
      context.report(Severity::error, "",
                     "corridor #" + std::to_string(i + 1) + " (from '" + corridors[i].from + "' to '" +
                         corridors[i].to + "') has an empty id");
}

}  // namespace routegraph::validation::checks
