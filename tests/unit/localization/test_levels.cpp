// LevelLocalizer: the robot localizes on one level, rides a lift (reported, or inferred from
// a stop at the lift node) and continues on the other level's graph from the lift.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "routegraph/error.hpp"
#include "routegraph/localization/levels.hpp"

namespace routegraph::localization {
namespace {

using model::Vec2;

model::Node node(std::string id, double x, double y, std::string level) {
  return {std::move(id), std::nullopt, Vec2(x, y), std::move(level)};
}
model::Corridor corridor(std::string id, std::string from, std::string to) {
  model::Corridor c;
  c.id = std::move(id), c.from = std::move(from), c.to = std::move(to), c.width = 2.0;
  return c;
}

// Level 0: D(50, 10) - C(30, 10) - B(30, 0) - A(0, 0), the lift at A; level 1: the lift at
// A1(0, 0) - E1(-30, 0) - F1(-30, -10) - G1(-50, -10). A lift L1 joins A and A1.
model::Graph two_levels() {
  model::Graph g;
  g.levels = {{"0", 0.0, std::nullopt}, {"1", 4.0, std::nullopt}};
  g.nodes = {node("A", 0, 0, "0"), node("B", 30, 0, "0"), node("C", 30, 10, "0"), node("D", 50, 10, "0"),
             node("A1", 0, 0, "1"), node("E1", -30, 0, "1"), node("F1", -30, -10, "1"), node("G1", -50, -10, "1")};
  g.corridors = {corridor("AB", "A", "B"), corridor("BC", "B", "C"), corridor("CD", "C", "D"),
                 corridor("AE", "A1", "E1"), corridor("EF", "E1", "F1"), corridor("FG", "F1", "G1")};
  model::Corridor lift = corridor("L1-01", "A", "A1");
  lift.vertical = model::VerticalLink{model::VerticalKind::lift, "L1"};
  lift.measured_length = 4.0;
  g.corridors.push_back(lift);
  return g;
}

// Samples at 1 m/s every 0.1 s along the polyline (odometry frame = the graph's), then `stop_s`
// seconds standing at its end.
void drive(std::vector<drives::Sample>& out, const std::vector<Vec2>& points, double stop_s = 0.0) {
  double t = out.empty() ? 0.0 : out.back().t + 0.1;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Vec2 d = points[k + 1] - points[k];
    const double theta = std::atan2(d.y(), d.x());
    const int steps = static_cast<int>(std::round(d.norm() / 0.1));
    for (int i = 0; i < steps; ++i, t += 0.1) {
      const Vec2 p = points[k] + d * (double(i) / steps);
      out.push_back({t, p.x(), p.y(), theta, 1.0, 1.0});
    }
  }
  drives::Sample last = out.back();
  last.x = points.back().x(), last.y = points.back().y();
  for (double s = 0.0; s <= stop_s; s += 0.1, t += 0.1) {
    last.t = t;
    out.push_back(last);
  }
}

std::vector<drives::Sample> upper_leg() {
  std::vector<drives::Sample> samples;
  samples.push_back({1000.0, 0.0, 0.0, M_PI, 1.0, 1.0});
  drive(samples, {{0, 0}, {-30, 0}, {-30, -10}, {-45, -10}});
  return samples;
}

TEST(LevelLocalizer, AStopAtTheLiftCarriesTheRobotToTheOtherLevel) {
  const model::Graph g = two_levels();
  LevelLocalizer localizer(g, "0");
  ASSERT_EQ(localizer.levels(), (std::vector<std::string>{"0", "1"}));
  std::vector<drives::Sample> samples;
  drive(samples, {{50, 10}, {30, 10}, {30, 0}, {0, 0}}, 30.0);
  for (const auto& s : samples) localizer.add(s);
  ASSERT_EQ(localizer.changes().size(), 1u) << "a 30 s stop at the lift node (lift_stop_s 20)";
  EXPECT_TRUE(localizer.changes()[0].inferred);
  EXPECT_EQ(localizer.changes()[0].link, "L1-01");
  EXPECT_EQ(localizer.level(), "1");
  double t = samples.back().t;
  for (auto s : upper_leg()) {
    s.t += t;
    localizer.add(s);
  }
  const auto e = localizer.estimate();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->level, "1");
  EXPECT_LT((e->position - Vec2(-45, -10)).norm(), 3.0) << e->position.transpose();
  EXPECT_GT(e->estimate.confidence, 0.5);
}

