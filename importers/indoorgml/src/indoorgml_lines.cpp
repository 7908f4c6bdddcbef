// IndoorNetwork -> SourceLines for the topology builder: the CRS to local metres, levels,
// reverse twins merged, curves joined to their States (common.hpp).
#include <map>

#include "common.hpp"
#include "routegraph/error.hpp"
#include "routegraph/importers/indoorgml/indoorgml.hpp"

namespace routegraph::importers {

IndoorGmlLines indoorgml_lines(const IndoorNetwork& network, const std::string& source, const IndoorGmlOptions& options) {
  detail::check_options(options);
  IndoorGmlLines out;
  out.states = network.states.size();
  out.transitions = network.transitions.size();
  std::map<std::string, const IndoorState*> state_by_id;
  for (const IndoorState& s : network.states) state_by_id[s.id] = &s;
  const detail::Frame frame(network, source, options);
  out.offset = frame.offset();
  out.origin = frame.origin();
  const detail::LevelAssignment levels = detail::assign_levels(network, options);
  out.level_heights = levels.heights();
  auto level_of = [&](const std::string& state) -> std::optional<std::string> {
    const auto it = levels.of_state.find(state);
    if (it == levels.of_state.end()) return std::nullopt;
    return it->second;
  };

  for (const detail::Passage& p :
       detail::merge_reverse_pairs(network, options.merge_reverse_pairs, /*by_name=*/false, out.merged_reverse)) {
    const IndoorTransition& t = *p.transition;
    const IndoorState& from = *state_by_id.at(t.from);
    const IndoorState& to = *state_by_id.at(t.to);
    SourceLine line;
    line.id = "indoorgml:" + p.ids[0] + (p.ids.size() > 1 ? "+" + p.ids[1] : "") + ":" + t.from + "-" + t.to;
    const auto from_level = level_of(t.from), to_level = level_of(t.to);
    if (from_level && from_level == to_level) line.level = from_level;
    if (options.only_level && line.level != options.only_level) continue;
    if (from.name && to.name) line.name = *from.name + " - " + *to.name;
    line.points = detail::passage_points(t, state_by_id, frame, source);
    out.lines.push_back(std::move(line));
  }
  if (out.lines.empty())
    throw InputError(source, options.only_level ? "no transition on level " + *options.only_level
                                                : std::string("no transitions in the navigation network"));
  return out;
}

IndoorGmlLines read_indoorgml_lines(const std::filesystem::path& path, const IndoorGmlOptions& options) {
  return indoorgml_lines(read_indoorgml_network(path), path.string(), options);
}

}  // namespace routegraph::importers
