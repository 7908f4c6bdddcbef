#pragma once
// The route assistant (RouteLoc paper, section VI): fed the localizer's estimates as a drive
// goes, it plans a route to the goal once the estimate is confident, announces the instruction
// of each decision point as the robot approaches it, notices when the estimate leaves the
// planned route (a wrong turn) and plans again from where the robot is believed to be.
//
// It knows nothing of the localizer: positions come in as (directed corridor, offset,
// confidence), so routing depends on the model only.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/routing/instructions.hpp"
#include "routegraph/routing/planner.hpp"

namespace routegraph::routing {

/// Where the localizer believes the robot is.
struct Position {
  model::DirectedIndex corridor = model::kNone;  ///< directed corridor (direction of travel)
  double offset = 0.0;                           ///< metres along its polyline
  double confidence = 0.0;                       ///< [0, 1]
};

struct AssistOptions {
  double confident = 0.5;     ///< estimates below this confidence are ignored
  double announce_m = 15.0;   ///< metres before a decision point at which its instruction is given
  double arrive_m = 3.0;      ///< metres before the goal at which the robot counts as arrived
  InstructionOptions instructions;
};

enum class EventKind { planned, instruction, wrong_turn, replanned, arrived, unreachable };

struct AssistEvent {
  EventKind kind = EventKind::planned;
  double t = 0.0;                 ///< seconds, the update's time
  double odometer_m = 0.0;        ///< metres driven so far (as passed to update)
  std::string text;               ///< one line for people
  model::NodeIndex node = model::kNone;          ///< instruction: its decision point; wrong_turn: where it happened
  model::DirectedIndex corridor = model::kNone;  ///< wrong_turn: the corridor taken instead
  double past_m = 0.0;            ///< wrong_turn: metres driven on the wrong corridor when noticed
  std::optional<Route> route;     ///< planned, replanned: the new route
};

struct AssistSummary {
  std::size_t instructions_given = 0;
  std::size_t wrong_turns = 0;
  std::vector<double> noticed_after_m;  ///< per wrong turn: metres on the wrong corridor when noticed
  bool arrived = false;
  std::size_t plans = 0;                ///< routes planned (first one + re-plans)
};

class RouteAssistant {
 public:
  /// The planner must outlive the assistant. Throws ContractError for an unknown goal node.
  RouteAssistant(const Planner& planner, model::NodeIndex goal, AssistOptions options = {});

  /// Takes the estimate at time t (seconds) after odometer_m metres; nullopt or a low confidence
  /// changes nothing. Returns what happened, in order.
  std::vector<AssistEvent> update(double t, double odometer_m, const std::optional<Position>& position);

  const std::optional<Route>& route() const { return route_; }
  const std::vector<Instruction>& instructions() const { return instructions_; }
  const AssistSummary& summary() const { return summary_; }

 private:
  bool plan_from(const Position& position, double t, double odometer_m, EventKind kind,
                 std::vector<AssistEvent>& events);
  std::optional<std::size_t> find_on_route(const Position& position) const;

  const Planner& planner_;
  model::NodeIndex goal_;
  AssistOptions options_;
  std::optional<Route> route_;
  std::vector<Instruction> instructions_;
  std::size_t step_ = 0;         // route step the robot is on
  std::size_t next_ = 0;         // next instruction to give
  bool unreachable_ = false;     // the last plan failed: wait for a route-able estimate
  AssistSummary summary_;
};

}  // namespace routegraph::routing