TEST(LevelLocalizer, AReportedChangeContinuesFromTheLift) {
  const model::Graph g = two_levels();
  LevelOptions options;
  options.infer_from_stops = false;
  LevelLocalizer localizer(g, "0", options);
  std::vector<drives::Sample> samples;
  drive(samples, {{50, 10}, {30, 10}, {30, 0}, {0, 0}}, 30.0);
  for (const auto& s : samples) localizer.add(s);
  EXPECT_TRUE(localizer.changes().empty()) << "inference off";
  localizer.change_level("1", samples.back().t);
  ASSERT_EQ(localizer.changes().size(), 1u);
  EXPECT_FALSE(localizer.changes()[0].inferred);
  // Restarted at the lift's node on level 1: the belief is on the corridor out of A1.
  const RouteLocalizer* upper = localizer.localizer("1");
  ASSERT_NE(upper, nullptr);
  EXPECT_GT(upper->active_hypotheses(), 0u);
  for (auto s : upper_leg()) {
    s.t += samples.back().t;
    localizer.add(s);
  }
  const auto e = localizer.estimate();
  ASSERT_TRUE(e);
  EXPECT_LT((e->position - Vec2(-45, -10)).norm(), 3.0) << e->position.transpose();
  localizer.change_level("1");  // already there: nothing
  EXPECT_EQ(localizer.changes().size(), 1u);
  EXPECT_THROW(localizer.change_level("7"), ContractError);
  EXPECT_THROW(LevelLocalizer(g, "basement"), ContractError);
}

TEST(LevelLocalizer, ALiftOfThreeLevelsNeedsTheReport) {
  model::Graph g = two_levels();
  g.levels.push_back({"2", 8.0, std::nullopt});
  g.nodes.push_back(node("A2", 0, 0, "2"));
  g.nodes.push_back(node("B2", 0, 30, "2"));
  g.nodes.push_back(node("C2", 10, 30, "2"));
  g.corridors.push_back(corridor("AB2", "A2", "B2"));
  g.corridors.push_back(corridor("BC2", "B2", "C2"));
  model::Corridor lift = corridor("L1-12", "A1", "A2");
  lift.vertical = model::VerticalLink{model::VerticalKind::lift, "L1"};
  lift.measured_length = 4.0;
  g.corridors.push_back(lift);
  LevelLocalizer localizer(g, "0");
  std::vector<drives::Sample> samples;
  drive(samples, {{50, 10}, {30, 10}, {30, 0}, {0, 0}}, 30.0);
  for (const auto& s : samples) localizer.add(s);
  EXPECT_TRUE(localizer.changes().empty()) << "L1 serves levels 1 and 2 from here: a stop does not say which";
  localizer.change_level("2", samples.back().t);
  EXPECT_EQ(localizer.level(), "2");
  EXPECT_EQ(localizer.changes()[0].link, "");  // no link joins 0 and 2 directly: uniform restart
}

TEST(LevelLocalizer, MarkerLinesOfCarmenAndCsvDrives) {
  const auto dir = std::filesystem::temp_directory_path() / "routegraph-level-marks";
  std::filesystem::create_directories(dir);
  {
    std::ofstream carmen(dir / "drive.log");
    carmen << "PARAM robot_front_laser_max 50\nLEVEL 1 1002.5 host 1002.5\nODOM 0 0 0 0 0 0 1003 host 1003\n";
    std::ofstream csv(dir / "drive.csv");
    csv << "t,x,y,theta,left,right\n0,0,0,0,,\n# LEVEL UG1 12.25\n";
    std::ofstream bad(dir / "bad.csv");
    bad << "t,x,y,theta,left,right\n# LEVEL 2 soon\n";
  }
  const auto carmen = read_level_marks(dir / "drive.log");
  ASSERT_EQ(carmen.size(), 1u);
  EXPECT_EQ(carmen[0].level, "1");
  EXPECT_EQ(carmen[0].t, 1002.5);
  EXPECT_EQ(carmen[0].line, 2);
  const auto csv = read_level_marks(dir / "drive.csv");
  ASSERT_EQ(csv.size(), 1u);
  EXPECT_EQ(csv[0].level, "UG1");
  EXPECT_EQ(csv[0].t, 12.25);
  try {
    read_level_marks(dir / "bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'soon'"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace routegraph::localization
