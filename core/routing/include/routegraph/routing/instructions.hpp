#pragma once
// A route as instructions at decision points only: nodes where the graph offers more than one
// way on (not counting turning back), plus vertical links and the two ends. Corners without a
// choice ("follow the corridor") give no instruction; their metres add to the next one.
#include <cstddef>
#include <string>
#include <vector>

#include "routegraph/routing/planner.hpp"

namespace routegraph::routing {

enum class Action {
  depart,    ///< the start (and, if the route begins by turning around, that)
  turn,      ///< turn at a decision point (|angle| >= straight_deg)
  straight,  ///< go straight past one or more decision points
  vertical,  ///< take a vertical link (lift, stairs) to another level
  arrive,    ///< the goal
};

struct Instruction {
  Action action = Action::depart;
  model::NodeIndex node = model::kNone;  ///< decision point (turn, straight: the first passed; vertical: its start)
  std::size_t step = 0;      ///< index into Route::steps of the corridor entered (arrive: the last step)
  double after_m = 0.0;      ///< metres from the previous turn/vertical/depart instruction's point
  double at_m = 0.0;         ///< metres from the start of the route to this instruction's point
  double angle_deg = 0.0;    ///< signed turn angle (+ = left); 0 for straight, depart, arrive
  std::size_t junctions = 0; ///< straight: decision points passed
  std::string what;          ///< the action alone: "turn left (90 deg) into corridor c12"
  std::string text;          ///< with the distance: "after 35 m, turn left (90 deg) into corridor c12"
};

struct InstructionOptions {
  /// Degrees: a decision point passed with a smaller |turn| counts as going straight.
  double straight_deg = 30.0;
};

/// The instructions for `route` (planned by `planner`, whose graph and topology it names ids
/// from). Distances in metres, rounded to whole metres in the texts.
std::vector<Instruction> instructions(const Planner& planner, const Route& route, const InstructionOptions& options = {});

/// True if a robot arriving on directed corridor `in` has more than one way on at its end
/// (turning back not counted).
bool is_decision_point(const model::Topology& topology, model::DirectedIndex in);

/// The physical corridor id of a directed corridor (without the "~" of the reverse).
const std::string& corridor_name(const Planner& planner, model::DirectedIndex d);

}  // namespace routegraph::routing
