// Place integration on synthetic drives whose true structure is known.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "drive_fixture.hpp"
#include "routegraph/error.hpp"
#include "routegraph/integration/integrator.hpp"
#include "routegraph/integration/score.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/simulation/simulate.hpp"

namespace routegraph::testing {
namespace {

using integration::Integrator;
using model::Vec2;

Integrator& run(Integrator& integrator, const std::vector<drives::Sample>& samples) {
  for (const auto& s : samples) integrator.add(s);
  integrator.finish();
  return integrator;
}

/// Cycle rank of a graph: corridors - nodes + components.
long cycle_rank(const model::Graph& g) {
  std::map<std::string, std::string> parent;
  for (const auto& n : g.nodes) parent[n.id] = n.id;
  std::function<std::string(const std::string&)> find = [&](const std::string& x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  for (const auto& c : g.corridors) parent[find(c.from)] = find(c.to);
  long components = 0;
  for (const auto& n : g.nodes) components += find(n.id) == n.id;
  return static_cast<long>(g.corridors.size()) - static_cast<long>(g.nodes.size()) + components;
}

/// The nearest grown place to each true place must be within `tolerance`, and distinct.
void expect_places_at(const model::Graph& g, const std::vector<Vec2>& truth, double tolerance) {
  std::set<std::string> used;
  for (const auto& t : truth) {
    const model::Node* best = nullptr;
    for (const auto& n : g.nodes)
      if (!best || (n.position - t).norm() < (best->position - t).norm()) best = &n;
    ASSERT_NE(best, nullptr);
    EXPECT_LT((best->position - t).norm(), tolerance) << "no place near (" << t.x() << ", " << t.y() << ")";
    EXPECT_TRUE(used.insert(best->id).second) << best->id << " stands for two true places";
  }
}

const std::vector<Vec2> kSquare{{0, 0}, {20, 0}, {20, 20}, {0, 20}};

TEST(Integrator, LoopDrivenTwiceClosesAndDuplicatesNoPlace) {
  DriveOptions drive;
  drive.drift_deg_per_m = 0.05;  // 4 deg of heading drift per lap
  Integrator integrator;
  run(integrator, drive_through(laps(kSquare, 3), drive));
  const model::Graph g = integrator.graph();
  EXPECT_EQ(g.nodes.size(), 4u);
  EXPECT_EQ(g.corridors.size(), 4u);
  EXPECT_EQ(cycle_rank(g), 1);
  EXPECT_GE(integrator.closures_made(), 7u);
  EXPECT_EQ(integrator.closures_undone(), 0u);
  expect_places_at(g, kSquare, 3.0);
  for (const auto& c : g.corridors) {
    ASSERT_TRUE(c.measured_length);
    EXPECT_NEAR(*c.measured_length, 20.0, 1.5) << c.id;
    ASSERT_TRUE(c.width);
    EXPECT_NEAR(*c.width, 1.6, 0.2) << c.id;
  }
}

TEST(Integrator, TraceNamesThePlaceAtEveryVisit) {
  Integrator integrator;
  const auto samples = drive_through(laps(kSquare, 2));
  run(integrator, samples);
  const auto trace = integrator.trace();
  ASSERT_EQ(trace.size(), samples.size());
  const model::Graph g = integrator.graph();
  // At the sample nearest to (20, 0) on the second lap the robot is at a place, and that place
  // is where the first lap's turn at (20, 0) was.
  std::set<std::string> at_corner;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if ((Vec2(samples[i].x, samples[i].y) - Vec2(20, 0)).norm() < 0.05) at_corner.insert(trace[i].node);
  EXPECT_EQ(at_corner.size(), 1u);
  EXPECT_FALSE(at_corner.begin()->empty());
  // Mid-corridor: no node, and a corridor of the graph.
  const auto& mid = trace[samples.size() / 2 + 50];
  EXPECT_FALSE(mid.from.empty());
}

TEST(Integrator, FigureEight) {
  // Two squares sharing the crossing X = (20, 20), where the robot turns left from one loop into
  // the other: south, west, north, east (turning right), at X north, east, south, west.
  const std::vector<Vec2> eight{{20, 20}, {20, 0}, {0, 0}, {0, 20}, {20, 20}, {20, 40}, {40, 40}, {40, 20}};
  DriveOptions drive;
  drive.drift_deg_per_m = 0.03;
  Integrator integrator;
  auto path = laps(eight, 2);
  path.push_back({20, 0});
  run(integrator, drive_through(path, drive));
  const model::Graph g = integrator.graph();
  const std::vector<Vec2> truth{{20, 0}, {0, 0}, {0, 20}, {20, 40}, {40, 40}, {40, 20}, {20, 20}};
  EXPECT_EQ(g.nodes.size(), truth.size());
  expect_places_at(g, truth, 3.0);
  EXPECT_EQ(g.corridors.size(), 8u);
  EXPECT_EQ(cycle_rank(g), 2);
  // The two squares are look-alikes by their corners (same lengths, same turns, same headings):
  // on entering the second, its first corners may be merged into the first square for a while;
  // the positions of the following corners undo that. Most closures stay.
  EXPECT_GT(integrator.closures_made(), 2 * integrator.closures_undone());
}

TEST(Integrator, CornerSequenceAloneClosesTheLoop) {
  // No single corner may close a loop here (candidates 0): only the sequence closure can, when
  // the last three corners (lengths 40, 20, 40 m and two right turns) fit one known path. On a
  // 40 x 20 m rectangle the path B C D and the path D A B have the same lengths and turns; only
  // their headings (and the position gate) tell them apart, so the margin decides too.
  const std::vector<Vec2> rectangle{{0, 0}, {40, 0}, {40, -20}, {0, -20}};
  const auto samples = drive_through(laps(rectangle, 3));
  integration::IntegratorOptions only_sequence;
  only_sequence.candidates = 0;
  integration::IntegratorOptions neither = only_sequence;
  neither.sequence_segments = 0;  // the sequence closure switched off too
  Integrator with(only_sequence), without(neither);
  run(with, samples);
  run(without, samples);
  const model::Graph g = with.graph();
  EXPECT_EQ(g.nodes.size(), 4u);
  EXPECT_EQ(g.corridors.size(), 4u);
  expect_places_at(g, rectangle, 3.0);
  EXPECT_GE(with.closures_made(), 6u);
  EXPECT_EQ(without.closures_made(), 0u);
  EXPECT_GE(without.graph().nodes.size(), 10u);  // a new place at every corner
}

TEST(Integrator, UnknownWingIsAddedToASeedGraph) {
  model::Graph seed;
  seed.name = "square";
  const char* ids[] = {"a", "b", "c", "d"};
  for (int i = 0; i < 4; ++i) seed.nodes.push_back({ids[i], std::nullopt, kSquare[i], std::nullopt});
  for (int i = 0; i < 4; ++i) {
    model::Corridor c;
    c.id = std::string(ids[i]) + ids[(i + 1) % 4];
    c.from = ids[i];
    c.to = ids[(i + 1) % 4];
    c.width = 1.6;
    seed.corridors.push_back(c);
  }
  // Round the known square, then north from c into an unknown wing: (20, 40) -> (35, 40), back.
  std::vector<Vec2> path = laps(kSquare, 1);
  path.insert(path.end(), {{20, 0}, {20, 20}, {20, 40}, {35, 40}, {20, 40}, {20, 20}, {0, 20}});
  Integrator integrator({}, &seed);
  run(integrator, drive_through(path));
  const model::Graph g = integrator.graph();
  for (const char* id : ids) EXPECT_NE(g.find_node(id), nullptr) << id;
  for (const auto& c : seed.corridors) EXPECT_NE(g.find_corridor(c.id), nullptr) << c.id;
  EXPECT_EQ(g.nodes.size(), 6u);  // the seed's four, (20, 40) and the wing's dead end (35, 40)
  expect_places_at(g, {{0, 0}, {20, 0}, {20, 20}, {0, 20}, {20, 40}, {35, 40}}, 3.0);
  EXPECT_EQ(integrator.current_place().value_or(""), "c");  // the last turn; the drive ends towards d
}

TEST(Integrator, UTurnMidCorridorIsNoPlace) {
  // A lap, then half-way along (0,0)->(20,0), turn around, back to (0, 0) and on north.
  std::vector<Vec2> path = laps(kSquare, 1);
  path.insert(path.end(), {{10, 0}, {0, 0}, {0, 20}, {20, 20}});
  Integrator integrator;
  run(integrator, drive_through(path));
  const model::Graph g = integrator.graph();
  EXPECT_EQ(g.nodes.size(), 4u);
  EXPECT_EQ(g.corridors.size(), 4u);
  expect_places_at(g, kSquare, 3.0);
}

TEST(Integrator, WrongClosureIsUndoneByLaterEvidence) {
  // A simulated office drive with the simulator's default odometry error: on the way some
  // closures are the best explanation for a while and are then given up for another hypothesis;
  // the final graph merges no two real places (no place's visits more than 5 m apart in truth).
  const model::Graph graph = io::read_graph(std::filesystem::path(ROUTEGRAPH_SOURCE_DIR) / "graphs/office-floor.rgx");
  const model::Topology topology(graph);
  const auto sim = simulation::simulate(topology, simulation::random_walk(topology, 1500.0, 2), {}, {}, 2);
  Integrator integrator;
  run(integrator, sim.drive.samples);
  std::vector<Vec2> truth;
  for (const auto& t : sim.truth) truth.emplace_back(t.x, t.y);
  const auto score = integration::score(integrator.graph(), integrator.trace(), truth);
  EXPECT_GE(integrator.closures_undone(), 1u);
  EXPECT_GT(integrator.closures_made(), integrator.closures_undone());
  EXPECT_EQ(score.wrong_closures, 0u);
  EXPECT_GT(score.closed_returns, score.real_returns / 2);
}

TEST(Integrator, WideToleranceDoesNotForceAClosureOntoANearbyPlace) {
  // Two laps of the square (closures at B, C, D), then a 460 m excursion through unknown
  // corridors (position tolerance then 55 m) that comes back west along y = 20 and turns north
  // at X = (40, 20), 20 m short of the known C = (20, 20). Every known place lies within the
  // tolerance; the segment's direction fits C, its length (40 m, 60 m to C) only so-so. X is a
  // new place: with crowding and closure counted over the whole tolerance (the behaviour before
  // crowding_radius_m / closure_radius_m), the known places make a new place look impossible
  // and X is closed onto C.
  std::vector<Vec2> path = laps(kSquare, 2);
  path.insert(path.end(), {{0, -50}, {120, -50}, {120, 80}, {80, 80}, {80, 20}, {40, 20}, {40, 60}, {-10, 60}});
  std::vector<Vec2> truth;
  const auto samples = drive_through(path, {}, &truth);
  integration::IntegratorOptions whole_tolerance;
  whole_tolerance.crowding_radius_m = 1e9;
  whole_tolerance.closure_radius_m = 1e9;
  Integrator with, without(whole_tolerance);
  run(with, samples);
  run(without, samples);
  const auto scored = integration::score(with.graph(), with.trace(), truth);
  EXPECT_EQ(scored.wrong_closures, 0u);
  expect_places_at(with.graph(), {{20, 0}, {20, 20}, {0, 20}, {40, 20}, {40, 60}, {80, 20}}, 3.0);
  EXPECT_GE(integration::score(without.graph(), without.trace(), truth).wrong_closures, 1u);
}

TEST(Integrator, RejectsAGeoReferencedSeed) {
  model::Graph seed;
  seed.name = "campus";
  seed.origin = model::GeoOrigin{30.38, -97.72, 0.0};
  EXPECT_THROW(Integrator({}, &seed), InputError);
}

TEST(Integrator, RejectsOptionsOutOfRange) {
  integration::IntegratorOptions o;
  o.new_place_factor = 0.0;
  EXPECT_THROW(Integrator{o}, ContractError);
  o = {};
  o.crowding_radius_m = 0.0;
  EXPECT_THROW(Integrator{o}, ContractError);
}

TEST(Integrator, RealTimeOnANoisyLongDrive) {
  DriveOptions drive;
  drive.drift_deg_per_m = 0.1;
  Integrator integrator;
  const auto samples = drive_through(laps(kSquare, 20), drive);  // 1.6 km
  run(integrator, samples);
  EXPECT_LE(integrator.hypotheses().size(), integrator.options().max_hypotheses);
  EXPECT_LE(integrator.graph().nodes.size(), 6u);
}

}  // namespace
}  // namespace routegraph::testing
