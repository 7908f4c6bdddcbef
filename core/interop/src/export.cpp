// lint() and export_graph(): one entry per target.
#include "common.hpp"

namespace routegraph::interop {

std::vector<LintIssue> lint(const model::Graph& graph, Target target, const ExportOptions& options) {
  switch (target) {
    case Target::nav2: return detail::lint_nav2(graph, options.nav2);
    case Target::rmf:
    case Target::rmf_building: return detail::lint_rmf(graph, options.rmf);
    case Target::graphml: return detail::lint_graphml(graph, options.graphml);
    case Target::node_link: {
      std::vector<LintIssue> issues;
      detail::lint_common(graph, issues);
      return issues;
    }
    case Target::lif: return detail::lint_lif(graph, options.lif);
  }
  return {};
}

std::string export_graph(const model::Graph& graph, Target target, const ExportOptions& options) {
  detail::throw_if_issues(target, lint(graph, target, options));
  switch (target) {
    case Target::nav2: return detail::write_nav2(graph, options.nav2);
    case Target::rmf: return detail::write_rmf_nav_graph(graph, options.rmf);
    case Target::rmf_building: return detail::write_rmf_building(graph, options.rmf);
    case Target::graphml: return detail::write_graphml(graph, options.graphml);
    case Target::node_link: return detail::write_node_link(graph);
    case Target::lif: return detail::write_lif(graph, options.lif);
  }
  throw ContractError("unknown export target");
}

std::vector<std::string> export_notes(const model::Graph& graph, Target target) {
  if (target == Target::rmf || target == Target::rmf_building) return detail::rmf_losses(graph);
  return {};
}

}  // namespace routegraph::interop
