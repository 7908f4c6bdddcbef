// The hazards of real buildings (issue list): U-turns mid-corridor, a kidnapped robot, chamfered
// corners seen as one corner, long straight runs past many junctions, and the API contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "localization_fixture.hpp"
#include "routegraph/error.hpp"

using namespace routegraph;
using routegraph::testing::reference_graph;
using routegraph::testing::score_run;

namespace {

// Where the localizer thinks the robot is at the end of a drive, against the truth.
struct EndState {
  std::optional<localization::Estimate> estimate;
  simulation::TruthSample truth;
};

EndState run_to_end(const model::Topology& topology, const simulation::SimulatedDrive& sim,
                    std::size_t samples = static_cast<std::size_t>(-1)) {
  localization::RouteLocalizer localizer(topology);
  const std::size_t n = std::min(samples, sim.drive.samples.size());
  for (std::size_t i = 0; i < n; ++i) localizer.add(sim.drive.samples[i]);
  return {localizer.estimate(), sim.truth[n - 1]};
}

double distance(const localization::Estimate& e, const simulation::TruthSample& t) {
  return (e.position - model::Vec2(t.x, t.y)).norm();
}

// Appends drive b to drive a as if the robot had been carried from a's end to b's start: the
// odometry continues from a's last pose, time continues, the truth jumps.
simulation::SimulatedDrive carried(simulation::SimulatedDrive a, const simulation::SimulatedDrive& b) {
  const drives::Sample last = a.drive.samples.back();
  const drives::Sample first = b.drive.samples.front();
  const double turn = last.theta - first.theta;
  const double c = std::cos(turn), s = std::sin(turn);
  const double t0 = last.t + 1.0 - first.t;
  for (std::size_t i = 0; i < b.drive.samples.size(); ++i) {
    drives::Sample sample = b.drive.samples[i];
    const double dx = sample.x - first.x, dy = sample.y - first.y;
    sample.x = last.x + c * dx - s * dy;
    sample.y = last.y + s * dx + c * dy;
    sample.theta += turn;
    sample.t += t0;
    a.drive.samples.push_back(sample);
    simulation::TruthSample truth = b.truth[i];
    truth.t += t0;
    a.truth.push_back(truth);
  }
  return a;
}

// A floor of 5 m wide halls with chamfered corners: at each corner two 45 degree junctions are
// joined by a 3 m corridor, which the generalizer (acceptance half-width 2.5 m) sees as one
// 90 degree corner.
model::Graph chamfered_floor() {
  model::Graph g;
  const auto node = [&](const std::string& id, double x, double y) { g.nodes.push_back({id, {}, {x, y}, {}}); };
  const auto corridor = [&](const std::string& a, const std::string& b) {
    g.corridors.push_back({a + "-" + b, a, b, false, 5.0});
  };
  // An outer ring 60 x 34 m with chamfered corners, a cross corridor at x = 22 and a dead end.
  node("sw1", 2, 0), node("sw2", 0, 2), node("nw1", 0, 32), node("nw2", 2, 34);
  node("ne1", 58, 34), node("ne2", 60, 32), node("se1", 60, 2), node("se2", 58, 0);
  node("s-mid", 22, 0), node("n-mid", 22, 34), node("e-stub", 60, 14), node("stub-end", 75, 14);
  corridor("sw1", "sw2"), corridor("sw2", "nw1"), corridor("nw1", "nw2"), corridor("nw2", "n-mid");
  corridor("n-mid", "ne1"), corridor("ne1", "ne2"), corridor("ne2", "e-stub"), corridor("e-stub", "se1");
  corridor("se1", "se2"), corridor("se2", "s-mid"), corridor("s-mid", "sw1"), corridor("s-mid", "n-mid");
  corridor("e-stub", "stub-end");
  return g;
}

// A 240 m hall with side corridors every 20 m (alternating sides, lengths 8..18 m) and a
// return corridor: long straight runs pass many T-junctions without a corner.
model::Graph comb_floor() {
  model::Graph g;
  for (int k = 0; k <= 12; ++k) g.nodes.push_back({"h" + std::to_string(k), {}, {20.0 * k, 0.0}, {}});
  for (int k = 1; k < 12; ++k) {
    const double side = (k % 2 ? 1.0 : -1.0) * (8.0 + (k * 7) % 11);
    g.nodes.push_back({"s" + std::to_string(k), {}, {20.0 * k, side}, {}});
    g.corridors.push_back({"h" + std::to_string(k) + "-s", "h" + std::to_string(k), "s" + std::to_string(k), false, 1.8});
  }
  for (int k = 0; k < 12; ++k)
    g.corridors.push_back({"hall-" + std::to_string(k), "h" + std::to_string(k), "h" + std::to_string(k + 1), false, 2.5});
  g.nodes.push_back({"back-w", {}, {0.0, -30.0}, {}});
  g.nodes.push_back({"back-e", {}, {240.0, -30.0}, {}});
  g.corridors.push_back({"west", "h0", "back-w", false, 2.0});
  g.corridors.push_back({"back", "back-w", "back-e", false, 2.0});
  g.corridors.push_back({"east", "back-e", "h12", false, 2.0});
  return g;
}

}  // namespace

