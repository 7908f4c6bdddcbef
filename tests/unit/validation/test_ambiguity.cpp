#include <algorithm>
#include <set>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graphs.hpp"
#include "routegraph/error.hpp"
#include "routegraph/model/topology.hpp"
#include "routegraph/validation/ambiguity.hpp"
#include "routegraph/validation/validate.hpp"

using namespace testgraphs;
using routegraph::model::Topology;
using routegraph::validation::AmbiguityOptions;
using routegraph::validation::analyse_ambiguity;

namespace {
// A central corridor L1-R1 with a wing at each end; the right wing is the left one turned by
// 180 degrees about the centre (its mirror image through the centre point), so every corner
// sequence on one side has a twin on the other.
Graph symmetric_wings() {
  Graph g;
  g.nodes = {node("L2", -20, 0), node("L1", -10, 0), node("Lu", -10, 8),
             node("R1", 10, 0),  node("R2", 20, 0),  node("Rd", 10, -8)};
  g.corridors = {corridor("L2L1", "L2", "L1"), corridor("L1Lu", "L1", "Lu"), corridor("L1R1", "L1", "R1"),
                 corridor("R1R2", "R1", "R2"), corridor("R1Rd", "R1", "Rd")};
  return g;
}

// The same with the right wing bent and shortened: no corner looks like another.
Graph asymmetric_wings() {
  Graph g = symmetric_wings();
  g.find_node("R2")->position = {24, 6};
  g.find_node("Rd")->position = {14, -4};
  return g;
}

// A one-way loop of four corners: corners 0 and 2 look alike (about 155 degrees left, 25 m)
// but come after corners that differ in length (6.3 m vs 8.2 m): unique after 2 corners.
Graph one_way_quadrilateral() {
  Graph g;
  g.nodes = {node("v0", -12, -2), node("v1", 12, -6), node("v2", 20, -4), node("v3", -6, 0)};
  for (int i = 0; i < 4; ++i) {
    const std::string from = "v" + std::to_string(i), to = "v" + std::to_string((i + 1) % 4);
    Corridor c = corridor(from + to, from, to);
    c.oneway = true;
    g.corridors.push_back(c);
  }
  return g;
}

// Per-junction values picked out by junction label, in the order of `labels`.
template <typename T>
std::vector<T> by_label(const Topology& t, const std::vector<T>& values, const std::vector<std::string>& labels) {
  std::vector<T> out;
  for (const std::string& label : labels)
    for (std::size_t j = 0; j < t.junction_count(); ++j)
      if (t.junction_label(static_cast<routegraph::model::JunctionIndex>(j)) == label) out.push_back(values[j]);
  return out;
}
}  // namespace

TEST(Ambiguity, SymmetricWingsAreNeverUnique) {
  const Topology t(symmetric_wings());
  const auto result = analyse_ambiguity(t);
  ASSERT_EQ(result.junctions, 12u);  // 6 at each of L1 and R1
  EXPECT_THAT(result.unique_after, testing::ElementsAre(0u, 0u, 0u));
  for (std::size_t j = 0; j < result.junctions; ++j) {
    EXPECT_EQ(result.corners_needed[j], 0) << t.junction_label(static_cast<std::uint32_t>(j));
    EXPECT_GE(result.confusable_with[j], 1u);
  }
  EXPECT_EQ(result.crowded, 0u);
}

TEST(Ambiguity, AsymmetricWingsAreUniqueAfterOneOrTwoCorners) {
  const Topology t(asymmetric_wings());
  const auto result = analyse_ambiguity(t);
  ASSERT_EQ(result.junctions, 12u);
  EXPECT_EQ(result.unique_after.back(), result.junctions);
  for (std::size_t j = 0; j < result.junctions; ++j) {
    EXPECT_GE(result.corners_needed[j], 1);
    EXPECT_LE(result.corners_needed[j], 2);
    EXPECT_EQ(result.confusable_with[j], 0u);
  }
}

