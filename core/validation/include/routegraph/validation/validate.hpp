#pragma once
// Checks are registered explicitly in a Registry (builtin_registry() lists every built-in
// check in one place) and selected by id patterns. An exception thrown inside a check is
// turned into an error-level Issue with check id "internal.check_failed" at this edge.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/model/graph.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/ambiguity.hpp"
#include "routegraph/validation/issue.hpp"

namespace routegraph::validation {

/// Tolerances of the checks. Lengths in metres, angles in degrees.
struct Options {
  double coincident_node_distance_m = 0.05;  ///< nodes closer than this are "coincident"
  double endpoint_tolerance_m = 0.5;         ///< geometry end vs its node (error beyond)
  double length_mismatch_ratio = 0.10;       ///< measured vs geometric length: warn beyond
  double length_mismatch_min_m = 1.0;        ///< ... and beyond this absolute difference
  double min_plausible_length_m = 0.3;       ///< shorter corridors are implausible (warning)
  double max_plausible_length_m = 5000.0;    ///< longer ones too (warning)
  double min_plausible_width_m = 0.4;        ///< narrower than a wheelchair (warning)
  double max_plausible_width_m = 60.0;       ///< wider than any corridor or square (warning)
  double max_abs_coordinate_m = 1.0e7;       ///< |x|, |y| beyond this: error (out of range)
  AmbiguityOptions ambiguity;                ///< signature tolerances, corners considered
  double parallel_length_ratio = 0.10;       ///< duplicate_parallel: lengths within this ratio
  double lift_alignment_m = 0.1;             ///< levels.lift_misaligned: a shaft's nodes within this in the plan
  /// Fill Issue::members of the issues about groups (every look-alike junction's label: on a
  /// city-sized graph hundreds of thousands of strings). False leaves members empty (element_id
  /// and message are the same): for callers that do not show them, like the text output of
  /// `routegraph validate`.
  bool group_members = true;
};

/// The data a check sees. `report` appends an Issue carrying the running check's id.
class CheckContext {
 public:
  CheckContext(const model::Graph& graph, const model::Topology& topology, const Options& options,
               std::vector<Issue>& sink);
  const model::Graph& graph;
  const model::Topology& topology;
  const Options& options;
  void report(Severity severity, std::string element_id, std::string message) const;
  /// An issue about a group: element_id = the first member (members must not be empty);
  /// Issue::members = `members` if options.group_members, else empty.
  void report_group(Severity severity, std::vector<std::string> members, std::string message) const;
  void set_check_id(std::string id) { check_id_ = std::move(id); }
  /// analyse_ambiguity(topology, options.ambiguity), computed on first use and shared by the
  /// checks of one validate() run. Throws ContractError like analyse_ambiguity.
  const AmbiguityResult& ambiguity() const;
  /// The analysis if a check computed it in this run (moved out by validate() into Report).
  std::optional<AmbiguityResult>& computed_ambiguity() const { return ambiguity_; }
  /// The nodes of a corridor's ends (Topology::find_node of `from` and `to`; nullopt: no such
  /// node).
  struct CorridorNodes {
    std::optional<model::NodeIndex> from, to;
  };
  /// CorridorNodes of every corridor, in Graph::corridors order: looked up once per run, on
  /// first use, and shared by the checks.
  const std::vector<CorridorNodes>& corridor_nodes() const;

 private:
  std::vector<Issue>& sink_;
  std::string check_id_;
  mutable std::optional<AmbiguityResult> ambiguity_;
  mutable std::optional<std::vector<CorridorNodes>> corridor_nodes_;
};

struct Check {
  std::string id;           ///< dotted id: "<topic>.<name>"
  Severity severity;        ///< the level it reports at (documented; a check may use info too)
  std::string description;  ///< one line, shown by `routegraph validate --list`
  std::function<void(const CheckContext&)> run;
};

class Registry {
 public:
  /// Adds a check. Throws ContractError if the id is empty or already registered, or `run` is
  /// empty.
  void add(Check check);
  const std::vector<Check>& checks() const noexcept { return checks_; }
  /// Checks whose ids match the comma-separated patterns: "*" wildcards, "-" prefix excludes
  /// (e.g. "topology.*,-topology.not_strongly_connected"). Empty selection = all. Throws
  /// ContractError if a pattern matches no check (a typo should not silently check nothing).
  std::vector<const Check*> select(const std::string& patterns) const;

 private:
  std::vector<Check> checks_;
};

/// Every built-in check, registered explicitly (see src/registry.cpp for the list).
Registry builtin_registry();

struct Report {
  std::vector<Issue> issues;         ///< in check order, then element order
  std::vector<std::string> checks_run;
  std::size_t errors = 0, warnings = 0, infos = 0;
  /// The junction ambiguity analysis, if a selected check needed it (so callers that also want
  /// the summary need not compute it again); nullopt otherwise or if it failed.
  std::optional<AmbiguityResult> ambiguity;
  bool has_errors() const noexcept { return errors > 0; }
};

/// Runs the selected checks on a graph, in registry order. Throws ContractError for a bad
/// selection (see Registry::select); never throws because of the graph's content.
Report validate(const model::Graph& graph, const Registry& registry, const std::string& selection = "",
                const Options& options = {});
Report validate(const model::Graph& graph, const std::string& selection = "", const Options& options = {});

}  // namespace routegraph::validation
