// read_svg_shapes: element kinds, transforms, nesting, path commands, curve flattening,
// viewBox mapping and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "routegraph/error.hpp"
#include "routegraph/importers/svg/svg_shapes.hpp"
#include "svg_fixture.hpp"

namespace routegraph {
namespace {

using importers::read_svg_shapes;
using importers::SvgDrawing;
using model::Vec2;
using svg_test::near;
using svg_test::svg;
using svg_test::write_svg;

SvgDrawing shapes_of(const std::string& body, const std::string& root = "", double tolerance = 0.1) {
  return read_svg_shapes(write_svg(::testing::UnitTest::GetInstance()->current_test_info()->name(), svg(body, root)),
                         {tolerance});
}

// One shape's points, or fails the test.
std::vector<Vec2> only_points(const SvgDrawing& drawing) {
  EXPECT_EQ(drawing.shapes.size(), 1u);
  return drawing.shapes.empty() ? std::vector<Vec2>{} : drawing.shapes.front().points;
}

TEST(SvgShapes, EveryElementKind) {
  const SvgDrawing d = shapes_of(R"~(
    <line id="a" x1="0" y1="0" x2="10" y2="0"/>
    <polyline points="0,0 5,5 10,0"/>
    <polygon id="tri" points="0 0 4 0 0 3"/>
    <rect x="1" y="2" width="3" height="4"/>
    <path id="p" d="M 0 0 L 2 0 2 2"/>
    <circle cx="0" cy="0" r="5"/>)~");
  ASSERT_EQ(d.shapes.size(), 5u);
  EXPECT_EQ(d.shapes[0].tag, "line");
  EXPECT_EQ(d.shapes[0].id, "a");
  EXPECT_EQ(d.shapes[0].points, (std::vector<Vec2>{{0, 0}, {10, 0}}));
  EXPECT_FALSE(d.shapes[0].closed);
  EXPECT_EQ(d.shapes[1].tag, "polyline");
  EXPECT_EQ(d.shapes[1].index, 2u);
  EXPECT_EQ(d.shapes[1].points.size(), 3u);
  EXPECT_EQ(d.shapes[2].tag, "polygon");
  EXPECT_TRUE(d.shapes[2].closed);
  EXPECT_EQ(d.shapes[2].points, (std::vector<Vec2>{{0, 0}, {4, 0}, {0, 3}}));
  EXPECT_EQ(d.shapes[3].tag, "rect");
  EXPECT_TRUE(d.shapes[3].closed);
  EXPECT_EQ(d.shapes[3].points, (std::vector<Vec2>{{1, 2}, {4, 2}, {4, 6}, {1, 6}}));
  EXPECT_EQ(d.shapes[4].tag, "path");
  // Implicit lineto after moveto: "2 2" continues the L.
  EXPECT_EQ(d.shapes[4].points, (std::vector<Vec2>{{0, 0}, {2, 0}, {2, 2}}));
}

// Circles and ellipses only when asked for (wall plans: pillars); flattened within the
// tolerance, closed, transformed like any shape; a negative radius is an error.
TEST(SvgShapes, CirclesAndEllipsesWhenAskedFor) {
  const std::string body = R"~(
    <circle id="pillar" cx="10" cy="20" r="5"/>
    <ellipse cx="0" cy="0" rx="4" ry="2" transform="translate(100 0)"/>
    <ellipse cx="0" cy="0" ry="3"/>
    <circle cx="1" cy="1" r="0"/>)~";
  const std::string file = write_svg("CirclesAndEllipsesWhenAskedFor", svg(body));
  EXPECT_TRUE(read_svg_shapes(file, {0.01}).shapes.empty());
  const SvgDrawing d = read_svg_shapes(file, {.flatten_tolerance = 0.01, .circles = true});
  ASSERT_EQ(d.shapes.size(), 3u);  // r = 0 is not rendered
  EXPECT_EQ(d.shapes[0].tag, "circle");
  EXPECT_EQ(d.shapes[0].id, "pillar");
  EXPECT_TRUE(d.shapes[0].closed);
  EXPECT_GT(d.shapes[0].points.size(), 16u);
  for (const Vec2& p : d.shapes[0].points) EXPECT_NEAR((p - Vec2(10, 20)).norm(), 5.0, 0.011);
  EXPECT_EQ(d.shapes[1].tag, "ellipse");
  for (const Vec2& p : d.shapes[1].points) {
    const double u = (p.x() - 100) / 4, v = p.y() / 2;
    EXPECT_NEAR(u * u + v * v, 1.0, 0.02);
  }
  for (const Vec2& p : d.shapes[2].points) EXPECT_NEAR(p.norm(), 3.0, 0.011);  // rx takes ry's value
  const std::string bad = write_svg("NegativeRadius", svg(R"(<circle cx="1" cy="1" r="-2"/>)"));
  EXPECT_THROW(read_svg_shapes(bad, {.flatten_tolerance = 0.1, .circles = true}), InputError);
}

TEST(SvgShapes, EachTransformKind) {
  struct Case {
    const char* transform;
    Vec2 image_of_1_0;
  };
  const double s = std::sqrt(0.5);
  const Case cases[] = {
      {"translate(3)", {4, 0}},
      {"translate(3, 4)", {4, 4}},
      {"scale(2)", {2, 0}},
      {"scale(2 3)", {2, 0}},
      {"rotate(90)", {0, 1}},
      {"rotate(90 1 1)", {2, 1}},
      {"rotate(45)", {s, s}},
      {"skewX(45)", {1, 0}},
      {"skewY(45)", {1, 1}},
      {"matrix(1 2 3 4 5 6)", {6, 8}},
      {"translate(10,0) scale(2)", {12, 0}},  // list: the right-most applies first
      {"scale(2),translate(10,0)", {22, 0}},
  };
  for (const Case& c : cases) {
    const auto points = only_points(shapes_of(std::string("<line x1='0' y1='1' x2='1' y2='0' transform='") +
                                              c.transform + "'/>"));
    ASSERT_EQ(points.size(), 2u) << c.transform;
    EXPECT_TRUE(near(points[1], c.image_of_1_0, 1e-12)) << c.transform;
  }
  // (0, 1) under skewX(45) moves right by 1.
  EXPECT_TRUE(near(only_points(shapes_of("<line x1='0' y1='1' x2='1' y2='0' transform='skewX(45)'/>"))[0], {1, 1}, 1e-12));
}

TEST(SvgShapes, NestedGroupsApplyOutermostLast) {
  const auto d = shapes_of(R"~(
    <g transform="translate(100 0)" data-level="2">
      <g transform="scale(10)">
        <line x1="0" y1="0" x2="1" y2="1" transform="rotate(90)"/>
      </g>
    </g>)~");
  const auto points = only_points(d);
  EXPECT_TRUE(near(points[0], {100, 0}));
  EXPECT_TRUE(near(points[1], {90, 10}, 1e-12));  // rotate: (-1, 1), scale: (-10, 10), translate
  EXPECT_EQ(d.shapes[0].inherited.at("data-level"), "2");
}

TEST(SvgShapes, RelativePathCommandsAndSubpaths) {
  const auto d = shapes_of(R"~(<path id="p" d="m 10 10 l 5 0 h 5 v 5 z m 0 20 l 1 1 1-1 L 0 0 H 3 V 4"/>)~");
  ASSERT_EQ(d.shapes.size(), 2u);
  EXPECT_EQ(d.shapes[0].points, (std::vector<Vec2>{{10, 10}, {15, 10}, {20, 10}, {20, 15}}));
  EXPECT_TRUE(d.shapes[0].closed);
  EXPECT_EQ(d.shapes[0].subpath, 0u);
  // After z the current point is the subpath start (10, 10).
  EXPECT_EQ(d.shapes[1].points, (std::vector<Vec2>{{10, 30}, {11, 31}, {12, 30}, {0, 0}, {3, 0}, {3, 4}}));
  EXPECT_EQ(d.shapes[1].subpath, 1u);
  EXPECT_FALSE(d.shapes[1].closed);
  // The compact grammar: "1.5.5" is 1.5 then .5; "-1-2" is -1 then -2.
  EXPECT_EQ(only_points(shapes_of(R"~(<path d="M1.5.5l-1-2"/>)~")), (std::vector<Vec2>{{1.5, 0.5}, {0.5, -1.5}}));
}

// Distance from p to a parametric curve on [0, 1]: the nearest of many samples, refined by a
// ternary search around it.
template <class Curve>
double distance_to_curve(const Vec2& p, Curve curve) {
  constexpr int samples = 2000;
  int best = 0;
  for (int k = 1; k <= samples; ++k)
    if ((curve(double(k) / samples) - p).norm() < (curve(double(best) / samples) - p).norm()) best = k;
  double lo = std::max(0.0, (best - 1.0) / samples), hi = std::min(1.0, (best + 1.0) / samples);
  for (int i = 0; i < 100; ++i) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if ((curve(a) - p).norm() < (curve(b) - p).norm()) hi = b;
    else lo = a;
  }
  return (curve((lo + hi) / 2) - p).norm();
}