TEST(RouteLocalizerCases, TurningAroundMidCorridorIsFollowed) {
  const auto graph = reference_graph("campus.rgx");
  const model::Topology topology(graph);
  auto legs = simulation::random_walk(topology, 900.0, 21);
  // Turn around half-way along the last corridor, drive back to its start and on.
  simulation::Leg& last = legs.back();
  const double length = topology.corridor(last.corridor).length;
  last.to = last.from + (length - last.from) / 2.0;
  const model::DirectedIndex back = topology.corridor(last.corridor).reverse;
  ASSERT_NE(back, model::kNone);
  legs.push_back({back, length - last.to, length});
  const auto sim = simulation::simulate(topology, legs, {}, {}, 21);
  const auto end = run_to_end(topology, sim);
  ASSERT_TRUE(end.estimate);
  EXPECT_EQ(topology.corridor(end.estimate->corridor).id, topology.corridor(back).id);
  EXPECT_LT(distance(*end.estimate, end.truth), 5.0);
}

TEST(RouteLocalizerCases, KidnappedRobotRelocalizes) {
  const auto graph = reference_graph("campus.rgx");
  const model::Topology topology(graph);
  const auto before = simulation::simulate(topology, simulation::random_walk(topology, 700.0, 31), {}, {}, 31);
  const auto after = simulation::simulate(topology, simulation::random_walk(topology, 1300.0, 32), {}, {}, 32);
  // Localized before the kidnap.
  const auto end_before = run_to_end(topology, before);
  ASSERT_TRUE(end_before.estimate);
  ASSERT_LT(distance(*end_before.estimate, end_before.truth), 5.0);
  // After being carried elsewhere the belief must move and settle on the new place.
  const auto sim = carried(before, after);
  const auto score = score_run(topology, sim, {}, 5.0, before.drive.samples.size());
  ASSERT_GE(score.first_localized, 0) << "never relocalized after the kidnap";
  EXPECT_GE(score.right_after, 0.9);
  EXPECT_LE(score.median_error_m, 3.0);
}

TEST(RouteLocalizerCases, ChamferedCornersCountAsOneCorner) {
  const model::Graph graph = chamfered_floor();
  const model::Topology topology(graph);
  int localized = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto sim = simulation::simulate(topology, simulation::random_walk(topology, 700.0, seed), {}, {}, seed);
    const auto score = score_run(topology, sim);
    SCOPED_TRACE("seed " + std::to_string(seed));
    if (score.first_localized < 0) continue;
    ++localized;
    EXPECT_GE(score.right_after, 0.9);
    EXPECT_LE(score.median_error_m, 3.0);
  }
  EXPECT_GE(localized, 3);
}

TEST(RouteLocalizerCases, OffsetIsCarriedAcrossJunctionsOnLongStraightRuns) {
  const model::Graph graph = comb_floor();
  const model::Topology topology(graph);
  // Round the loop twice (hall east, back west), then into a side corridor.
  std::vector<std::string> route{"back-w", "back-e", "h12"};
  for (int k = 11; k >= 0; --k) route.push_back("h" + std::to_string(k));
  route.insert(route.end(), {"back-w", "back-e", "h12"});
  for (int k = 11; k >= 5; --k) route.push_back("h" + std::to_string(k));
  route.push_back("s5");
  const auto sim = simulation::simulate(topology, simulation::route_through(topology, route), {}, {}, 3);
  // Follow the second pass along the hall: every estimate on the hall must be near the truth.
  localization::RouteLocalizer localizer(topology);
  std::size_t checked = 0, near = 0;
  for (std::size_t i = 0; i < sim.drive.samples.size(); ++i) {
    localizer.add(sim.drive.samples[i]);
    if (i < sim.drive.samples.size() * 3 / 5 || i % 25 != 0) continue;
    const auto e = localizer.estimate();
    ++checked;
    if (e && e->confidence >= 0.5 && distance(*e, sim.truth[i]) < 5.0) ++near;
  }
  ASSERT_GT(checked, 50u);
  EXPECT_GE(static_cast<double>(near) / checked, 0.9);
}

