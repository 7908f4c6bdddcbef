// Localizability checks: which junctions a robot can tell apart from the corners it drove
// (analyse_ambiguity, shared by both checks of a run through CheckContext::ambiguity()).
#include "checks.hpp"

namespace routegraph::validation::checks {

// One issue per group of look-alike junctions (AmbiguityResult::groups): the text names the
// first kListed members, Issue::members holds them all (validate --json).
void ambiguity_indistinguishable(const CheckContext& context) {
  constexpr std::size_t kListed = 5;
  const AmbiguityResult& result = context.ambiguity();
  const int corners = context.options.ambiguity.max_corners;
  const std::string after = " after " + std::to_string(corners) + (corners == 1 ? " corner" : " corners");
  const auto range = [](double low, double high, const std::string& unit) {
    return low == high ? format_number(low) + unit : format_number(low) + " to " + format_number(high) + unit;
  };
  for (const AmbiguityGroup& group : result.groups) {
    // Every member's label for Issue::members, or only the listed ones when they are not wanted.
    const std::size_t n = group.members.size();
    std::vector<std::string> members;
    const std::size_t labelled = context.options.group_members ? n : std::min(n, kListed);
    members.reserve(labelled);
    for (std::size_t i = 0; i < labelled; ++i) members.push_back(context.topology.junction_label(group.members[i]));
    std::string message;
    if (n == 1) {
      const std::size_t others = result.confusable_with[group.members.front()];
      message = "still confused with " + std::to_string(others) + (others == 1 ? " other junction" : " other junctions") +
                after + " (turn " + range(group.min_angle_deg, group.max_angle_deg, " deg") + ", out " +
                range(group.min_length, group.max_length, " m") + ")";
    } else {
      const std::vector<std::string> listed(members.begin(), members.begin() + std::min(n, kListed));
      message = std::to_string(n) + " look-alike junctions (turn " + range(group.min_angle_deg, group.max_angle_deg, " deg") +
                ", out " + range(group.min_length, group.max_length, " m") + ") still confused" + after + ": " +
                format_id_list(listed, n);
    }
    context.report_group(Severity::warning, std::move(members), std::move(message));
  }
}

void ambiguity_summary(const CheckContext& context) {
  const AmbiguityResult& result = context.ambiguity();
  std::string ks, counts;
  for (std::size_t k = 0; k < result.unique_after.size(); ++k) {
    ks += (k ? "/" : "") + std::to_string(k + 1);
    counts += (k ? "/" : "") + std::to_string(result.unique_after[k]);
  }
  std::string message = "unique after " + ks + " corners: " + counts + " of " + std::to_string(result.junctions) +
                        " junctions";
  std::size_t confused = 0;
  for (const AmbiguityGroup& group : result.groups) confused += group.members.size();
  message += "; " + std::to_string(confused) +
             " not unique in " + std::to_string(result.groups.size()) +
             (result.groups.size() == 1 ? " look-alike group" : " look-alike groups");
  if (result.crowded > 0)
    message += " (" + std::to_string(result.crowded) + " in crowded signature groups counted as not unique)";
  context.report(Severity::info, "", std::move(message));
}

}  // namespace routegraph::validation::checks
