// The planner against independent searches on the reference graphs, and known routes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <queue>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/routing/instructions.hpp"
#include "routegraph/routing/planner.hpp"

namespace routegraph::routing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

model::Graph reference(const std::string& name) {
  return io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/" + name);
}

// Textbook node-based Dijkstra on the physical corridors (one-way ones forwards only), written
// from the Graph alone: shortest metres from `source` to every node id.
std::map<std::string, double> plain_dijkstra(const model::Graph& graph, const std::string& source, double min_width = 0) {
  std::map<std::string, std::vector<std::pair<std::string, double>>> out;
  for (const auto& c : graph.corridors) {
    if (c.width && *c.width < min_width) continue;
    const double length = model::corridor_length(graph, c);
    out[c.from].push_back({c.to, length});
    if (!c.oneway) out[c.to].push_back({c.from, length});
  }
  std::map<std::string, double> dist;
  for (const auto& n : graph.nodes) dist[n.id] = kInf;
  using Item = std::pair<double, std::string>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[source] = 0;
  open.push({0, source});
  while (!open.empty()) {
    auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    for (const auto& [m, l] : out[n])
      if (d + l < dist[m]) open.push({dist[m] = d + l, m});
  }
  return dist;
}

// Turn-penalised costs by repeated relaxation over (arrived on corridor) states until nothing
// changes (Bellman-Ford): independent of the planner's queue and heuristic.
std::vector<double> relaxed_costs(const model::Topology& t, model::NodeIndex source, double penalty) {
  std::vector<double> cost(t.corridors().size(), kInf);
  for (auto o : t.corridors_out_of(source)) cost[o] = t.corridor(o).length;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& j : t.junctions()) {
      if (cost[j.in] == kInf) continue;
      const double c = cost[j.in] + penalty * std::abs(j.angle_deg) + t.corridor(j.out).length;
      if (c < cost[j.out] - 1e-12) cost[j.out] = c, changed = true;
    }
  }
  std::vector<double> best(t.node_count(), kInf);
  best[source] = 0;
  for (model::DirectedIndex d = 0; d < cost.size(); ++d) best[t.corridor(d).to] = std::min(best[t.corridor(d).to], cost[d]);
  return best;
}

void expect_connected(const model::Topology& t, const Route& route) {
  for (std::size_t i = 1; i < route.steps.size(); ++i)
    ASSERT_EQ(t.corridor(route.steps[i - 1].corridor).to, t.corridor(route.steps[i].corridor).from);
  if (route.from.is_node() && !route.steps.empty()) ASSERT_EQ(t.corridor(route.steps.front().corridor).from, route.from.node);
  if (route.to.is_node() && !route.steps.empty()) ASSERT_EQ(t.corridor(route.steps.back().corridor).to, route.to.node);
}

class EveryPair : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPair, EqualsIndependentDijkstra) {
  const auto graph = reference(GetParam());
  const model::Topology t(graph);
  const Planner astar(graph, t);
  RouteOptions plain;
  plain.use_heuristic = false;
  const Planner dijkstra(graph, t, plain);
  EXPECT_GT(astar.heuristic_scale(), 0.0);
  std::size_t pairs = 0;
  for (const auto& a : graph.nodes) {
    const auto expected = plain_dijkstra(graph, a.id);
    for (const auto& b : graph.nodes) {
      const auto route = astar.plan(Place::at_node(*t.find_node(a.id)), Place::at_node(*t.find_node(b.id)));
      const auto check = dijkstra.plan(Place::at_node(*t.find_node(a.id)), Place::at_node(*t.find_node(b.id)));
      if (expected.at(b.id) == kInf) {
        EXPECT_FALSE(route) << a.id << " -> " << b.id;
        continue;
      }
      ASSERT_TRUE(route) << a.id << " -> " << b.id;
      ASSERT_TRUE(check);
      EXPECT_NEAR(route->length_m, expected.at(b.id), 1e-6) << a.id << " -> " << b.id;
      EXPECT_NEAR(check->length_m, expected.at(b.id), 1e-6);
      expect_connected(t, *route);
      ++pairs;
    }
  }
  EXPECT_EQ(pairs, graph.nodes.size() * graph.nodes.size());  // every reference graph is connected
}

