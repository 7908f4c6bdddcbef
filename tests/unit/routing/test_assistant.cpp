// The route assistant on a simulated campus drive that takes a wrong turn.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/routing/assistant.hpp"
#include "routegraph/simulation/detour.hpp"

namespace routegraph::routing {
namespace {

// The shortest way from the end of the GW1 wing to the end of the SFG wing (so that a robot on
// it follows the assistant's route once the localizer is confident), with 6 corners in the GW1
// wing to localize on before the boulevard.
const std::vector<std::string> kCampusRoute = {"gw1-end",  "gw1-e",    "gw1-bend", "gw1-n",    "gw1-hall",
                                               "gw1-porch", "blvd-gw1", "blvd-mzh", "blvd-e",   "sfg-fore",
                                               "sfg-hall", "sfg-s",    "sfg-se",   "sfg-end"};
const char* kGoal = "sfg-end";

struct AssistRun {
  std::vector<AssistEvent> events;
  AssistSummary summary;
  double wrong_entered_m = -1;  // truth metres driven when the robot entered the wrong corridor
};

AssistRun assist(const model::Graph& graph, const model::Topology& t, const simulation::Detour& detour, std::uint64_t seed) {
  const auto sim = simulation::simulate(t, detour.legs, {}, {}, seed);
  const Planner planner(graph, t);
  RouteAssistant assistant(planner, *t.find_node(kGoal));
  localization::RouteLocalizer localizer(t);
  AssistRun run;
  double truth = 0;
  bool on_wrong = false;
  for (std::size_t i = 0; i < sim.drive.samples.size(); ++i) {
    const auto& s = sim.drive.samples[i];
    if (i > 0) {
      truth += std::hypot(sim.truth[i].x - sim.truth[i - 1].x, sim.truth[i].y - sim.truth[i - 1].y);
    }
    if (!on_wrong && sim.truth[i].corridor == detour.wrong) on_wrong = true, run.wrong_entered_m = truth;
    localizer.add(s);
    std::optional<Position> position;
    if (const auto e = localizer.estimate(); e && e->offset_known) position = Position{e->corridor, e->offset, e->confidence};
    for (auto& event : assistant.update(s.t, truth, position)) {
      run.events.push_back(std::move(event));
    }
  }
  run.summary = assistant.summary();
  return run;
}

TEST(RouteAssistant, NoticesTheDetourAndGuidesToTheGoal) {
  const auto graph = io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/campus.rgx");
  const model::Topology t(graph);
  const auto detour = simulation::detour_route(graph, t, kCampusRoute, "blvd-mzh");
  ASSERT_NE(detour.wrong, detour.planned);
  EXPECT_EQ(t.corridor(detour.legs[detour.wrong_leg].corridor).from, *t.find_node("blvd-mzh"));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const AssistRun run = assist(graph, t, detour, seed);
    ASSERT_GE(run.wrong_entered_m, 0.0);
    // The first wrong turn noticed after the robot took it, at most 20 m down the wrong corridor.
    const AssistEvent* noticed = nullptr;
    for (const auto& e : run.events)
      if (e.kind == EventKind::wrong_turn && e.odometer_m >= run.wrong_entered_m) {
        noticed = &e;
        break;
      }
    ASSERT_NE(noticed, nullptr) << "seed " << seed;
    EXPECT_LE(noticed->odometer_m - run.wrong_entered_m, 20.0) << "seed " << seed;
    EXPECT_EQ(noticed->corridor, detour.wrong) << "seed " << seed;
    EXPECT_GE(run.summary.plans, 2u);
    EXPECT_GE(run.summary.instructions_given, 3u);
    EXPECT_TRUE(run.summary.arrived) << "seed " << seed;
    std::cerr << "seed " << seed << ": noticed " << noticed->odometer_m - run.wrong_entered_m << " m after the wrong turn, "
              << run.summary.wrong_turns << " wrong turn(s), " << run.summary.instructions_given << " instructions\n";
  }
}

TEST(Detour, RejectsNodesOffTheRouteAndItsEnds) {
  const auto graph = io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/campus.rgx");
  const model::Topology t(graph);
  EXPECT_THROW(simulation::detour_route(graph, t, kCampusRoute, "tram"), ContractError);
  EXPECT_THROW(simulation::detour_route(graph, t, kCampusRoute, "gw1-end"), ContractError);
  EXPECT_THROW(simulation::detour_route(graph, t, kCampusRoute, "sfg-end"), ContractError);
}

}  // namespace
}  // namespace routegraph::routing