// The robot swerves sideways by 2 m at 45 degrees in the middle of a long corridor (around a
// trolley, a shifted door frame): the generalizer sees two opposite 45 degree corners 3 m apart.
// That is a wiggle, not a phantom corner: the estimate stays on the corridor.
TEST(RouteLocalizerCases, AWiggleInACorridorKeepsTheRobotInIt) {
  const model::Graph graph = comb_floor();
  const model::Topology topology(graph);
  std::vector<std::string> route{"back-w", "back-e", "h12"};
  for (int k = 11; k >= 0; --k) route.push_back("h" + std::to_string(k));
  route.insert(route.end(), {"back-w", "back-e", "h12", "h11", "h10", "h9", "h8", "h7", "s7"});
  auto sim = simulation::simulate(topology, simulation::route_through(topology, route), {}, {}, 5);
  // The swerve: on the second pass along "back" (240 m), 80 m after its start.
  const auto back = topology.find_corridor("back");
  ASSERT_TRUE(back);
  std::size_t start = 0, passes = sim.truth.front().corridor == *back ? 1 : 0;
  for (std::size_t i = 1; i < sim.truth.size() && !start; ++i) {
    if (sim.truth[i].corridor == *back && sim.truth[i - 1].corridor != *back) ++passes;
    if (passes == 2 && sim.truth[i].corridor == *back && sim.truth[i].offset >= 80.0) start = i;
  }
  ASSERT_GT(start, 0u);
  const drives::Sample at = sim.drive.samples[start];
  const model::Vec2 left(-std::sin(at.theta), std::cos(at.theta));
  for (std::size_t i = start; i < sim.drive.samples.size(); ++i) {
    drives::Sample& s = sim.drive.samples[i];
    const double along = (model::Vec2(s.x, s.y) - model::Vec2(at.x, at.y)).dot(model::Vec2(std::cos(at.theta), std::sin(at.theta)));
    const double shift = std::clamp(along, 0.0, 2.0);  // 2 m sideways over 2 m: 45 degrees
    s.x += shift * left.x();
    s.y += shift * left.y();
    if (along > 0.0 && along < 2.0) s.theta += std::numbers::pi / 4;
  }
  const auto right_share_after_swerve = [&](const localization::LocalizerOptions& options) {
    localization::RouteLocalizer localizer(topology, options);
    std::size_t checked = 0, right = 0;
    for (std::size_t i = 0; i < sim.drive.samples.size(); ++i) {
      localizer.add(sim.drive.samples[i]);
      if (i < start + 100 || sim.truth[i].corridor != *back) continue;  // the rest of the "back" run
      const auto e = localizer.estimate();
      ++checked;
      if (e && e->confidence >= options.confident && distance(*e, sim.truth[i]) < 5.0) ++right;
    }
    EXPECT_GT(checked, 200u);
    return checked ? static_cast<double>(right) / checked : 0.0;
  };
  localization::LocalizerOptions defaults;
  localization::LocalizerOptions two_phantoms;  // a wiggle scored as one phantom, as before the rule
  two_phantoms.wiggle_factor = two_phantoms.phantom_factor;
  // Measured: 0.98 of the samples right after the swerve with the wiggle rule, 0 when the pair
  // is scored as one phantom.
  const double with_wiggle = right_share_after_swerve(defaults);
  EXPECT_GE(with_wiggle, 0.9);
  EXPECT_GE(with_wiggle, right_share_after_swerve(two_phantoms));
}

