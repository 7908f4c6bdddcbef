#pragma once
// Validation results are data (after Lanelet2): a list of Issues, each naming its check and the
// element it is about.
#include <string>
#include <string_view>
#include <vector>

namespace routegraph::validation {

enum class Severity { info, warning, error };

/// "info", "warning", "error".
std::string_view to_string(Severity severity) noexcept;

struct Issue {
  Severity severity = Severity::warning;
  std::string check_id;    ///< dotted id, e.g. "topology.unreachable_node"
  std::string element_id;  ///< node, corridor or junction ("a>n>b") id; empty for the graph
  std::string message;     ///< one line, for people
  /// For an issue about a group of elements (ambiguity.indistinguishable): every member id,
  /// element_id being the first. Empty otherwise.
  std::vector<std::string> members;
};

/// True if any issue is at error level.
bool has_errors(const std::vector<Issue>& issues) noexcept;

}  // namespace routegraph::validation
