#include "routegraph/routing/assistant.hpp"

#include <cmath>

#include "routegraph/error.hpp"

namespace routegraph::routing {
namespace {

std::string metres(double m) { return std::to_string(static_cast<long long>(std::llround(m))) + " m"; }

AssistEvent make_event(EventKind kind, double t, double odometer_m, std::string text) {
  AssistEvent event;
  event.kind = kind;
  event.t = t;
  event.odometer_m = odometer_m;
  event.text = std::move(text);
  return event;
}

}  // namespace

RouteAssistant::RouteAssistant(const Planner& planner, model::NodeIndex goal, AssistOptions options)
    : planner_(planner), goal_(goal), options_(options) {
  if (goal >= planner.topology().node_count()) throw ContractError("route assistant: unknown goal node index");
}

std::optional<std::size_t> RouteAssistant::find_on_route(const Position& position) const {
  const auto& steps = route_->steps;
  if (steps.empty()) return std::size_t{0};
  // From the step before the current one: the estimate may lag a little behind at a junction.
  for (std::size_t j = step_ > 0 ? step_ - 1 : 0; j < steps.size(); ++j)
    if (steps[j].corridor == position.corridor) return j;
  // Before turning around at the start, the robot is still on the start corridor's reverse.
  if (step_ == 0 && steps[0].turn_deg == 180.0 && planner_.topology().corridor(steps[0].corridor).reverse == position.corridor)
    return std::size_t{0};
  return std::nullopt;
}

bool RouteAssistant::plan_from(const Position& position, double t, double odometer_m, EventKind kind,
                               std::vector<AssistEvent>& events) {
  auto route = planner_.plan(Place::on_corridor(position.corridor, position.offset), Place::at_node(goal_));
  const std::string goal = "node " + planner_.topology().node_id(goal_);
  if (!route) {
    route_.reset();
    if (!unreachable_) {
      AssistEvent event = make_event(EventKind::unreachable, t, odometer_m, goal + " cannot be reached from corridor " +
                                                                    corridor_name(planner_, position.corridor));
      events.push_back(std::move(event));
    }
    unreachable_ = true;
    return false;
  }
  unreachable_ = false;
  route_ = std::move(route);
  instructions_ = routing::instructions(planner_, *route_, options_.instructions);
  step_ = 0;
  next_ = 0;
  ++summary_.plans;
  AssistEvent event = make_event(kind, t, odometer_m,
                    std::string(kind == EventKind::planned ? "route" : "new route") + " to " + goal + ": " +
                        metres(route_->length_m) + ", " + std::to_string(instructions_.size()) + " instructions");
  event.route = route_;
  events.push_back(std::move(event));
  return true;
}

std::vector<AssistEvent> RouteAssistant::update(double t, double odometer_m, const std::optional<Position>& position) {
  std::vector<AssistEvent> events;
  if (!position || position->confidence < options_.confident || summary_.arrived) return events;
  const model::Topology& topology = planner_.topology();
  if (!route_) {
    if (!plan_from(*position, t, odometer_m, EventKind::planned, events)) return events;
  } else if (const auto on = find_on_route(*position)) {
    if (*on < step_) return events;  // lagging behind: nothing new to say
    step_ = *on;
  } else {
    const model::DirectedCorridor& taken = topology.corridor(position->corridor);
    AssistEvent event = make_event(EventKind::wrong_turn, t, odometer_m, "");
    event.node = taken.from;
    event.corridor = position->corridor;
    event.past_m = position->offset * planner_.metric(position->corridor);
    const auto& steps = route_->steps;
    const std::string planned =
        step_ + 1 < steps.size() ? " instead of corridor " + corridor_name(planner_, steps[step_ + 1].corridor) : "";
    event.text = "wrong turn: at node " + topology.node_id(taken.from) + " took corridor " +
                 corridor_name(planner_, position->corridor) + planned + " (noticed after " + metres(event.past_m) + ")";
    ++summary_.wrong_turns;
    summary_.noticed_after_m.push_back(event.past_m);
    events.push_back(std::move(event));
    if (!plan_from(*position, t, odometer_m, EventKind::replanned, events)) return events;
  }

  const auto& steps = route_->steps;
  const auto remaining = [&](std::size_t step) {
    return std::max(0.0, (steps[step].to_offset - position->offset) * planner_.metric(steps[step].corridor));
  };
  while (next_ < instructions_.size()) {
    const Instruction& instruction = instructions_[next_];
    if (instruction.action == Action::arrive) break;
    if (instruction.action != Action::depart) {
      const std::size_t approach = instruction.step - 1;  // the step that ends at the decision point
      if (step_ < approach || (step_ == approach && remaining(approach) > options_.announce_m)) break;
      if (step_ > approach) {  // already past it (the estimate jumped ahead): too late to say
        ++next_;
        continue;
      }
    }
    AssistEvent event = make_event(EventKind::instruction, t, odometer_m,
                      instruction.action == Action::depart ? instruction.what
                                                           : "in " + metres(remaining(step_)) + ", " + instruction.what);
    event.node = instruction.node;
    events.push_back(std::move(event));
    ++summary_.instructions_given;
    ++next_;
  }
  if (steps.empty() || (step_ + 1 == steps.size() && remaining(step_) <= options_.arrive_m)) {
    AssistEvent event = make_event(EventKind::arrived, t, odometer_m, "arrived at node " + topology.node_id(goal_));
    event.node = goal_;
    events.push_back(std::move(event));
    summary_.arrived = true;
  }
  return events;
}

}  // namespace routegraph::routing