TEST(RouteLocalizerCases, NoHypothesisEverDropsToZero) {
  const auto graph = reference_graph("office-floor.rgx");
  const model::Topology topology(graph);
  const auto sim = simulation::simulate(topology, simulation::random_walk(topology, 500.0, 2), {}, {}, 2);
  localization::RouteLocalizer localizer(topology);
  for (const auto& sample : sim.drive.samples) localizer.add(sample);
  ASSERT_GT(localizer.corners_used(), 10u);
  // belief() indexes the junctions of the graph the corners are matched against (the view);
  // with "not explained" they sum to one.
  const model::Topology& view = localizer.view();
  double sum = localizer.unexplained();
  EXPECT_GT(localizer.unexplained(), 0.0);
  for (model::JunctionIndex j = 0; j < view.junctions().size(); ++j) {
    const double b = localizer.belief(j);
    EXPECT_GT(b, 0.0) << view.junction_label(j);
    sum += b;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  // Converged: a few hypotheses carry nearly all of the belief.
  EXPECT_LT(localizer.active_hypotheses(), view.junctions().size() / 2);
}

TEST(RouteLocalizerCases, AlternativesAreDistinctAndOrdered) {
  const auto graph = reference_graph("symmetric-wing.rgx");
  const model::Topology topology(graph);
  const auto sim = simulation::simulate(topology, simulation::random_walk(topology, 300.0, 5), {}, {}, 5);
  localization::RouteLocalizer localizer(topology);
  EXPECT_FALSE(localizer.estimate());  // nothing known before the first corner
  // Direction of travel at an estimate, degrees.
  const auto heading = [&](const localization::Estimate& e) {
    const model::Vec2 d = topology.point_at(e.corridor, e.offset + 0.5) - topology.point_at(e.corridor, e.offset - 0.5);
    return std::atan2(d.y(), d.x()) * 180.0 / M_PI;
  };
  std::size_t checked = 0;
  for (std::size_t s = 0; s < sim.drive.samples.size(); ++s) {
    localizer.add(sim.drive.samples[s]);
    if (s % 20 != 0) continue;
    const auto top = localizer.alternatives(5);
    if (top.empty()) continue;
    ++checked;
    double total = top.front().confidence;
    for (std::size_t i = 1; i < top.size(); ++i) {
      EXPECT_GE(top[i - 1].confidence, top[i].confidence);
      total += top[i].confidence;
      // One place is one alternative, whichever corridor of a junction area it is counted on:
      // two alternatives are farther apart than same_place_m or driven in different directions.
      for (std::size_t k = 0; k < i; ++k) {
        if (!top[k].offset_known || !top[i].offset_known) continue;
        const double turn = std::abs(std::remainder(heading(top[k]) - heading(top[i]), 360.0));
        EXPECT_FALSE((top[k].position - top[i].position).norm() <= 5.0 && turn <= 60.0)
            << "sample " << s << ": alternatives " << k << " and " << i;
      }
    }
    EXPECT_LE(total, 1.0 + 1e-9);
  }
  EXPECT_GT(checked, 50u);
  localizer.reset();
  EXPECT_FALSE(localizer.estimate());
}

TEST(RouteLocalizerCases, RejectsBadOptionsAndEmptyGraphs) {
  const auto graph = reference_graph("office-floor.rgx");
  const model::Topology topology(graph);
  localization::LocalizerOptions bad;
  bad.background_mass = 0.0;
  EXPECT_THROW(localization::RouteLocalizer(topology, bad), ContractError);
  model::Graph lonely;
  lonely.nodes = {{"a", {}, {0, 0}, {}}, {"b", {}, {10, 0}, {}}};
  lonely.corridors = {{"ab", "a", "b", true}};
  const model::Topology no_junctions(lonely);
  EXPECT_THROW(localization::RouteLocalizer{no_junctions}, ContractError);
}

// estimate() keeps the walked belief between samples and updates it (localizer.hpp): asked after
// every sample, after every 7th, or through alternatives(3) (which scans every hypothesis), it
// must give the same estimate at the same sample. Campus (long corridors, the whole belief past
// corridor ends on straight runs) and the comb floor (straight runs past many junctions).
TEST(RouteLocalizerCases, TheEstimateDoesNotDependOnHowOftenItIsAsked) {
  const auto campus = reference_graph("campus.rgx");
  const model::Graph comb = comb_floor();
  for (const model::Graph* graph : {&campus, &comb}) {
    const model::Topology topology(*graph);
    const auto sim = simulation::simulate(topology, simulation::random_walk(topology, 900.0, 4), {}, {}, 4);
    localization::RouteLocalizer every_sample(topology), every_seventh(topology), scanning(topology);
    std::size_t compared = 0, confident = 0;
    for (std::size_t i = 0; i < sim.drive.samples.size(); ++i) {
      every_sample.add(sim.drive.samples[i]);
      every_seventh.add(sim.drive.samples[i]);
      scanning.add(sim.drive.samples[i]);
      const auto a = every_sample.estimate();
      if (i % 7 != 0) continue;
      const auto b = every_seventh.estimate();
      const auto all = scanning.alternatives(3);
      ASSERT_EQ(a.has_value(), b.has_value()) << "sample " << i;
      ASSERT_EQ(a.has_value(), !all.empty()) << "sample " << i;
      if (!a) continue;
      ASSERT_EQ(a->corridor, b->corridor) << graph->name << " sample " << i;
      EXPECT_NEAR(a->offset, b->offset, 1e-9) << "sample " << i;
      EXPECT_NEAR(a->position.x(), b->position.x(), 1e-9) << "sample " << i;
      EXPECT_NEAR(a->position.y(), b->position.y(), 1e-9) << "sample " << i;
      EXPECT_NEAR(a->confidence, b->confidence, 1e-12) << "sample " << i;
      // alternatives() orders its places by confidence; the best estimate is one of them.
      const bool listed = std::any_of(all.begin(), all.end(), [&](const localization::Estimate& other) {
        return other.corridor == a->corridor && std::abs(other.offset - a->offset) < 1e-9 &&
               (other.position - a->position).norm() < 1e-9 && std::abs(other.confidence - a->confidence) < 1e-12;
      });
      EXPECT_TRUE(listed) << graph->name << " sample " << i;
      ++compared;
      if (a->confidence >= 0.5) ++confident;
    }
    EXPECT_GT(compared, 1000u);
    EXPECT_GT(confident, 100u) << "the drive should localize for the comparison to mean something";
  }
}
