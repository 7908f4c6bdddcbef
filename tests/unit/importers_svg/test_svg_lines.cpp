// read_svg_lines: scale (given, data-length-m, missing), y flip, per-shape attributes,
// geo-referencing by two control points, and a drawing that builds to a known graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/importers/svg/svg_lines.hpp"
#include "routegraph/validation/validate.hpp"
#include "svg_fixture.hpp"

namespace routegraph {
namespace {

using importers::read_svg_lines;
using importers::SvgLineOptions;
using importers::SvgLines;
using model::Vec2;
using svg_test::near;
using svg_test::svg;
using svg_test::write_svg;

std::filesystem::path file_of(const std::string& body, const std::string& root = "") {
  return write_svg(std::string("lines-") + ::testing::UnitTest::GetInstance()->current_test_info()->name(), svg(body, root));
}

SvgLines lines_of(const std::string& body, const SvgLineOptions& options = {}) {
  return read_svg_lines(file_of(body), options);
}

SvgLineOptions scale(double metres_per_unit) {
  SvgLineOptions options;
  options.scale_m_per_unit = metres_per_unit;
  return options;
}

TEST(SvgLines, GivenScaleAndYFlip) {
  const SvgLines out = lines_of(R"~(<line id="hall" x1="0" y1="0" x2="100" y2="50"/>)~", scale(0.1));
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_EQ(out.lines[0].id, "svg:line#hall");
  EXPECT_TRUE(near(out.lines[0].points[1], {10, -5}));  // y down -> y north
  EXPECT_EQ(out.scale_from, "--scale");
  EXPECT_FALSE(out.origin);
}

TEST(SvgLines, ScaleFromDataLengthM) {
  const SvgLines out = lines_of(R"~(
    <g transform="scale(2)"><line id="ruler" x2="50" data-length-m="25"/></g>
    <path d="M 0 0 h 30 v 40"/>)~");
  EXPECT_DOUBLE_EQ(out.scale_m_per_unit, 0.25);  // 25 m over 100 drawn units (after the scale(2))
  EXPECT_EQ(out.scale_from, "data-length-m on line#ruler");
  ASSERT_EQ(out.lines.size(), 2u);
  EXPECT_EQ(out.lines[1].id, "svg:path#2");  // no id: 1-based index among the shapes
  EXPECT_TRUE(near(out.lines[1].points.back(), {7.5, -10}));
  // A second mark disagreeing by more than 1 % is an error naming it.
  try {
    lines_of(R"~(<line x2="100" data-length-m="10"/><line id="b" x2="100" data-length-m="11"/>)~");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line#b"), std::string::npos) << e.what();
  }
  EXPECT_THROW(lines_of(R"~(<line x2="100" data-length-m="-3"/>)~"), InputError);
}

TEST(SvgLines, MissingScaleIsAnInputErrorNamingTheFile) {
  const auto path = file_of(R"~(<line x2="100"/>)~");
  try {
    read_svg_lines(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_EQ(e.message(), "no scale: give --scale or mark an element with data-length-m");
  }
}

TEST(SvgLines, AttributesOwnThenInherited) {
  const SvgLines out = lines_of(R"~(
    <g data-level="1" data-width-m="2.5" data-name="Wing">
      <polyline id="a" points="0,0 10,0" data-oneway="true"><title>Main hall</title></polyline>
      <line id="b" x1="0" y1="0" x2="0" y2="10" data-oneway="-1" data-level="2" data-width-m="1.2"/>
      <rect id="loop" x="20" y="0" width="10" height="10"/>
      <line id="scalebar" x2="5" data-centreline="false"/>
    </g>
    <path id="p" d="M0 0 L 1 0 M 5 5 L 6 5"/>)~", scale(1.0));
  ASSERT_EQ(out.lines.size(), 5u);
  const auto& a = out.lines[0];
  EXPECT_TRUE(a.oneway);
  EXPECT_EQ(a.level, "1");
  EXPECT_EQ(a.width, 2.5);
  EXPECT_EQ(a.name, "Main hall");  // <title> before data-name
  const auto& b = out.lines[1];
  EXPECT_TRUE(b.oneway);
  EXPECT_TRUE(near(b.points.front(), {0, -10}));  // -1: reversed, one-way against the drawing
  EXPECT_EQ(b.level, "2");
  EXPECT_EQ(b.width, 1.2);
  EXPECT_EQ(b.name, "Wing");
  const auto& loop = out.lines[2];
  EXPECT_EQ(loop.points.size(), 5u);  // closed: first point repeated
  EXPECT_TRUE(near(loop.points.front(), loop.points.back()));
  EXPECT_FALSE(loop.oneway);
  EXPECT_EQ(out.lines[3].id, "svg:path#p");
  EXPECT_EQ(out.lines[4].id, "svg:path#p/2");
  EXPECT_THROW(lines_of(R"~(<line x2="1" data-oneway="sometimes"/>)~", scale(1)), InputError);
  EXPECT_THROW(lines_of(R"~(<line x2="1" data-width-m="wide"/>)~", scale(1)), InputError);
  EXPECT_THROW(lines_of(R"~(<line x2="1" data-centreline="false"/>)~", scale(1)), InputError);  // nothing left
  EXPECT_THROW(lines_of(R"~(<line x2="1"/>)~", scale(-1)), ContractError);
}

TEST(SvgLines, GeoReferencedByTwoControlPoints) {
  // A drawing at 0.05 m per unit, turned 30 degrees, placed somewhere in Austin. The true
  // geodetic positions of drawing points come from a reference frame at the first one.
  const model::GeoOrigin origin{30.3863, -97.7285, 0.0};
  const geo::LocalFrame truth(origin);
  const double metres_per_unit = 0.05, turn = 30.0 * std::numbers::pi / 180.0;
  const Vec2 anchor(100, 200);
  auto true_geo = [&](const Vec2& svg_point) {
    const Vec2 flipped(svg_point.x() - anchor.x(), -(svg_point.y() - anchor.y()));
    const Vec2 local(metres_per_unit * (std::cos(turn) * flipped.x() - std::sin(turn) * flipped.y()),
                     metres_per_unit * (std::sin(turn) * flipped.x() + std::cos(turn) * flipped.y()));
    return truth.to_geo(local);
  };
  SvgLineOptions options;
  for (const Vec2& p : {anchor, Vec2(2100, 900)}) {
    const geo::GeoPoint g = true_geo(p);
    options.control_points.push_back({p, g.lat, g.lon});
  }
  const SvgLines out = lines_of(R"~(<line x1="100" y1="200" x2="1500" y2="-300"/><line x1="-400" y1="1000" x2="0" y2="0"/>)~", options);
  ASSERT_TRUE(out.origin);
  EXPECT_NEAR(out.scale_m_per_unit, metres_per_unit, 1e-5);
  EXPECT_NEAR(out.rotation_deg, 30.0, 0.01);
  EXPECT_EQ(out.scale_from, "control points");
  const geo::LocalFrame frame(*out.origin);
  auto error_m = [&](const Vec2& local, const Vec2& svg_point) {
    const geo::GeoPoint expected = true_geo(svg_point);
    return (frame.to_local_xy(expected.lat, expected.lon) - local).norm();
  };
  EXPECT_LT(error_m(out.lines[0].points[0], {100, 200}), 0.01);
  EXPECT_LT(error_m(out.lines[0].points[1], {1500, -300}), 0.01);
  EXPECT_LT(error_m(out.lines[1].points[0], {-400, 1000}), 0.01);
  EXPECT_LT(error_m(out.lines[1].points[1], {0, 0}), 0.01);
  // Round trip through lat/lon: local -> geo -> local.
  const geo::GeoPoint g = frame.to_geo(out.lines[0].points[1]);
  EXPECT_LT((frame.to_local_xy(g.lat, g.lon) - out.lines[0].points[1]).norm(), 0.01);

  options.control_points.pop_back();
  EXPECT_THROW(lines_of(R"~(<line x2="1"/>)~", options), ContractError);
}

TEST(SvgLines, CentreLinesBuildTheExpectedGraph) {
  // A T of two corridors drawn at 1 unit = 0.1 m: a 40 m hall and a 20 m branch meeting
  // at its middle, plus a branch with a right-angle bend.
  const SvgLines out = lines_of(R"~(
    <line id="hall" x1="0" y1="0" x2="400" y2="0" data-width-m="2"/>
    <path id="branch" d="M 200 0 v 200"/>
    <polyline id="bent" points="400,0 400,100 500,100"/>)~", scale(0.1));
  const model::Graph graph = importers::build_graph(out.lines).graph;
  // Nodes: hall ends (0,0), (40,0), the junction (20,0), the branch end (20,-20), the bend
  // (40,-10) and the bent end (50,-10).
  EXPECT_EQ(graph.nodes.size(), 6u);
  EXPECT_EQ(graph.corridors.size(), 5u);
  auto has_node_at = [&](const Vec2& p) {
    return std::any_of(graph.nodes.begin(), graph.nodes.end(),
                       [&](const model::Node& n) { return (n.position - p).norm() < 1e-6; });
  };
  for (const Vec2& p : {Vec2(0, 0), Vec2(20, 0), Vec2(40, 0), Vec2(20, -20), Vec2(40, -10), Vec2(50, -10)})
    EXPECT_TRUE(has_node_at(p)) << p.transpose();
  double total = 0;
  for (const auto& c : graph.corridors) total += model::corridor_length(graph, c);
  EXPECT_NEAR(total, 40 + 20 + 10 + 10, 1e-6);
  EXPECT_FALSE(validation::validate(graph).has_errors());
}

}  // namespace
}  // namespace routegraph
