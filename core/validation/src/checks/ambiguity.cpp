// Localizability checks: which junctions a robot can tell apart from the corners it drove
// (analyse_ambiguity, shared by both checks of a run through CheckContext::ambiguity()).
#include "checks.hpp"

namespace routegraph::validation::checks {

void ambiguity_indistinguishable(const CheckContext& context) {
  const AmbiguityResult& result = context.ambiguity();
  const int corners = context.options.ambiguity.max_corners;
  for (model::JunctionIndex j = 0; j < result.junctions; ++j) {
    if (result.corners_needed[j] != 0) continue;
    const std::size_t others = result.confusable_with[j];
    context.report(Severity::warning, context.topology.junction_label(j),
                   "still confused with " + std::to_string(others) + (others == 1 ? " other junction" : " other junctions") +
                       " after " + std::to_string(corners) + (corners == 1 ? " corner" : " corners"));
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
  if (result.crowded > 0)
    message += " (" + std::to_string(result.crowded) + " in crowded signature groups counted as not unique)";
  context.report(Severity::info, "", std::move(message));
}

}  // namespace routegraph::validation::checks
