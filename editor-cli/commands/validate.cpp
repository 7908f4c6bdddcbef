// routegraph validate GRAPH [--json] [--checks PATTERNS] | validate --list
#include <iostream>
#include <optional>

#include "commands/commands.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/ambiguity.hpp"
#include "routegraph/validation/validate.hpp"

namespace routegraph::cli {
namespace {

struct ValidateOptions {
  std::string graph;
  bool json = false;
  bool list = false;
  std::string checks;  // comma-separated id patterns, empty = all
};

int list_checks(const validation::Registry& registry, bool json) {
  if (json) {
    Json list = Json::array();
    for (const auto& check : registry.checks())
      list.push_back({{"check", check.id},
                      {"severity", std::string(validation::to_string(check.severity))},
                      {"description", check.description}});
    print_json(Json{{"checks", list}});
    return kExitOk;
  }
  std::size_t width = 0;
  for (const auto& check : registry.checks()) width = std::max(width, check.id.size());
  for (const auto& check : registry.checks()) {
    std::string id = check.id, severity(validation::to_string(check.severity));
    id.resize(width + 2, ' ');
    severity.resize(9, ' ');
    std::cout << id << severity << check.description << '\n';
  }
  return kExitOk;
}

Json ambiguity_json(const validation::AmbiguityResult& result, const validation::AmbiguityOptions& options) {
  return Json{{"junctions", result.junctions},
              {"max_corners", options.max_corners},
              {"angle_tolerance_deg", options.angle_tolerance_deg},
              {"length_tolerance_ratio", options.length_tolerance_ratio},
              {"unique_after", result.unique_after}};
}

std::string ambiguity_line(const validation::AmbiguityResult& result) {
  std::string line = "ambiguity: " + counted(result.junctions, "junction");
  for (std::size_t k = 0; k < result.unique_after.size(); ++k)
    line += (k == 0 ? "; unique: " : ", ") + std::to_string(result.unique_after[k]) + " after " +
            counted(k + 1, "corner");
  return line;
}

int run_validate(const ValidateOptions& options, const Context& context) {
  const validation::Registry registry = validation::builtin_registry();
  if (options.list) return list_checks(registry, options.json);
  if (options.graph.empty()) throw UsageError("validate: GRAPH is required (unless --list)");
  try {
    registry.select(options.checks);  // a pattern that matches nothing is a usage error
  } catch (const ContractError& e) {
    throw UsageError(std::string("--checks: ") + e.what());
  }

  const model::Graph graph = load_graph(options.graph);
  const validation::Options validation_options;
  const validation::Report report = validation::validate(graph, registry, options.checks, validation_options);
  // The ambiguity summary is extra information: reuse the checks' analysis; compute it only if
  // --checks left the ambiguity checks out. If it fails on a defective graph, the issues above
  // still are the answer.
  std::optional<validation::AmbiguityResult> ambiguity = report.ambiguity;
  if (!ambiguity) {
    try {
      ambiguity = validation::analyse_ambiguity(model::Topology(graph), validation_options.ambiguity);
    } catch (const std::exception&) {
    }
  }

  if (options.json) {
    Json issues = Json::array();
    for (const auto& issue : report.issues) issues.push_back(issue_json(issue));
    print_json(Json{{"issues", issues},
                    {"errors", report.errors},
                    {"warnings", report.warnings},
                    {"infos", report.infos},
                    {"checks_run", report.checks_run},
                    {"ambiguity", ambiguity ? ambiguity_json(*ambiguity, validation_options.ambiguity) : Json()}});
  } else {
    print_issues(std::cout, report.issues);
    if (!context.quiet) {
      std::cout << counted(report.errors, "error") << ", " << counted(report.warnings, "warning") << ", "
                << counted(report.infos, "info") << " (" << counted(report.checks_run.size(), "check")
                << " run)\n";
      if (ambiguity) std::cout << ambiguity_line(*ambiguity) << '\n';
    }
  }
  return report.has_errors() ? kExitFailure : kExitOk;
}

}  // namespace

Registration register_validate(CLI::App& app, const Context& context) {
  return register_command<ValidateOptions>(
      app, context, "validate", "Check a graph and list its issues; exit 1 if any is an error",
      [](CLI::App& sub, ValidateOptions& o) {
        sub.add_option("GRAPH", o.graph, "route graph file (.rgx/.xml, .geojson/.json)")
            ->check(graph_path_validator());
        sub.add_flag("--json", o.json, "print a JSON object instead of text");
        sub.add_option("--checks", o.checks,
                       "comma-separated check id patterns: '*' wildcards, '-' prefix excludes "
                       "(e.g. 'topology.*,-topology.not_strongly_connected')");
        sub.add_flag("--list", o.list, "list the registered checks and exit");
      },
      run_validate);
}

}  // namespace routegraph::cli
