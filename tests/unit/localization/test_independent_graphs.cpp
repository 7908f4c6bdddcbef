// Localization on graphs that were not made from the drive (issue 11): the robot drives the
// building as it is (a clean "true" graph), the localizer has the graph a user or an importer
// made, with detail finer than a robot perceives. Each hazard on a small synthetic graph:
// door spurs every 3 m, a 2 m bubble around a pillar, junction knots of 1-2 m corridors, a hall
// crossed on a diagonal no corridor follows, a gently curving outdoor path with one-sided
// returns. Scored by position only (the two graphs have different corridor ids).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "routegraph/error.hpp"
#include "routegraph/localization/cross_check.hpp"
#include "routegraph/localization/localizer.hpp"
#include "routegraph/localization/shape_localizer.hpp"
#include "routegraph/localization/view.hpp"
#include "routegraph/simulation/simulate.hpp"

using namespace routegraph;

namespace {

struct Result {
  double right_after = 0.0;        // share of samples right from the first right-and-staying one
  double localized_at_m = -1.0;    // true metres driven until then; -1: never
  double driven_m = 0.0;
  double confident_wrong = 0.0;    // share of all samples: confident, more than 3 m off
};

template <typename Localizer, typename Options>
Result localize_with(const model::Topology& graph, const simulation::SimulatedDrive& sim, const Options& options) {
  Localizer localizer(graph, options);
  const std::size_t n = sim.drive.samples.size();
  std::vector<char> right(n, 0), wrong(n, 0);
  std::vector<double> along(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    localizer.add(sim.drive.samples[i]);
    if (i > 0) along[i] = along[i - 1] + std::hypot(sim.truth[i].x - sim.truth[i - 1].x, sim.truth[i].y - sim.truth[i - 1].y);
    const auto e = localizer.estimate();
    if (!e || e->confidence < options.confident) continue;
    const bool near = (e->position - model::Vec2(sim.truth[i].x, sim.truth[i].y)).norm() <= 3.0;
    right[i] = near;
    wrong[i] = !near;
  }
  Result r;
  r.driven_m = along.back();
  std::size_t wrong_count = 0;
  for (char w : wrong) wrong_count += w;
  r.confident_wrong = static_cast<double>(wrong_count) / static_cast<double>(n);
  std::vector<std::size_t> suffix(n + 1, 0);
  for (std::size_t i = n; i-- > 0;) suffix[i] = suffix[i + 1] + right[i];
  for (std::size_t i = 0; i < n; ++i) {
    if (!right[i]) continue;
    const double share = static_cast<double>(suffix[i]) / static_cast<double>(n - i);
    if (share >= 0.9) {
      r.right_after = share;
      r.localized_at_m = along[i];
      break;
    }
  }
  return r;
}

Result localize(const model::Topology& graph, const simulation::SimulatedDrive& sim,
                const localization::LocalizerOptions& options = {}) {
  return localize_with<localization::RouteLocalizer>(graph, sim, options);
}

// The path-shape engine (shape_localizer.hpp) on the same hazards.
Result localize_by_shape(const model::Topology& graph, const simulation::SimulatedDrive& sim, std::uint64_t seed) {
  localization::ShapeOptions options;
  options.seed = seed;
  return localize_with<localization::ShapeLocalizer>(graph, sim, options);
}

void node(model::Graph& g, const std::string& id, double x, double y) { g.nodes.push_back({id, {}, {x, y}, {}}); }
void corridor(model::Graph& g, const std::string& a, const std::string& b, double width = 2.0,
              std::vector<model::Vec2> geometry = {}) {
  model::Corridor c{a + "-" + b, a, b, false, width};
  c.geometry = std::move(geometry);
  g.corridors.push_back(std::move(c));
}
const model::Vec2& position(const model::Graph& g, const std::string& id) {
  for (const auto& n : g.nodes)
    if (n.id == id) return n.position;
  throw std::runtime_error("no node " + id);
}

// A floor that a robot can localize on: a 60 x 30 m ring with a cross corridor at x = 25 and a
// 15 m dead end off the east side.
model::Graph floor_plan() {
  model::Graph g;
  node(g, "sw", 0, 0), node(g, "s-mid", 25, 0), node(g, "se", 60, 0), node(g, "e-stub", 60, 12);
  node(g, "ne", 60, 30), node(g, "n-mid", 25, 30), node(g, "nw", 0, 30), node(g, "stub-end", 75, 12);
  corridor(g, "sw", "s-mid"), corridor(g, "s-mid", "se"), corridor(g, "se", "e-stub"), corridor(g, "e-stub", "ne");
  corridor(g, "ne", "n-mid"), corridor(g, "n-mid", "nw"), corridor(g, "nw", "sw"), corridor(g, "s-mid", "n-mid");
  corridor(g, "e-stub", "stub-end");
  return g;
}

// Every corridor of `g` split every `step` metres, with a `spur` metre dead end (a door) at
// each split, on alternating sides.
model::Graph with_door_spurs(const model::Graph& g, double step, double spur) {
  model::Graph out;
  out.nodes = g.nodes;
  int k = 0;
  for (const auto& c : g.corridors) {
    const model::Vec2 a = position(g, c.from), b = position(g, c.to);
    const double length = (b - a).norm();
    const model::Vec2 u = (b - a) / length, left(-u.y(), u.x());
    std::string previous = c.from;
    for (double s = step; s < length - 1.0; s += step, ++k) {
      const std::string door = "d" + std::to_string(k), room = "r" + std::to_string(k);
      node(out, door, a.x() + s * u.x(), a.y() + s * u.y());
      const model::Vec2 r = a + s * u + (k % 2 ? spur : -spur) * left;
      node(out, room, r.x(), r.y());
      corridor(out, previous, door, *c.width);
      corridor(out, door, room, 0.9);
      previous = door;
    }
    corridor(out, previous, c.to, *c.width);
  }
  return out;
}

// Each node of degree >= 3 replaced by a knot: one satellite node 0.8 m towards each of its
// corridors, all satellites joined to each other (what a skeleton makes of a wide junction).
model::Graph with_knots(const model::Graph& g) {
  model::Graph out;
  std::map<std::string, int> degree;
  for (const auto& c : g.corridors) ++degree[c.from], ++degree[c.to];
  for (const auto& n : g.nodes)
    if (degree[n.id] < 3) out.nodes.push_back(n);
  std::map<std::string, std::vector<std::string>> satellites;
  const auto end_at = [&](const std::string& at, const std::string& other, const std::string& tag) {
    if (degree[at] < 3) return at;
    const model::Vec2 p = position(g, at), q = position(g, other);
    const model::Vec2 s = p + 0.8 * (q - p) / (q - p).norm();
    const std::string id = at + "." + tag;
    node(out, id, s.x(), s.y());
    satellites[at].push_back(id);
    return id;
  };
  for (const auto& c : g.corridors) {
    const std::string a = end_at(c.from, c.to, c.id), b = end_at(c.to, c.from, c.id);
    corridor(out, a, b, *c.width);
  }
  for (const auto& [at, ids] : satellites)
    for (std::size_t i = 0; i < ids.size(); ++i)
      for (std::size_t j = i + 1; j < ids.size(); ++j) corridor(out, ids[i], ids[j], 2.0);
  return out;
}

simulation::SimulatedDrive drive_on(const model::Topology& truth, double metres, std::uint64_t seed) {
  return simulation::simulate(truth, simulation::random_walk(truth, metres, seed), {}, {}, seed);
}

// One engine on a hazard: `localize(user, drive, seed)` for 600 m drives on `truth`, seeds 1-3,
// localizes (before half the drive if `in_first_half`), is right >= 90 % of the time after, and
// is confident but wrong on at most 5 % of the samples.
template <typename Localize>
void expect_localizes(const model::Topology& truth, const model::Topology& user, bool in_first_half,
                      const Localize& localize) {
  for (std::uint64_t seed : {1, 2, 3}) {
    const Result r = localize(user, drive_on(truth, 600.0, seed), seed);
    EXPECT_GE(r.localized_at_m, 0.0) << "seed " << seed;
    if (in_first_half) EXPECT_LE(r.localized_at_m, r.driven_m / 2) << "seed " << seed;
    EXPECT_GE(r.right_after, 0.9) << "seed " << seed;
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

}  // namespace

TEST(IndependentGraphs, TheViewRemovesDoorSpursAndRecoversTheFloor) {
  const model::Graph clean = floor_plan();
  const model::Graph spurred = with_door_spurs(clean, 3.0, 1.5);
  const model::Topology clean_topology(clean), spurred_topology(spurred);
  ASSERT_GT(spurred_topology.junction_count(), 5 * clean_topology.junction_count());
  const localization::LocalizationView view(spurred_topology);
  EXPECT_FALSE(view.identity());
  EXPECT_EQ(view.topology().junction_count(), clean_topology.junction_count());
  EXPECT_EQ(view.topology().node_count(), clean_topology.node_count());
  // The reference-style graph itself needs no view.
  EXPECT_TRUE(localization::LocalizationView(clean_topology).identity());
}

TEST(IndependentGraphs, DoorSpursEveryThreeMetres) {
  const model::Graph clean = floor_plan();
  const model::Topology truth(clean), user(with_door_spurs(clean, 3.0, 1.5));
  for (std::uint64_t seed : {1, 2, 3}) {
    const auto sim = drive_on(truth, 600.0, seed);
    const Result r = localize(user, sim);
    EXPECT_GE(r.localized_at_m, 0.0) << "seed " << seed;
    EXPECT_LE(r.localized_at_m, r.driven_m / 2) << "seed " << seed;
    EXPECT_GE(r.right_after, 0.9) << "seed " << seed;
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
    // Without the view the spurs' junctions compete with every real corner.
    localization::LocalizerOptions raw;
    raw.view.enabled = false;
    const Result without = localize(user, sim, raw);
    EXPECT_GE(r.right_after * (r.driven_m - r.localized_at_m) + 1e-9,
              without.right_after * (without.localized_at_m < 0 ? 0.0 : without.driven_m - without.localized_at_m))
        << "seed " << seed;
  }
}

TEST(IndependentGraphs, ABubbleAroundAPillar) {
  model::Graph clean = floor_plan();
  model::Graph user = clean;
  // The south corridor west of s-mid: a 2 m pillar at x = 12 splits it into two 1 m-apart arcs.
  std::erase_if(user.corridors, [](const model::Corridor& c) { return c.id == "sw-s-mid"; });
  node(user, "p-w", 10.5, 0), node(user, "p-e", 13.5, 0);
  corridor(user, "sw", "p-w"), corridor(user, "p-e", "s-mid");
  corridor(user, "p-w", "p-e", 1.0, {{10.5, 0}, {11.2, 1.0}, {12.8, 1.0}, {13.5, 0}});
  model::Corridor south{"p-w-p-e-south", "p-w", "p-e", false, 1.0};
  south.geometry = {{10.5, 0}, {11.2, -1.0}, {12.8, -1.0}, {13.5, 0}};
  user.corridors.push_back(south);
  const model::Topology truth(clean), user_topology(user);
  const localization::LocalizationView view(user_topology);
  EXPECT_EQ(view.topology().junction_count(), truth.junction_count());
  for (std::uint64_t seed : {1, 2}) {
    const Result r = localize(user_topology, drive_on(truth, 600.0, seed));
    EXPECT_GE(r.right_after, 0.9) << "seed " << seed;
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

TEST(IndependentGraphs, JunctionKnotsOfShortCorridors) {
  const model::Graph clean = floor_plan();
  const model::Graph knotted = with_knots(clean);
  const model::Topology truth(clean), user(knotted);
  ASSERT_GT(user.node_count(), truth.node_count());
  const localization::LocalizationView view(user);
  EXPECT_EQ(view.topology().node_count(), truth.node_count());
  EXPECT_EQ(view.topology().junction_count(), truth.junction_count());
  for (std::uint64_t seed : {1, 2, 3}) {
    const Result r = localize(user, drive_on(truth, 600.0, seed));
    EXPECT_GE(r.localized_at_m, 0.0) << "seed " << seed;
    EXPECT_GE(r.right_after, 0.9) << "seed " << seed;
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

TEST(IndependentGraphs, EstimatesKeepTheGivenGraphsIds) {
  const model::Graph clean = floor_plan();
  const model::Topology truth(clean), user(with_door_spurs(clean, 3.0, 1.5));
  const auto sim = drive_on(truth, 400.0, 4);
  localization::RouteLocalizer localizer(user);
  std::size_t checked = 0;
  for (const auto& sample : sim.drive.samples) {
    localizer.add(sample);
    const auto e = localizer.estimate();
    if (!e) continue;
    ASSERT_LT(e->corridor, user.corridors().size());
    ASSERT_GE(e->offset, 0.0);
    ASSERT_LE(e->offset, user.corridor(e->corridor).length + 1e-9);
    // The offset is the one of the estimate's own point on that corridor of the given graph.
    if (e->offset_known) ++checked;
  }
  EXPECT_GT(checked, sim.drive.samples.size() / 2);
}

// A 24 x 24 m hall entered at its south-west and north-east corners and crossed on the
// diagonal; the user's graph has the hall as its perimeter with a node in the middle (no
// diagonal). The localizer must not be confident while wrong, and find itself again.
TEST(IndependentGraphs, AHallCrossedOnADiagonal) {
  const auto hall_floor = [](bool diagonal) {
    model::Graph g = floor_plan();
    node(g, "h-sw", 75, 12 - 12), node(g, "h-ne", 99, 24), node(g, "h-nw", 75, 24), node(g, "h-se", 99, 0);
    // The stub now leads into the hall's west side.
    corridor(g, "stub-end", "h-sw", 2.0), corridor(g, "h-ne", "far", 2.0);
    node(g, "far", 99, 40);
    if (diagonal) {
      corridor(g, "h-sw", "h-ne", 24.0);
    } else {
      node(g, "h-mid", 87, 12);
      corridor(g, "h-sw", "h-se", 6.0), corridor(g, "h-se", "h-ne", 6.0), corridor(g, "h-sw", "h-nw", 6.0);
      corridor(g, "h-nw", "h-ne", 6.0), corridor(g, "h-sw", "h-mid", 12.0), corridor(g, "h-mid", "h-ne", 12.0);
    }
    return g;
  };
  const model::Topology truth(hall_floor(true)), user(hall_floor(false));
  for (std::uint64_t seed : {1, 2, 3}) {
    const Result r = localize(user, drive_on(truth, 900.0, seed));
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
    EXPECT_GE(r.localized_at_m, 0.0) << "seed " << seed;
    EXPECT_GE(r.right_after, 0.8) << "seed " << seed;
  }
}

// Outdoors: 6 m wide paths that bend by 60-90 degrees over 20-30 m, and a fifth of the side
// readings without return, mostly on one side. NOT HANDLED by corner matching (issue 11; the
// path-shape engine handles it: ShapeEngine.AGentlyCurvingOutdoorPathWithOneSidedReturns): the generalizer
// reports a 90 degree curve of radius 20 m as two or three corners in the middle of a corridor,
// where the graph has no junction; the robot then never localizes here (it is not confident
// while wrong either). Splitting curved corridors where the generalizer would see corners
// (ViewOptions::split_bends) made it confident but wrong 17-23 % of the time. Kept, disabled,
// as the acceptance test for that hazard.
namespace {
// A campus loop: 6 m wide straight paths joined by curves of radius 20 m, a path across it
// that bends gently, and a dead end.
model::Graph curving_campus() {
  model::Graph g;
  const auto arc = [](model::Vec2 centre, double radius, double from_deg, double to_deg) {
    std::vector<model::Vec2> line;
    for (int k = 0; k <= 12; ++k) {
      const double a = (from_deg + (to_deg - from_deg) * k / 12.0) * std::numbers::pi / 180.0;
      line.push_back(centre + radius * model::Vec2(std::cos(a), std::sin(a)));
    }
    return line;
  };
  // A campus loop: straight paths joined by curves of radius 15-20 m, a path across it and a
  // dead end.
  node(g, "a", 0, 0), node(g, "b", 80, 0), node(g, "c", 100, 20), node(g, "d", 100, 70), node(g, "e", 80, 90);
  node(g, "f", 0, 90), node(g, "g", 40, 0), node(g, "h", 40, 90), node(g, "i", 130, 70);
  corridor(g, "a", "g", 6.0), corridor(g, "g", "b", 6.0);
  corridor(g, "b", "c", 6.0, arc({80, 20}, 20, -90, 0));
  corridor(g, "c", "d", 6.0);
  corridor(g, "d", "e", 6.0, arc({80, 70}, 20, 0, 90));
  corridor(g, "e", "h", 6.0), corridor(g, "h", "f", 6.0), corridor(g, "f", "a", 6.0);
  corridor(g, "g", "h", 4.0, {{40, 0}, {47, 30}, {40, 60}, {40, 90}});
  corridor(g, "d", "i", 4.0);
  return g;
}

// A fifth of the side readings without return, mostly on one side.
simulation::SimulatedDrive outdoor_drive(const model::Topology& topology, std::uint64_t seed) {
  auto sim = drive_on(topology, 1500.0, seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& s : sim.drive.samples) {
    if (u(rng) < 0.16) s.left.reset();
    if (u(rng) < 0.04) s.right.reset();
  }
  return sim;
}
}  // namespace

TEST(IndependentGraphs, DISABLED_AGentlyCurvingOutdoorPathWithOneSidedReturns) {
  const model::Graph g = curving_campus();
  const model::Topology topology(g);
  for (std::uint64_t seed : {1, 2, 3}) {
    const Result r = localize(topology, outdoor_drive(topology, seed));
    EXPECT_GE(r.localized_at_m, 0.0) << "seed " << seed;
    EXPECT_LE(r.localized_at_m, r.driven_m / 2) << "seed " << seed;
    EXPECT_GE(r.right_after, 0.9) << "seed " << seed;
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

// The path-shape engine needs no corner of the drive to be a junction of the graph: door
// spurs, pillar bubbles, knots and curves are geometry its particles follow.
TEST(ShapeEngine, DoorSpursEveryThreeMetres) {
  const model::Graph clean = floor_plan();
  const model::Topology truth(clean), user(with_door_spurs(clean, 3.0, 1.5));
  expect_localizes(truth, user, true, localize_by_shape);
}

TEST(ShapeEngine, JunctionKnotsOfShortCorridors) {
  const model::Graph clean = floor_plan();
  const model::Topology truth(clean), user(with_knots(clean));
  expect_localizes(truth, user, false, localize_by_shape);
}

TEST(ShapeEngine, AGentlyCurvingOutdoorPathWithOneSidedReturns) {
  const model::Topology topology(curving_campus());
  for (std::uint64_t seed : {1, 2, 3}) {
    const Result r = localize_by_shape(topology, outdoor_drive(topology, seed), seed);
    EXPECT_GE(r.localized_at_m, 0.0) << "seed " << seed;
    EXPECT_LE(r.localized_at_m, r.driven_m / 2) << "seed " << seed;
    EXPECT_GE(r.right_after, 0.9) << "seed " << seed;
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

// Driving the curving campus, localized on the office floor: nothing there explains the drive,
// so the engine must never be confident. NOT HANDLED YET (issue 11): 17-23 % confident but
// wrong, because at every moment some particles match the last metres somewhere. Kept,
// disabled, as the acceptance test for "the graph does not explain the drive".
TEST(ShapeEngine, DISABLED_IsNotConfidentOnAGraphOfAnotherBuilding) {
  const model::Topology campus(curving_campus()), office(floor_plan());
  for (std::uint64_t seed : {1, 2}) {
    const Result r = localize_by_shape(office, outdoor_drive(campus, seed), seed);
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

// Both engines checking each other (cross_check.hpp): confident only where they agree.
namespace {
Result localize_cross_checked(const model::Topology& graph, const simulation::SimulatedDrive& sim, std::uint64_t seed) {
  localization::CrossCheckOptions options;
  options.shape.seed = seed;
  return localize_with<localization::CrossCheckLocalizer>(graph, sim, options);
}

localization::Estimate estimate_at(double x, double y, double confidence, model::DirectedIndex corridor) {
  localization::Estimate e;
  e.corridor = corridor;
  e.position = model::Vec2(x, y);
  e.confidence = confidence;
  return e;
}
}  // namespace

TEST(CrossCheck, AgreeingEnginesGiveTheCornerEnginesPlaceWithTheHigherConfidence) {
  const auto r = localization::cross_check(estimate_at(10, 0, 0.6, 1), estimate_at(12, 1, 0.8, 2), 3.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->corridor, 1u);
  EXPECT_DOUBLE_EQ(r->position.x(), 10.0);
  EXPECT_DOUBLE_EQ(r->confidence, 0.8);
  // Not agreeing (4.1 m apart): the more confident one, not confirmed.
  const auto apart = localization::cross_check(estimate_at(10, 0, 0.6, 1), estimate_at(14, 1, 0.8, 2), 3.0);
  EXPECT_EQ(apart->corridor, 2u);
  EXPECT_LE(apart->confidence, 0.5);
}

TEST(CrossCheck, DisagreeingOrMissingEnginesAreNeverConfident) {
  // Both sure, at places 10 m apart: at most one is right.
  const auto both = localization::cross_check(estimate_at(0, 0, 0.9, 1), estimate_at(10, 0, 0.8, 2), 3.0);
  ASSERT_TRUE(both);
  EXPECT_EQ(both->corridor, 1u);
  EXPECT_NEAR(both->confidence, 0.1, 1e-12);
  // One sure, the other unsure elsewhere: not confirmed.
  const auto one = localization::cross_check(estimate_at(0, 0, 0.95, 1), estimate_at(4, 0, 0.2, 2), 3.0);
  EXPECT_NEAR(one->confidence, 0.05, 1e-12);
  // Only one engine has an estimate yet.
  const auto alone = localization::cross_check(std::nullopt, estimate_at(0, 0, 0.99, 2), 3.0);
  ASSERT_TRUE(alone);
  EXPECT_EQ(alone->corridor, 2u);
  EXPECT_DOUBLE_EQ(alone->confidence, 0.0);
  EXPECT_FALSE(localization::cross_check(std::nullopt, std::nullopt, 3.0));
  for (double a : {0.0, 0.3, 0.5, 0.7, 1.0})
    for (double b : {0.0, 0.3, 0.5, 0.7, 1.0})
      EXPECT_LE(localization::cross_check(estimate_at(0, 0, a, 1), estimate_at(5, 0, b, 2), 3.0)->confidence, 0.5);
}

TEST(CrossCheck, RejectsAnAgreementRadiusThatIsNotPositive) {
  const model::Topology topology(floor_plan());
  localization::CrossCheckOptions options;
  options.agree_m = 0.0;
  EXPECT_THROW(localization::CrossCheckLocalizer(topology, options), ContractError);
}

// The hazards that each engine alone handles: door spurs (the view and the shape filter), knots.
TEST(CrossCheck, DoorSpursEveryThreeMetres) {
  const model::Graph clean = floor_plan();
  const model::Topology truth(clean), user(with_door_spurs(clean, 3.0, 1.5));
  expect_localizes(truth, user, true, localize_cross_checked);
}

TEST(CrossCheck, JunctionKnotsOfShortCorridors) {
  const model::Graph clean = floor_plan();
  const model::Topology truth(clean), user(with_knots(clean));
  expect_localizes(truth, user, false, localize_cross_checked);
}

// What neither engine alone manages (ShapeEngine.DISABLED_IsNotConfidentOnAGraphOfAnotherBuilding):
// a drive of another building. The engines' look-alike stretches are not the same ones.
TEST(CrossCheck, IsNotConfidentOnAGraphOfAnotherBuilding) {
  const model::Topology campus(curving_campus()), office(floor_plan());
  for (std::uint64_t seed : {1, 2, 3}) {
    const Result r = localize_cross_checked(office, outdoor_drive(campus, seed), seed);
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

// The gently curving outdoor path: the shape filter localizes there, corner matching does not
// (IndependentGraphs.DISABLED_AGentlyCurvingOutdoorPathWithOneSidedReturns); checked, never
// confident but wrong.
TEST(CrossCheck, AGentlyCurvingOutdoorPathIsNeverConfidentlyWrong) {
  const model::Topology topology(curving_campus());
  for (std::uint64_t seed : {1, 2, 3}) {
    const Result r = localize_cross_checked(topology, outdoor_drive(topology, seed), seed);
    EXPECT_LE(r.confident_wrong, 0.05) << "seed " << seed;
  }
}

// What `localize --stream` lists: the cross-checked estimate first, then places either engine
// holds elsewhere, never confirmed, best first, no two within agree_m.
TEST(CrossCheck, AlternativesAreDistinctUnconfirmedPlacesBestFirst) {
  const model::Topology topology(floor_plan());
  const auto sim = drive_on(topology, 300.0, 2);
  localization::CrossCheckLocalizer localizer(topology);
  std::size_t lists = 0, longer = 0;
  for (std::size_t i = 0; i < sim.drive.samples.size(); ++i) {
    localizer.add(sim.drive.samples[i]);
    if (i % 50 != 0) continue;
    const auto best = localizer.estimate();
    const auto places = localizer.alternatives(3);
    if (!best) {
      EXPECT_TRUE(places.empty());
      continue;
    }
    ++lists;
    ASSERT_FALSE(places.empty());
    ASSERT_LE(places.size(), 3u);
    EXPECT_EQ(places.front().position, best->position);
    EXPECT_DOUBLE_EQ(places.front().confidence, best->confidence);
    longer += places.size() > 2;
    for (std::size_t a = 1; a < places.size(); ++a) {
      EXPECT_LE(places[a].confidence, 0.5);
      EXPECT_LE(places[a].confidence, places[a - 1].confidence + (a == 1 ? 1.0 : 0.0));
      for (std::size_t b = 0; b < a; ++b)
        EXPECT_GT((places[a].position - places[b].position).norm(), localizer.options().agree_m);
    }
    EXPECT_EQ(localizer.alternatives(1).size(), 1u);
  }
  EXPECT_GT(lists, 100u);
  EXPECT_GT(longer, 0u);  // more than the two engines' best places
}