TEST_P(EveryPair, TurnPenaltyEqualsRelaxation) {
  const auto graph = reference(GetParam());
  const model::Topology t(graph);
  RouteOptions options;
  options.turn_penalty_m_per_deg = 0.1;
  const Planner planner(graph, t, options);
  for (model::NodeIndex a = 0; a < t.node_count(); ++a) {
    const auto expected = relaxed_costs(t, a, 0.1);
    for (model::NodeIndex b = 0; b < t.node_count(); ++b) {
      const auto route = planner.plan(Place::at_node(a), Place::at_node(b));
      ASSERT_TRUE(route);
      EXPECT_NEAR(route->cost, expected[b], 1e-6) << t.node_id(a) << " -> " << t.node_id(b);
      double turns = 0;
      for (std::size_t i = 1; i < route->steps.size(); ++i) turns += std::abs(route->steps[i].turn_deg);
      EXPECT_NEAR(route->cost, route->length_m + 0.1 * turns, 1e-6);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ReferenceGraphs, EveryPair,
                         ::testing::Values("campus.rgx", "office-floor.rgx", "symmetric-wing.rgx"),
                         [](const auto& info) { return info.param.substr(0, info.param.find_first_of("-.")); });

std::vector<std::string> corridor_ids(const model::Topology& t, const Route& route) {
  std::vector<std::string> ids;
  for (const auto& s : route.steps) ids.push_back(t.corridor(s.corridor).id);
  return ids;
}

TEST(Planner, OfficeOneWayPassageOnlyNorthbound) {
  const auto graph = reference("office-floor.rgx");
  const model::Topology t(graph);
  const Planner planner(graph, t);
  const auto north = planner.plan(Place::at_node(*t.find_node("hall-mid")), Place::at_node(*t.find_node("north-mid")));
  ASSERT_TRUE(north);
  EXPECT_EQ(corridor_ids(t, *north), std::vector<std::string>{"hall-mid-north-mid"});
  EXPECT_NEAR(north->length_m, std::hypot(4.0, 18.5), 1e-9);
  const auto south = planner.plan(Place::at_node(*t.find_node("north-mid")), Place::at_node(*t.find_node("hall-mid")));
  ASSERT_TRUE(south);
  for (const auto& id : corridor_ids(t, *south)) EXPECT_NE(id.substr(0, 18), "hall-mid-north-mid");
  EXPECT_GT(south->length_m, north->length_m + 10.0);
}

TEST(Planner, MinWidthExcludesTheNarrowPassageAndCanMakeAGoalUnreachable) {
  const auto graph = reference("office-floor.rgx");
  const model::Topology t(graph);
  RouteOptions wide;
  wide.min_width_m = 1.6;  // the kitchen passage and the print room corridor are 1.5 m
  const Planner planner(graph, t, wide);
  const auto north = planner.plan(Place::at_node(*t.find_node("hall-mid")), Place::at_node(*t.find_node("north-mid")));
  ASSERT_TRUE(north);
  for (const auto& s : north->steps) EXPECT_GE(*t.corridor(s.corridor).width, 1.6);
  EXPECT_NEAR(north->length_m, plain_dijkstra(graph, "hall-mid", 1.6).at("north-mid"), 1e-9);
  EXPECT_FALSE(planner.plan(Place::at_node(*t.find_node("lobby")), Place::at_node(*t.find_node("print"))));
}

TEST(Planner, AvoidNodesAndCorridorsAndRejectUnknownIds) {
  const auto graph = reference("office-floor.rgx");
  const model::Topology t(graph);
  RouteOptions options;
  options.avoid = {"hall-mid-north-mid"};
  const Planner planner(graph, t, options);
  const auto north = planner.plan(Place::at_node(*t.find_node("hall-mid")), Place::at_node(*t.find_node("north-mid")));
  ASSERT_TRUE(north);
  EXPECT_GT(north->steps.size(), 1u);
  options.avoid = {"hall-e", "north-w"};  // cuts the floor: the lab side from the north hall
  const Planner cut(graph, t, options);
  EXPECT_FALSE(cut.plan(Place::at_node(*t.find_node("lab")), Place::at_node(*t.find_node("meeting"))));
  options.avoid = {"no-such-thing"};
  EXPECT_THROW(Planner(graph, t, options), InputError);
}

TEST(Planner, PointsOnCorridorsAndSnapping) {
  const auto graph = reference("office-floor.rgx");
  const model::Topology t(graph);
  const Planner planner(graph, t);
  // Halfway along the main hall (hall-w (6,1) -> hall-mid (41.5,-1.5)), 1 m off the line.
  const auto snapped = planner.snap({23.75, 0.75});
  ASSERT_TRUE(snapped);
  EXPECT_EQ(t.corridor(snapped->corridor).id, "hall-w-hall-mid");
  const double half = std::hypot(35.5, 2.5) / 2;
  EXPECT_NEAR(snapped->offset, half, 0.1);
  Place from = Place::on_corridor(snapped->corridor, snapped->offset);
  const auto to_mid = planner.plan(from, Place::at_node(*t.find_node("hall-mid")));
  ASSERT_TRUE(to_mid);
  EXPECT_NEAR(to_mid->length_m, std::hypot(35.5, 2.5) - snapped->offset, 1e-9);
  const auto to_w = planner.plan(from, Place::at_node(*t.find_node("hall-w")));
  ASSERT_TRUE(to_w);
  EXPECT_EQ(corridor_ids(t, *to_w), std::vector<std::string>{"hall-w-hall-mid~"});
  EXPECT_EQ(to_w->steps[0].turn_deg, 180.0);  // turns around first
  // Goal further along the same corridor: one partial step.
  const auto along = planner.plan(from, Place::on_corridor(snapped->corridor, snapped->offset + 5));
  ASSERT_TRUE(along);
  ASSERT_EQ(along->steps.size(), 1u);
  EXPECT_NEAR(along->length_m, 5.0, 1e-9);
}

TEST(Planner, NoHeuristicWhenMeasuredLengthsAreShorterThanTheGeometry) {
  auto graph = reference("office-floor.rgx");
  graph.find_corridor("hall-w-hall-mid")->measured_length = 0.0;
  const model::Topology t(graph);
  const Planner planner(graph, t);
  EXPECT_EQ(planner.heuristic_scale(), 0.0);
  const auto route = planner.plan(Place::at_node(*t.find_node("lobby")), Place::at_node(*t.find_node("hall-mid")));
  ASSERT_TRUE(route);
  EXPECT_NEAR(route->length_m, plain_dijkstra(graph, "lobby").at("hall-mid"), 1e-9);
}

TEST(Instructions, DecisionPointsOnlyWithTurnsAndStraights) {
  const auto graph = reference("office-floor.rgx");
  const model::Topology t(graph);
  const Planner planner(graph, t);
  const auto route = planner.plan(Place::at_node(*t.find_node("lobby")), Place::at_node(*t.find_node("lab")));
  ASSERT_TRUE(route);
  const auto steps = instructions(planner, *route);
  ASSERT_GE(steps.size(), 3u);
  EXPECT_EQ(steps.front().action, Action::depart);
  EXPECT_EQ(steps.front().text, "start at node lobby into corridor lobby-hall-w");
  EXPECT_EQ(steps.back().action, Action::arrive);
  EXPECT_EQ(steps.back().what, "arrive at node lab");
  double at = 0;
  for (const auto& s : steps) {
    EXPECT_GE(s.at_m, at);
    at = s.at_m;
    if (s.action == Action::turn) EXPECT_GE(std::abs(s.angle_deg), 30.0);  // no lifts on this floor
    if (s.action == Action::turn || s.action == Action::straight)
      EXPECT_TRUE(is_decision_point(t, route->steps[s.step - 1].corridor));
  }
  EXPECT_NEAR(steps.back().at_m, route->length_m, 1e-9);
}

TEST(Instructions, VerticalLinkBetweenLevels) {
  // Two floors joined by a lift: nodes carry levels (the model's Node::level), the lift corridor
  // joins different levels.
  model::Graph g;
  const auto node = [&](std::string id, double x, double y, std::string level) {
    g.nodes.push_back({std::move(id), std::nullopt, model::Vec2(x, y), std::move(level)});
  };
  node("a", 0, 0, "0");
  node("lift0", 10, 0, "0");
  node("side", 10, 10, "0");
  node("lift2", 10, 0.5, "2");
  node("b", 10, -20, "2");
  node("c", 20, 0.5, "2");
  g.corridors = {{"a-lift0", "a", "lift0"}, {"lift0-side", "lift0", "side"}, {"L1", "lift0", "lift2"},
                 {"lift2-b", "lift2", "b"}, {"lift2-c", "lift2", "c"}};
  g.corridors[2].measured_length = 4.0;
  const model::Topology t(g);
  RouteOptions options;
  options.turn_penalty_m_per_deg = 1.0;
  const Planner planner(g, t, options);
  EXPECT_TRUE(planner.vertical(*t.find_corridor("L1")));
  EXPECT_FALSE(planner.vertical(*t.find_corridor("a-lift0")));
  const auto route = planner.plan(Place::at_node(*t.find_node("a")), Place::at_node(*t.find_node("b")));
  ASSERT_TRUE(route);
  EXPECT_EQ(corridor_ids(t, *route), (std::vector<std::string>{"a-lift0", "L1", "lift2-b"}));
  EXPECT_NEAR(route->cost, route->length_m, 1e-9);  // no turn penalty into or out of the lift
  EXPECT_NEAR(route->length_m, 10 + 4 + 20.5, 1e-9);
  const auto steps = instructions(planner, *route);
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_EQ(steps[1].action, Action::vertical);
  EXPECT_EQ(steps[1].text, "after 10 m, take corridor L1 to level 2");
  EXPECT_EQ(steps[2].what, "go into corridor lift2-b");  // out of the lift: no angle
  EXPECT_EQ(steps[3].what, "arrive at node b");
}

TEST(Instructions, DeclaredVerticalLinkNamesItsKindAndShaft) {
  // The same building, but the stairs join nodes without levels: only Corridor::vertical says
  // that it is a vertical link (no turn penalty, one instruction naming the kind and shaft).
  model::Graph g;
  g.nodes = {{"a", std::nullopt, model::Vec2(0, 0), std::nullopt},
             {"foot", std::nullopt, model::Vec2(10, 0), std::nullopt},
             {"head", std::nullopt, model::Vec2(10, 5), std::nullopt},
             {"b", std::nullopt, model::Vec2(0, 5), std::nullopt}};
  g.corridors = {{"a-foot", "a", "foot"}, {"S1", "foot", "head"}, {"head-b", "head", "b"}};
  const model::Topology plain(g);
  RouteOptions options;
  options.turn_penalty_m_per_deg = 1.0;
  EXPECT_FALSE(Planner(g, plain, options).vertical(*plain.find_corridor("S1")));
  g.corridors[1].vertical = model::VerticalLink{model::VerticalKind::stairs, "S1"};
  const model::Topology t(g);
  const Planner planner(g, t, options);
  ASSERT_TRUE(planner.vertical(*t.find_corridor("S1~")));
  ASSERT_NE(planner.vertical_link(*t.find_corridor("S1")), nullptr);
  const auto route = planner.plan(Place::at_node(*t.find_node("a")), Place::at_node(*t.find_node("b")));
  ASSERT_TRUE(route);
  EXPECT_NEAR(route->cost, route->length_m, 1e-9) << "no turn penalty at a declared stair";
  const auto steps = instructions(planner, *route);
  ASSERT_GE(steps.size(), 2u);
  EXPECT_EQ(steps[1].action, Action::vertical);
  EXPECT_EQ(steps[1].what, "take the stairs S1") << "its far end has no level to name";
}

}  // namespace
}  // namespace routegraph::routing