TEST(Ambiguity, PredecessorsSeparateLookalikeCorners) {
  const Topology t(one_way_quadrilateral());
  const auto result = analyse_ambiguity(t);
  ASSERT_EQ(result.junctions, 4u);
  EXPECT_THAT(result.unique_after, testing::ElementsAre(2u, 4u, 4u));
  EXPECT_THAT(by_label(t, result.corners_needed, {"v3>v0>v1", "v0>v1>v2", "v1>v2>v3", "v2>v3>v0"}),
              testing::ElementsAre(2, 1, 2, 1));
  AmbiguityOptions one_corner;
  one_corner.max_corners = 1;
  const auto short_result = analyse_ambiguity(t, one_corner);
  EXPECT_THAT(short_result.unique_after, testing::ElementsAre(2u));
  EXPECT_THAT(by_label(t, short_result.confusable_with, {"v3>v0>v1", "v0>v1>v2"}), testing::ElementsAre(1u, 0u));
}

TEST(Ambiguity, TolerancesDecideWhatMatches) {
  const Topology t(one_way_quadrilateral());
  AmbiguityOptions strict;
  strict.length_tolerance_ratio = 0.05;  // 24.3 m vs 26.3 m no longer match
  EXPECT_THAT(analyse_ambiguity(t, strict).unique_after, testing::ElementsAre(4u, 4u, 4u));
  AmbiguityOptions loose;
  loose.length_tolerance_ratio = 0.5;  // 6.3 m vs 8.2 m match too: never unique
  EXPECT_THAT(analyse_ambiguity(t, loose).unique_after, testing::ElementsAre(0u, 0u, 0u));
}

TEST(Ambiguity, CrowdedJunctionsAreCountedAsNotUnique) {
  const Topology t(one_way_quadrilateral());
  AmbiguityOptions options;
  options.max_candidates = 0;  // every junction with any candidate besides itself is crowded
  const auto result = analyse_ambiguity(t, options);
  EXPECT_EQ(result.crowded, 4u);  // the two lookalike pairs share signature cells
  EXPECT_THAT(result.unique_after, testing::ElementsAre(0u, 0u, 0u));
}

TEST(Ambiguity, RejectsZeroCorners) {
  AmbiguityOptions options;
  options.max_corners = 0;
  EXPECT_THROW(analyse_ambiguity(Topology(symmetric_wings()), options), routegraph::ContractError);
}

TEST(Ambiguity, ChecksReportGroupsAndSummary) {
  const auto list = issues(symmetric_wings(), "ambiguity.*");
  ASSERT_GE(list.size(), 2u);
  ASSERT_LT(list.size(), 13u);  // fewer issues than the 12 confused junctions: one per group
  std::set<std::string> members;
  for (std::size_t i = 0; i + 1 < list.size(); ++i) {
    EXPECT_EQ(list[i].check_id, "ambiguity.indistinguishable");
    ASSERT_FALSE(list[i].members.empty());
    EXPECT_EQ(list[i].element_id, list[i].members.front());
    EXPECT_THAT(list[i].element_id, testing::MatchesRegex("[A-Za-z0-9]+>[A-Za-z0-9]+>[A-Za-z0-9]+"));
    EXPECT_THAT(list[i].message, testing::HasSubstr("still confused after 3 corners"));
    for (const auto& m : list[i].members) EXPECT_TRUE(members.insert(m).second) << m << " in two groups";
  }
  EXPECT_EQ(members.size(), 12u);  // every confused junction in exactly one group
  EXPECT_EQ(list.back().check_id, "ambiguity.summary");
  EXPECT_EQ(list.back().element_id, "");
  EXPECT_THAT(list.back().message, testing::StartsWith("unique after 1/2/3 corners: 0/0/0 of 12 junctions; 12 not unique in "));

  const auto clean = issues(asymmetric_wings(), "ambiguity.*");
  ASSERT_EQ(clean.size(), 1u);
  EXPECT_THAT(clean[0].message, testing::HasSubstr("/12/12 of 12 junctions"));
}

TEST(Ambiguity, GroupsPartitionTheConfusedJunctions) {
  const auto result = analyse_ambiguity(Topology(symmetric_wings()));
  std::size_t total = 0;
  for (const auto& group : result.groups) {
    ASSERT_FALSE(group.members.empty());
    EXPECT_TRUE(std::is_sorted(group.members.begin(), group.members.end()));
    EXPECT_LE(group.min_angle_deg, group.max_angle_deg);
    EXPECT_LE(group.min_length, group.max_length);
    for (auto j : group.members) EXPECT_EQ(result.corners_needed[j], 0);
    total += group.members.size();
  }
  EXPECT_EQ(total, 12u);
}

