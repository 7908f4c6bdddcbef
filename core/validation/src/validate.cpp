#include "routegraph/validation/validate.hpp"

#include <exception>
#include <utility>

namespace routegraph::validation {

CheckContext::CheckContext(const model::Graph& graph_, const model::Topology& topology_, const Options& options_,
                           std::vector<Issue>& sink)
    : graph(graph_), topology(topology_), options(options_), sink_(sink) {}

void CheckContext::report(Severity severity, std::string element_id, std::string message) const {
  sink_.push_back(Issue{severity, check_id_, std::move(element_id), std::move(message), {}});
}

void CheckContext::report_group(Severity severity, std::vector<std::string> members, std::string message) const {
  std::string first = members.empty() ? std::string() : members.front();
  if (!options.group_members) members.clear();
  sink_.push_back(Issue{severity, check_id_, std::move(first), std::move(message), std::move(members)});
}

const AmbiguityResult& CheckContext::ambiguity() const {
  if (!ambiguity_) ambiguity_ = analyse_ambiguity(topology, options.ambiguity);
  return *ambiguity_;
}

const std::vector<CheckContext::CorridorNodes>& CheckContext::corridor_nodes() const {
  if (!corridor_nodes_) {
    std::vector<CorridorNodes> nodes;
    nodes.reserve(graph.corridors.size());
    for (const model::Corridor& corridor : graph.corridors)
      nodes.push_back({topology.find_node(corridor.from), topology.find_node(corridor.to)});
    corridor_nodes_ = std::move(nodes);
  }
  return *corridor_nodes_;
}

Report validate(const model::Graph& graph, const Registry& registry, const std::string& selection,
                const Options& options) {
  const std::vector<const Check*> selected = registry.select(selection);
  const model::Topology topology(graph);
  Report report;
  CheckContext context(graph, topology, options, report.issues);
  for (const Check* check : selected) {
    context.set_check_id(check->id);
    report.checks_run.push_back(check->id);
    // A failing check must not hide the results of the others: report it and go on.
    auto failed = [&](const std::string& what) {
      report.issues.push_back({Severity::error, "internal.check_failed", "",
                               "check '" + check->id + "' failed: " + what, {}});
    };
    try {
      check->run(context);
    } catch (const std::exception& e) {
      failed(e.what());
    } catch (...) {
      failed("unknown exception");
    }
  }
  report.ambiguity = std::move(context.computed_ambiguity());
  for (const Issue& issue : report.issues) {
    switch (issue.severity) {
      case Severity::error: ++report.errors; break;
      case Severity::warning: ++report.warnings; break;
      case Severity::info: ++report.infos; break;
    }
  }
  return report;
}

Report validate(const model::Graph& graph, const std::string& selection, const Options& options) {
  static const Registry builtin = builtin_registry();
  return validate(graph, builtin, selection, options);
}

}  // namespace routegraph::validation
