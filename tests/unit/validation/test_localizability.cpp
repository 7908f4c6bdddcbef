// assess_localizability: per-corridor corners needed and the never-unique shares, on small
// graphs with known answers and on the reference graphs.
#include <gtest/gtest.h>

#include <string>

#include "graphs.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/localizability.hpp"

using namespace testgraphs;
using routegraph::model::Topology;
using routegraph::validation::assess_localizability;

namespace {

// A square ring of four equal corridors: every corner looks like every other, forever.
Graph square_ring() {
  Graph g;
  g.nodes = {node("a", 0, 0), node("b", 20, 0), node("c", 20, 20), node("d", 0, 20)};
  g.corridors = {corridor("ab", "a", "b"), corridor("bc", "b", "c"), corridor("cd", "c", "d"), corridor("da", "d", "a")};
  return g;
}

// A hook: a dead end "s", then corners at "a" and "b" of different angles and lengths.
Graph hook() {
  Graph g;
  g.nodes = {node("s", -10, 0), node("a", 0, 0), node("b", 0, 25), node("e", 12, 30)};
  g.corridors = {corridor("sa", "s", "a"), corridor("ab", "a", "b"), corridor("be", "b", "e")};
  return g;
}

int needed_into(const Topology& t, const routegraph::validation::Localizability& l, const std::string& directed_id) {
  return l.corridor_corners_needed.at(*t.find_corridor(directed_id));
}

}  // namespace

TEST(Localizability, ASquareRingCanNeverBeToldApart) {
  const Graph g = square_ring();
  const Topology t(g);
  const auto l = assess_localizability(t);
  EXPECT_EQ(l.ambiguity.junctions, 8u);
  EXPECT_EQ(l.never_unique, 8u);
  EXPECT_DOUBLE_EQ(l.never_unique_share, 1.0);
  EXPECT_DOUBLE_EQ(l.never_unique_length_share, 1.0);
  EXPECT_DOUBLE_EQ(l.mean_corners_needed, 0.0);
  for (int k : l.corridor_corners_needed) EXPECT_EQ(k, 0);
}

TEST(Localizability, AHookIsUniqueAtOnceAndItsDeadEndIsEnteredOnlyByAUTurn) {
  const Graph g = hook();
  const Topology t(g);
  const auto l = assess_localizability(t);
  EXPECT_EQ(l.never_unique, 0u);
  EXPECT_DOUBLE_EQ(l.never_unique_share, 0.0);
  EXPECT_DOUBLE_EQ(l.mean_corners_needed, 1.0);
  EXPECT_EQ(needed_into(t, l, "ab"), 1);   // the left turn at a into 25 m
  EXPECT_EQ(needed_into(t, l, "be"), 1);   // the right turn at b into 13 m
  EXPECT_EQ(needed_into(t, l, "sa"), -1);  // from the dead end: only after a U-turn
  EXPECT_EQ(needed_into(t, l, "ab~"), 1);
}

TEST(Localizability, SymmetricWingsAreHalfAmbiguousAndTheCampusNot) {
  const auto wings = routegraph::io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/symmetric-wing.rgx");
  const Topology tw(wings);
  routegraph::validation::AmbiguityOptions five;
  five.max_corners = 5;
  const auto lw = assess_localizability(tw, five);
  EXPECT_EQ(lw.never_unique, 24u);  // both rings and stems, each with its mirror twin
  EXPECT_DOUBLE_EQ(lw.never_unique_share, 0.5);
  EXPECT_GT(lw.never_unique_length_share, 0.4);
  EXPECT_EQ(needed_into(tw, lw, "west-ring-ne-west-ring-nw"), 0);

  const auto campus = routegraph::io::read_graph(std::string(ROUTEGRAPH_SOURCE_DIR) + "/graphs/campus.rgx");
  const Topology tc(campus);
  const auto lc = assess_localizability(tc, five);
  EXPECT_EQ(lc.never_unique, 0u);
  EXPECT_GT(lc.mean_corners_needed, 1.0);
  EXPECT_LT(lc.mean_corners_needed, 3.0);
}
