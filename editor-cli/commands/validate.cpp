// routegraph validate GRAPH [--json] [--checks PATTERNS] [--max-per-check N] | validate --list
#include <iostream>
#include <map>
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
  std::size_t max_per_check = 0;  // text output: issues shown per check, 0 = all
};

// The first `limit` issues of every check (all if limit is 0), and how many of each were left out.
std::vector<validation::Issue> first_per_check(const std::vector<validation::Issue>& issues, std::size_t limit,
                                               std::map<std::string, std::size_t>& left_out) {
  std::map<std::string, std::size_t> shown;
  std::vector<validation::Issue> kept;
  for (const auto& issue : issues) {
    if (shown[issue.check_id]++ < limit) kept.push_back(issue);
    else ++left_out[issue.check_id];
  }
  return kept;
}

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

// The ambiguity summary is extra information: reuse the checks' analysis; compute it only if
// --checks left the ambiguity checks out. If it fails on a defective graph, the issues still
// are the answer.
std::optional<validation::AmbiguityResult> ambiguity_of(const model::Graph& graph, const validation::Report& report) {
  if (report.ambiguity) return report.ambiguity;
  try {
    return validation::analyse_ambiguity(model::Topology(graph), validation::Options{}.ambiguity);
  } catch (const std::exception&) {
    return std::nullopt;
  }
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
  validation::Options check_options;
  check_options.group_members = options.json;  // the text lists no group members: not built
  const validation::Report report = validation::validate(graph, registry, options.checks, check_options);

  if (options.json) {
    print_json(validation_json(graph, report));
  } else {
    std::map<std::string, std::size_t> left_out;
    if (options.max_per_check == 0) print_issues(std::cout, report.issues);
    else print_issues(std::cout, first_per_check(report.issues, options.max_per_check, left_out));
    if (!context.quiet) {
      for (const auto& [check, count] : left_out)
        std::cout << "... " << counted(count, "more issue") << " of " << check << " not shown (--max-per-check 0 shows all)\n";
      std::cout << counted(report.errors, "error") << ", " << counted(report.warnings, "warning") << ", "
                << counted(report.infos, "info") << " (" << counted(report.checks_run.size(), "check")
                << " run)\n";
      if (const auto ambiguity = ambiguity_of(graph, report)) std::cout << ambiguity_line(*ambiguity) << '\n';
    }
  }
  return report.has_errors() ? kExitFailure : kExitOk;
}

}  // namespace

Json validation_json(const model::Graph& graph, const validation::Report& report) {
  Json issues = Json::array();
  for (const auto& issue : report.issues) issues.push_back(issue_json(issue));
  const auto ambiguity = ambiguity_of(graph, report);
  return Json{{"issues", issues},
              {"errors", report.errors},
              {"warnings", report.warnings},
              {"infos", report.infos},
              {"checks_run", report.checks_run},
              {"ambiguity", ambiguity ? ambiguity_json(*ambiguity, validation::Options{}.ambiguity) : Json()}};
}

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
        sub.add_option("--max-per-check", o.max_per_check,
                       "text output: show at most N issues of each check, then how many more (0 = all, the default; "
                       "--json always lists all)");
      },
      run_validate);
}

}  // namespace routegraph::cli
