// Checks of levels and vertical links (lifts, stairs, ramps, escalators between floors).
#include <algorithm>
#include <map>
#include <set>

#include "checks.hpp"
#include "routegraph/model/disjoint_sets.hpp"

namespace routegraph::validation::checks {
namespace {

// The level of a corridor end's node; nullptr if there is no such node.
const std::optional<std::string>* level_of(const CheckContext& context, const std::optional<model::NodeIndex>& node) {
  return node ? &context.graph.nodes[*node].level : nullptr;
}

}  // namespace

void vertical_same_level(const CheckContext& context) {
  for (const model::Corridor& corridor : context.graph.corridors) {
    if (!corridor.vertical) continue;
    const auto* a = level_of(context, nodes_of(context, corridor).from);
    const auto* b = level_of(context, nodes_of(context, corridor).to);
    if (!a || !b) continue;  // reference.dangling_node
    const std::string kind = model::to_string(corridor.vertical->kind);
    if (!*a || !*b) {
      context.report(Severity::warning, corridor.id,
                     kind + " joins node '" + (*a ? corridor.to : corridor.from) + "' that has no level");
    } else if (**a == **b) {
      context.report(Severity::error, corridor.id,
                     kind + " joins two nodes of the same level '" + **a + "' ('" + corridor.from + "', '" + corridor.to +
                         "'): a vertical link goes between levels");
    }
  }
}

void lift_misaligned(const CheckContext& context) {
  const double tolerance = context.options.lift_alignment_m;
  // The nodes of each lift shaft (links without a shaft id: each on its own).
  std::map<std::string, std::vector<const model::Node*>> shafts;
  std::vector<std::string> order;
  for (const model::Corridor& corridor : context.graph.corridors) {
    if (!corridor.vertical || corridor.vertical->kind != model::VerticalKind::lift) continue;
    const std::string key = corridor.vertical->shaft.empty() ? "corridor " + corridor.id : "lift " + corridor.vertical->shaft;
    auto [it, fresh] = shafts.try_emplace(key);
    if (fresh) order.push_back(key);
    const auto& ends = nodes_of(context, corridor);
    for (const auto& end : {ends.from, ends.to})
      if (const model::Node* n = end ? &context.graph.nodes[*end] : nullptr;
          n && std::find(it->second.begin(), it->second.end(), n) == it->second.end())
        it->second.push_back(n);
  }
  for (const std::string& key : order) {
    const auto& members = shafts[key];
    double worst = 0.0;
    std::pair<const model::Node*, const model::Node*> pair{nullptr, nullptr};
    for (std::size_t i = 0; i < members.size(); ++i)
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        const double apart = (members[i]->position - members[j]->position).norm();
        if (apart > worst) worst = apart, pair = {members[i], members[j]};
      }
    if (!(worst > tolerance)) continue;
    std::vector<std::string> ids;
    for (const model::Node* n : members) ids.push_back(n->id);
    context.report_group(Severity::warning, ids,
                         key + ": its nodes are up to " + format_number(worst) + " m apart in the plan ('" + pair.first->id +
                             "' and '" + pair.second->id + "'), more than " + format_number(tolerance) +
                             " m: a lift's landings lie on top of each other");
  }
}

void unreachable_level(const CheckContext& context) {
  const model::Graph& graph = context.graph;
  // Levels in order: declared ones, then those only nodes name.
  std::vector<std::string> levels;
  for (const model::Level& level : graph.levels)
    if (std::find(levels.begin(), levels.end(), level.id) == levels.end()) levels.push_back(level.id);
  std::set<std::string> used;
  for (const model::Node& node : graph.nodes)
    if (node.level) {
      used.insert(*node.level);
      if (std::find(levels.begin(), levels.end(), *node.level) == levels.end()) levels.push_back(*node.level);
    }
  if (levels.size() < 2) return;
  for (const std::string& level : levels)
    if (!used.count(level)) context.report(Severity::warning, level, "level '" + level + "' is declared but no node is on it");
  // Levels joined by corridors between their nodes (vertical links or not); every used level
  // must be reachable from the first used one.
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < levels.size(); ++i) index.emplace(levels[i], i);
  model::DisjointSets joined(levels.size());
  for (const model::Corridor& corridor : graph.corridors) {
    const auto* a = level_of(context, nodes_of(context, corridor).from);
    const auto* b = level_of(context, nodes_of(context, corridor).to);
    if (a && b && *a && *b) joined.unite(index.at(**a), index.at(**b));
  }
  const auto first = std::find_if(levels.begin(), levels.end(), [&](const std::string& l) { return used.count(l) > 0; });
  if (first == levels.end()) return;  // no node on any level
  for (const std::string& level : levels)
    if (used.count(level) && joined.find(index.at(level)) != joined.find(index.at(*first)))
      context.report(Severity::warning, level,
                     "level '" + level + "' cannot be reached from level '" + *first +
                         "': no lift, stairs or other corridor joins it to the rest");
}

void undeclared_level(const CheckContext& context) {
  const model::Graph& graph = context.graph;
  if (graph.levels.empty()) return;  // levels as free text, none declared: nothing to compare
  std::map<std::string, std::vector<std::string>> nodes_of;
  std::vector<std::string> order;
  for (const model::Node& node : graph.nodes)
    if (node.level && !graph.find_level(*node.level)) {
      auto [it, fresh] = nodes_of.try_emplace(*node.level);
      if (fresh) order.push_back(*node.level);
      it->second.push_back(node.id);
    }
  for (const std::string& level : order) {
    const auto& ids = nodes_of[level];
    context.report_group(Severity::warning, ids,
                         "level '" + level + "' is not declared in the graph's levels (" + std::to_string(ids.size()) +
                             " node(s): " + format_id_list({ids.begin(), ids.begin() + std::min<std::size_t>(ids.size(), 3)}, ids.size()) +
                             ")");
  }
}

}  // namespace routegraph::validation::checks