TEST(SvgShapes, CubicAndQuadraticFlattenedWithinTolerance) {
  const Vec2 p0(0, 0), p1(0, 50), p2(100, 50), p3(100, 0);
  auto cubic = [&](double t) {
    const double u = 1 - t;
    return Vec2(u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3);
  };
  for (double tolerance : {1.0, 0.1, 0.01}) {
    const auto points = only_points(shapes_of(R"~(<path d="M0 0 C 0 50 100 50 100 0"/>)~", "", tolerance));
    EXPECT_TRUE(near(points.back(), p3));
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      EXPECT_LT(distance_to_curve(points[k], cubic), 1e-9);  // vertices on the curve
      EXPECT_LE(distance_to_curve((points[k] + points[k + 1]) / 2, cubic), tolerance * 1.001);
    }
    if (tolerance == 0.01) EXPECT_GT(points.size(), 50u);
  }
  // Relative cubic, smooth S reflecting the control point, Q and smooth T.
  const auto s = only_points(shapes_of(R"~(<path d="M0 0 c 0 50 100 50 100 0 s 100 -50 100 0"/>)~", "", 0.01));
  EXPECT_TRUE(near(s.back(), {200, 0}));
  // The S part mirrors the C part: its lowest point is at y = -37.5 (x = 150).
  double lowest = 0;
  for (const Vec2& p : s) lowest = std::min(lowest, p.y());
  EXPECT_NEAR(lowest, -37.5, 0.02);
  const auto q = only_points(shapes_of(R"~(<path d="M0 0 Q 10 10 20 0 T 40 0"/>)~", "", 0.001));
  bool reaches_reflected_apex = false;  // T's control point is (30, -10): apex (30, -5)
  for (const Vec2& p : q) reaches_reflected_apex |= (p - Vec2(30, -5)).norm() < 0.01;
  EXPECT_TRUE(reaches_reflected_apex);
}

