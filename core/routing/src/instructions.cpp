#include "routegraph/routing/instructions.hpp"

#include <cmath>
#include <optional>

namespace routegraph::routing {
namespace {

std::string metres(double m) { return std::to_string(static_cast<long long>(std::llround(m))) + " m"; }

std::string turn_words(double angle_deg) {
  if (std::abs(angle_deg) >= 170.0) return "turn around";
  const std::string side = angle_deg > 0.0 ? "left" : "right";
  return "turn " + side + " (" + std::to_string(static_cast<long long>(std::llround(std::abs(angle_deg)))) + " deg)";
}

}  // namespace

bool is_decision_point(const model::Topology& topology, model::DirectedIndex in) {
  std::size_t ways = 0;
  for (model::JunctionIndex j : topology.junctions_out_of(in)) ways += topology.junction(j).turn ? 0 : 1;
  return ways > 1;
}

const std::string& corridor_name(const Planner& planner, model::DirectedIndex d) {
  return planner.graph().corridors.at(planner.topology().corridor(d).corridor).id;
}

std::vector<Instruction> instructions(const Planner& planner, const Route& route, const InstructionOptions& options) {
  const model::Topology& topology = planner.topology();
  const auto& steps = route.steps;
  std::vector<Instruction> out;
  if (steps.empty()) {
    out.push_back(Instruction{Action::arrive, route.to.node, 0, 0.0, 0.0, 0.0, 0, "you are at the goal", "you are at the goal"});
    return out;
  }
  const auto node_name = [&](model::NodeIndex n) { return "node " + topology.node_id(n); };
  Instruction depart{Action::depart, route.from.node, 0, 0.0, 0.0, 0.0, 0, "", ""};
  const std::string first = "corridor " + corridor_name(planner, steps[0].corridor);
  if (route.from.is_node()) depart.text = "start at " + node_name(route.from.node) + " into " + first;
  else if (steps[0].turn_deg == 180.0) depart.text = "turn around, then follow " + first;
  else depart.text = "start on " + first + " towards " + node_name(topology.corridor(steps[0].corridor).to);
  depart.what = depart.text;
  out.push_back(depart);

  double at = steps[0].length_m, last = 0.0;  // metres driven to the current node, to the last instruction
  std::optional<Instruction> straight;
  const auto flush = [&] {
    if (!straight) return;
    straight->what = straight->text = "go straight past " + std::to_string(straight->junctions) +
                                      (straight->junctions == 1 ? " junction" : " junctions");
    out.push_back(*straight);
    straight.reset();
  };
  for (std::size_t i = 1; i < steps.size(); at += steps[i].length_m, ++i) {
    const model::DirectedIndex in = steps[i - 1].corridor, next = steps[i].corridor;
    const model::NodeIndex node = topology.corridor(in).to;
    const std::string into = "corridor " + corridor_name(planner, next);
    if (planner.vertical(next)) {
      if (planner.vertical(in)) continue;  // a lift passing several levels: one instruction
      std::size_t end = i;
      while (end + 1 < steps.size() && planner.vertical(steps[end + 1].corridor)) ++end;
      flush();
      const std::string& level = planner.level(topology.corridor(steps[end].corridor).to);
      // A declared link names its kind and shaft ("take the lift L1 to level 2").
      const model::VerticalLink* link = planner.vertical_link(next);
      const std::string what = "take " +
                               (link ? std::string("the ") + model::to_string(link->kind) +
                                           (link->shaft.empty() ? "" : " " + link->shaft)
                                     : into) +
                               (level.empty() ? std::string() : " to level " + level);
      out.push_back(Instruction{Action::vertical, node, i, at - last, at, 0.0, 0, what, "after " + metres(at - last) + ", " + what});
      last = at;
      continue;
    }
    if (planner.vertical(in)) {  // out of a lift: its turn angle means nothing
      if (!is_decision_point(topology, in)) continue;
      flush();
      const std::string what = "go into " + into;
      out.push_back(Instruction{Action::turn, node, i, at - last, at, 0.0, 0, what, "after " + metres(at - last) + ", " + what});
      last = at;
      continue;
    }
    const double angle = steps[i].turn_deg;
    const bool u_turn = std::abs(angle) >= 170.0;
    if (!u_turn && !is_decision_point(topology, in)) continue;  // a corner without a choice
    if (!u_turn && std::abs(angle) < options.straight_deg) {
      if (!straight) straight = Instruction{Action::straight, node, i, at - last, at, 0.0, 0, "", ""};
      ++straight->junctions;
      continue;
    }
    flush();
    const std::string what = turn_words(angle) + " into " + into;
    out.push_back(Instruction{Action::turn, node, i, at - last, at, angle, 0, what, "after " + metres(at - last) + ", " + what});
    last = at;
  }
  flush();
  Instruction arrive{Action::arrive, route.to.node, steps.size() - 1, route.length_m - last, route.length_m, 0.0, 0, "", ""};
  arrive.what = "arrive at " + (route.to.is_node() ? node_name(route.to.node)
                                                   : "the goal on corridor " + corridor_name(planner, steps.back().corridor));
  arrive.text = "after " + metres(route.length_m - last) + ", " + arrive.what;
  out.push_back(arrive);
  return out;
}

}  // namespace routegraph::routing
