// The registry and THE list of built-in checks: every check is registered here, explicitly.
#include <algorithm>

#include "checks/checks.hpp"
#include "routegraph/error.hpp"
#include "routegraph/text.hpp"

namespace routegraph::validation {
namespace {

// Glob match with '*' (any run of characters, dots included); everything else is literal.
bool glob_match(std::string_view pattern, std::string_view text) {
  std::size_t p = 0, t = 0, star = std::string_view::npos, resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

using text::trim;

}  // namespace

void Registry::add(Check check) {
  if (check.id.empty()) throw ContractError("validation check without an id");
  if (!check.run) throw ContractError("validation check '" + check.id + "' has no function");
  for (const Check& existing : checks_)
    if (existing.id == check.id) throw ContractError("validation check '" + check.id + "' registered twice");
  checks_.push_back(std::move(check));
}

std::vector<const Check*> Registry::select(const std::string& patterns) const {
  std::vector<std::string_view> include, exclude;
  const std::string_view text = patterns;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view token = trim(text.substr(start, comma - start));
    start = comma + 1;
    if (token.empty()) continue;  // "a,,b" and a trailing comma are harmless
    if (token.front() != '-') {
      include.push_back(token);
      continue;
    }
    const std::string_view pattern = trim(token.substr(1));
    if (pattern.empty()) throw ContractError("check selection '" + patterns + "': '-' without a pattern");
    exclude.push_back(pattern);
  }
  auto matches_any = [](const std::vector<std::string_view>& list, const std::string& id) {
    return std::any_of(list.begin(), list.end(), [&](std::string_view p) { return glob_match(p, id); });
  };
  for (const auto* list : {&include, &exclude})
    for (std::string_view pattern : *list)
      if (std::none_of(checks_.begin(), checks_.end(), [&](const Check& c) { return glob_match(pattern, c.id); }))
        throw ContractError("check selection: pattern '" + std::string(pattern) +
                            "' matches no check (list them with `routegraph validate --list`)");
  std::vector<const Check*> selected;
  for (const Check& check : checks_)
    if ((include.empty() || matches_any(include, check.id)) && !matches_any(exclude, check.id))
      selected.push_back(&check);
  return selected;
}

Registry builtin_registry() {
  using namespace checks;
  using enum Severity;
  Registry registry;
  // References and ids first: later checks skip what these report.
  registry.add({"reference.dangling_node", error, "corridor from/to names no node", dangling_node});
  registry.add({"id.duplicate_node", error, "two nodes share an id", duplicate_node_id});
  registry.add({"id.duplicate_corridor", error, "two corridors share an id", duplicate_corridor_id});
  registry.add({"id.empty", error, "node or corridor without an id", empty_id});
  // Nodes.
  registry.add({"node.coordinate_invalid", error, "node position not finite or out of range", coordinate_invalid});
  registry.add({"node.coincident", warning, "distinct nodes (almost) at the same place", coincident_nodes});
  // Corridors.
  registry.add({"corridor.length_invalid", error, "zero, negative or NaN length (measured or geometric)", length_invalid});
  registry.add({"corridor.length_implausible", warning, "length outside the plausible range", length_implausible});
  registry.add({"corridor.width_invalid", error, "width zero, negative or NaN", width_invalid});
  registry.add({"corridor.width_implausible", warning, "width outside the plausible range", width_implausible});
  registry.add({"corridor.geometry_endpoint_mismatch", error, "geometry does not start/end at its nodes",
                geometry_endpoint_mismatch});
  registry.add({"corridor.length_mismatch", warning, "measured length far from the geometric length", length_mismatch});
  registry.add({"corridor.self_loop", warning, "corridor from a node to itself", self_loop});
  registry.add({"corridor.duplicate_parallel", warning, "two corridors join the same nodes with nearly equal length",
                duplicate_parallel});
  // Connectivity.
  registry.add({"topology.unreachable_node", warning, "node outside the largest connected component", unreachable_node});
  registry.add({"topology.not_strongly_connected", warning, "parts that cannot be driven both ways (one-way, dead ends)",
                not_strongly_connected});
  // Levels and vertical links.
  registry.add({"levels.vertical_same_level", error, "a vertical link (lift, stairs, ...) between nodes of one level, or a node without a level",
                vertical_same_level});
  registry.add({"levels.lift_misaligned", warning, "a lift's nodes more than 0.1 m apart in the plan across levels", lift_misaligned});
  registry.add({"levels.unreachable_level", warning, "a level no corridor joins to the others, or without nodes", unreachable_level});
  registry.add({"levels.undeclared_level", warning, "nodes name a level the graph does not declare", undeclared_level});
  // Geo-referencing.
  registry.add({"geo.origin_invalid", error, "origin latitude/longitude out of range or not finite", origin_invalid});
  // Plane geometry (CGAL exact predicates).
  registry.add({"geometry.crossing_without_node", warning, "corridors cross where there is no node", crossing_without_node});
  // Localizability (RouteLoc signatures).
  registry.add({"ambiguity.indistinguishable", warning, "junction not unique after max_corners corners",
                ambiguity_indistinguishable});
  registry.add({"ambiguity.summary", info, "how many junctions are unique after 1, 2, 3 corners", ambiguity_summary});
  return registry;
}

}  // namespace routegraph::validation