TEST(SvgShapes, ArcsFollowTheEndpointParametrisation) {
  // Half circle of radius 10 from (0,0) to (20,0), sweep-flag 1 (positive-angle direction,
  // angle pi -> 2 pi): through (10, -10), the upper side on screen as browsers draw it.
  const auto half = only_points(shapes_of(R"~(<path d="M0 0 A 10 10 0 0 1 20 0"/>)~", "", 0.01));
  for (const Vec2& p : half) EXPECT_NEAR((p - Vec2(10, 0)).norm(), 10.0, 1e-9);
  for (std::size_t k = 0; k + 1 < half.size(); ++k)
    EXPECT_GE(((half[k] + half[k + 1]) / 2 - Vec2(10, 0)).norm(), 10.0 - 0.01);
  double highest_half = INFINITY;
  for (const Vec2& p : half) highest_half = std::min(highest_half, p.y());
  EXPECT_NEAR(highest_half, -10.0, 0.01);
  // Large-arc flag with radii too small: scaled up to the half circle (F.6.6).
  const auto scaled = only_points(shapes_of(R"~(<path d="M0 0 a 1 1 0 1 0 20 0"/>)~", "", 0.01));
  for (const Vec2& p : scaled) EXPECT_NEAR((p - Vec2(10, 0)).norm(), 10.0, 1e-9);
  double deepest = -INFINITY;
  for (const Vec2& p : scaled) deepest = std::max(deepest, p.y());
  EXPECT_NEAR(deepest, 10.0, 0.01);  // sweep 0: the other side
  // Quarter of a rotated ellipse under a scale: tolerance holds in root units.
  const auto quarter = only_points(
      shapes_of(R"~(<g transform="scale(3)"><path d="M 10 0 A 10 5 0 0 1 0 5"/></g>)~", "", 0.05));
  for (const Vec2& p : quarter) EXPECT_NEAR(std::pow(p.x() / 30, 2) + std::pow(p.y() / 15, 2), 1.0, 1e-9);
  EXPECT_TRUE(near(quarter.back(), {0, 15}));
  // Rounded rect corners are arcs too.
  const auto rounded = only_points(shapes_of(R"~(<rect width="10" height="10" rx="2"/>)~", "", 0.01));
  EXPECT_GT(rounded.size(), 8u);
  for (const Vec2& p : rounded) EXPECT_TRUE(p.x() >= -1e-9 && p.x() <= 10 + 1e-9 && p.y() >= -1e-9 && p.y() <= 10 + 1e-9);
}

