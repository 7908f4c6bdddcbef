// The levels.* checks on a small three-level building (lift L1 at (0, 0), stairs S1 at
// (40, 20) from level 0 to 1), built in code: clean as built, then one defect at a time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "graphs.hpp"

using namespace testgraphs;
using routegraph::model::VerticalKind;
using routegraph::model::VerticalLink;
using routegraph::validation::Severity;
using testing::HasSubstr;

namespace {

Corridor link(std::string id, std::string from, std::string to, VerticalKind kind, std::string shaft) {
  Corridor c = corridor(std::move(id), std::move(from), std::move(to));
  c.vertical = VerticalLink{kind, std::move(shaft)};
  c.measured_length = 4.0;
  return c;
}

// Levels "0", "1", "2" at 0, 4, 8 m: per level a 40 x 20 m loop; lift L1 at (0, 0) through
// all three, stairs S1 at (40, 20) from level 0 to level 1.
Graph building() {
  Graph g;
  g.levels = {{"0", 0.0, std::nullopt}, {"1", 4.0, std::nullopt}, {"2", 8.0, std::nullopt}};
  for (const std::string level : {"0", "1", "2"}) {
    g.nodes.push_back(node("sw" + level, 0, 0, level));
    g.nodes.push_back(node("se" + level, 40, 0, level));
    g.nodes.push_back(node("ne" + level, 40, 20, level));
    g.nodes.push_back(node("nw" + level, 0, 20, level));
    const char* ring[] = {"sw", "se", "ne", "nw"};
    for (int k = 0; k < 4; ++k)
      g.corridors.push_back(corridor(std::string(ring[k]) + "-" + ring[(k + 1) % 4] + "-" + level, ring[k] + level,
                                     ring[(k + 1) % 4] + level));
  }
  g.corridors.push_back(link("L1-01", "sw0", "sw1", VerticalKind::lift, "L1"));
  g.corridors.push_back(link("L1-12", "sw1", "sw2", VerticalKind::lift, "L1"));
  g.corridors.push_back(link("S1", "ne0", "ne1", VerticalKind::stairs, "S1"));
  return g;
}

}  // namespace

TEST(LevelChecks, TheBuildingIsCleanAndItsStackedNodesAreNotCoincident) {
  const auto all = issues(building(), "");
  for (const auto& issue : all)
    EXPECT_NE(issue.severity, Severity::error) << issue.check_id << " " << issue.element_id << ": " << issue.message;
  EXPECT_TRUE(issues(building(), "levels.*").empty());
  EXPECT_TRUE(issues(building(), "node.coincident").empty()) << "floors on top of each other";
  EXPECT_TRUE(issues(building(), "corridor.length_invalid").empty()) << "a lift is a point in the plan";
  // The same nodes on one level are coincident.
  Graph flat = building();
  for (auto& n : flat.nodes) n.level.reset();
  EXPECT_FALSE(issues(flat, "node.coincident").empty());
}

TEST(LevelChecks, VerticalLinkWithinOneLevel) {
  Graph g = building();
  g.corridors.push_back(link("bad-lift", "sw0", "ne0", VerticalKind::lift, ""));
  auto list = issues(g, "levels.vertical_same_level");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "bad-lift");
  EXPECT_EQ(list[0].severity, Severity::error);
  EXPECT_THAT(list[0].message, HasSubstr("same level '0'"));
  g = building();
  g.nodes[0].level.reset();  // sw0
  list = issues(g, "levels.vertical_same_level");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].severity, Severity::warning);
  EXPECT_THAT(list[0].message, HasSubstr("'sw0' that has no level"));
}

TEST(LevelChecks, LiftMisalignedAcrossLevels) {
  Graph g = building();
  g.find_node("sw2")->position = {0.08, 0.0};  // within 0.1 m: fine
  EXPECT_TRUE(issues(g, "levels.lift_misaligned").empty());
  g.find_node("sw2")->position = {0.3, 0.0};
  const auto list = issues(g, "levels.lift_misaligned");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "sw0");
  EXPECT_THAT(list[0].members, testing::ElementsAre("sw0", "sw1", "sw2"));
  EXPECT_THAT(list[0].message, HasSubstr("lift L1"));
  EXPECT_THAT(list[0].message, HasSubstr("0.3 m apart"));
  // Stairs may run sideways.
  g = building();
  g.find_node("ne1")->position = {35, 20};
  EXPECT_TRUE(issues(g, "levels.lift_misaligned").empty());
}

TEST(LevelChecks, UnreachableAndEmptyLevels) {
  Graph g = building();
  g.corridors.erase(g.corridors.begin() + 13);  // L1-12: level 2 is cut off
  auto list = issues(g, "levels.unreachable_level");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "2");
  EXPECT_THAT(list[0].message, HasSubstr("cannot be reached from level '0'"));
  g = building();
  g.levels.push_back({"roof", 12.0, std::nullopt});
  list = issues(g, "levels.unreachable_level");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0].element_id, "roof");
  EXPECT_THAT(list[0].message, HasSubstr("no node"));
}

TEST(LevelChecks, UndeclaredLevel) {
  Graph g = building();
  g.find_node("nw2")->level = "3";
  g.find_node("ne2")->level = "3";
  auto list = issues(g, "levels.undeclared_level");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_THAT(list[0].members, testing::ElementsAre("ne2", "nw2"));
  EXPECT_THAT(list[0].message, HasSubstr("level '3' is not declared"));
  g.levels.clear();  // levels as free text: nothing to compare with
  EXPECT_TRUE(issues(g, "levels.undeclared_level").empty());
}