// validate() hands the ambiguity checks' analysis to its caller, so that a summary does not
// need a second analysis; without those checks there is none.
TEST(Ambiguity, ReportCarriesTheChecksAnalysis) {
  const Graph g = symmetric_wings();
  const auto with = routegraph::validation::validate(g, "ambiguity.*");
  ASSERT_TRUE(with.ambiguity);
  EXPECT_EQ(with.ambiguity->junctions, analyse_ambiguity(Topology(g)).junctions);
  EXPECT_THAT(with.ambiguity->unique_after, testing::ElementsAre(0u, 0u, 0u));
  const auto without = routegraph::validation::validate(g, "topology.*");
  EXPECT_FALSE(without.ambiguity);
}

// The signature cells are counting-sorted when their keys are few and comparison-sorted
// otherwise (ambiguity.cpp, sort_entries). A tail with a 1e-300 m corridor spreads the length
// cells over about 4,300 values (19 angle cells x 4,300 keys > 4 x junctions + 1,024): the
// comparison sort; the wings alone use the counting sort. The wings' results must not change.
TEST(Ambiguity, BothSortsOfTheSignatureCellsAgree) {
  const Graph wings = symmetric_wings();
  Graph with_tail = wings;
  with_tail.nodes.push_back(node("t0", 500, 500));
  with_tail.nodes.push_back(node("t1", 0, 0));
  with_tail.nodes.push_back(node("t2", 1e-300, 0));
  with_tail.corridors.push_back(corridor("t0t1", "t0", "t1"));
  with_tail.corridors.push_back(corridor("t1t2", "t1", "t2"));
  const Topology a(wings), b(with_tail);
  const auto ra = analyse_ambiguity(a), rb = analyse_ambiguity(b);
  std::vector<std::string> labels;
  for (std::size_t j = 0; j < a.junction_count(); ++j) labels.push_back(a.junction_label(static_cast<routegraph::model::JunctionIndex>(j)));
  EXPECT_EQ(by_label(a, ra.corners_needed, labels), by_label(b, rb.corners_needed, labels));
  EXPECT_EQ(by_label(a, ra.confusable_with, labels), by_label(b, rb.confusable_with, labels));
  const auto group_labels = [](const Topology& t, const routegraph::validation::AmbiguityResult& r) {
    std::set<std::vector<std::string>> groups;
    for (const auto& group : r.groups) {
      std::vector<std::string> members;
      for (auto j : group.members)
        if (t.junction_label(j)[0] != 't') members.push_back(t.junction_label(j));
      if (!members.empty()) groups.insert(members);
    }
    return groups;
  };
  EXPECT_EQ(group_labels(a, ra), group_labels(b, rb));
  EXPECT_FALSE(ra.groups.empty());
}

// validate --json lists every member of a group; the text output does not, and asks for none
// (Options::group_members = false): the same issues, members left empty.
TEST(Ambiguity, GroupMembersCanBeLeftOut) {
  const Graph g = symmetric_wings();
  routegraph::validation::Options without;
  without.group_members = false;
  const auto full = routegraph::validation::validate(g, "", {});
  const auto bare = routegraph::validation::validate(g, "", without);
  ASSERT_EQ(full.issues.size(), bare.issues.size());
  std::size_t groups = 0;
  for (std::size_t i = 0; i < full.issues.size(); ++i) {
    EXPECT_EQ(full.issues[i].check_id, bare.issues[i].check_id);
    EXPECT_EQ(full.issues[i].element_id, bare.issues[i].element_id);
    EXPECT_EQ(full.issues[i].message, bare.issues[i].message);
    EXPECT_TRUE(bare.issues[i].members.empty());
    if (full.issues[i].check_id == "ambiguity.indistinguishable") {
      ++groups;
      ASSERT_FALSE(full.issues[i].members.empty());
      EXPECT_EQ(full.issues[i].members.front(), full.issues[i].element_id);
    }
  }
  EXPECT_GT(groups, 0u);
}