TEST(SvgShapes, ViewBoxMapsToTheViewport) {
  auto first_end = [](const SvgDrawing& d) { return only_points(d).at(1); };
  EXPECT_TRUE(near(first_end(shapes_of("<line x1='0' y1='0' x2='100' y2='50'/>",
                                       "width='200' height='100' viewBox='0 0 100 50'")), {200, 100}));
  EXPECT_TRUE(near(first_end(shapes_of("<line x1='10' y1='10' x2='110' y2='60'/>",
                                       "width='200' height='100' viewBox='10 10 100 50'")), {200, 100}));
  // Millimetres: 96 px per inch.
  EXPECT_TRUE(near(first_end(shapes_of("<line x1='0' y1='0' x2='100' y2='0'/>",
                                       "width='100mm' height='50mm' viewBox='0 0 100 50'")), {100 * 96 / 25.4, 0}, 1e-9));
  // Only a width: the height follows the viewBox's aspect ratio.
  EXPECT_TRUE(near(first_end(shapes_of("<line x1='0' y1='0' x2='100' y2='50'/>", "width='50' viewBox='0 0 100 50'")),
                   {50, 25}));
  // Neither: viewBox units stay.
  EXPECT_TRUE(near(first_end(shapes_of("<line x1='0' y1='0' x2='100' y2='50'/>", "viewBox='0 0 100 50'")), {100, 50}));
  // xMidYMid meet centres the smaller scale; none stretches.
  EXPECT_TRUE(near(first_end(shapes_of("<line x1='0' y1='0' x2='100' y2='100'/>",
                                       "width='300' height='100' viewBox='0 0 100 100'")), {200, 100}));
  EXPECT_TRUE(near(first_end(shapes_of("<line x1='0' y1='0' x2='100' y2='100'/>",
                                       "width='300' height='100' viewBox='0 0 100 100' preserveAspectRatio='none'")),
                   {300, 100}));
  const auto d = shapes_of("<line x1='0' y1='0' x2='1' y2='0'/>", "width='300' height='100' viewBox='0 0 100 100'");
  EXPECT_EQ(d.viewport_width, 300);
  EXPECT_EQ(d.viewport_height, 100);
}

TEST(SvgShapes, HiddenDefinitionsAreNotShapes) {
  const auto d = shapes_of(R"~(<defs><path id="x" d="M0 0 L 1 1"/></defs><line x2="1"><title>Hall</title></line>
    <g style="fill: red; display: none"><line x2="2"/></g><line x2="3" display="none"/>)~");
  ASSERT_EQ(d.shapes.size(), 1u);
  EXPECT_EQ(d.shapes[0].title, "Hall");
}

std::string error_of(const std::string& body, const std::string& root = "") {
  try {
    shapes_of(body, root);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SvgShapes, BadInputNamesFileElementAndToken) {
  const std::string bad_token = error_of(R"~(<path id="hall" d="M 0 0 L 10 x"/>)~");
  EXPECT_NE(bad_token.find("routegraph-svg-test-"), std::string::npos) << bad_token;
  EXPECT_NE(bad_token.find("path#hall"), std::string::npos) << bad_token;
  EXPECT_NE(bad_token.find("'x'"), std::string::npos) << bad_token;
  EXPECT_NE(error_of(R"~(<path d="M 0 0 K 1 1"/>)~").find("unknown path command at 'K"), std::string::npos);
  EXPECT_NE(error_of(R"~(<path d="L 1 1"/>)~").find("must start with a moveto"), std::string::npos);
  EXPECT_NE(error_of(R"~(<path d="M 0 0 A 1 1 0 2 0 1 1"/>)~").find("arc flag"), std::string::npos);
  EXPECT_NE(error_of(R"~(<path d="M 0 0 L 1e999 1"/>)~").find("out of range"), std::string::npos);
  EXPECT_NE(error_of(R"~(<line x2="nan"/>)~").find("line#1"), std::string::npos);
  EXPECT_NE(error_of(R"~(<line x2="1" transform="scale(1e300) scale(1e300)"/>)~").find("not finite"), std::string::npos);
  EXPECT_NE(error_of(R"~(<line x2="1" transform="wobble(2)"/>)~").find("unknown transform"), std::string::npos);
  EXPECT_NE(error_of(R"~(<polyline points="0 0 1"/>)~").find("odd number"), std::string::npos);
  EXPECT_NE(error_of(R"~(<line x2="1">)~").find("routegraph-svg-test-"), std::string::npos);  // malformed XML
  EXPECT_NE(error_of("<line/>", "viewBox='0 0 0 10'").find("viewBox"), std::string::npos);
  const auto path = write_svg("not-svg", "<html/>");
  EXPECT_THROW(read_svg_shapes(path), InputError);
  EXPECT_THROW(read_svg_shapes("/nonexistent/plan.svg"), InputError);
  EXPECT_THROW(read_svg_shapes(path, {0.0}), ContractError);
}

}  // namespace
}  // namespace routegraph
