// Outlines from drawing commands: transform to root user units, flatten curves to the
// tolerance, and the SVG path data interpreter on top.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

#include "routegraph/model/planar.hpp"
#include "svg_geometry.hpp"

namespace routegraph::importers::svg_detail {
namespace {

constexpr int max_subdivision_depth = 20;  // 2^20 pieces: beyond any drawing's need

}  // namespace

void OutlineBuilder::emit(const Vec2& root_point) {
  if (outline_.points.empty() || outline_.points.back() != root_point) outline_.points.push_back(root_point);
}

void OutlineBuilder::end_outline() {
  if (outline_.closed && outline_.points.size() > 1 && outline_.points.back() == outline_.points.front())
    outline_.points.pop_back();
  if (outline_.points.size() >= 2) done_.push_back(std::move(outline_));
  outline_ = Outline{};
  open_ = false;
}

void OutlineBuilder::move_to(const Vec2& p) {
  if (open_) end_outline();
  current_ = start_ = p;
  open_ = true;
  emit(to_root_.apply(p));
}

void OutlineBuilder::ensure_open() {
  // A drawing command after closepath starts a new subpath at the closed one's start (SVG 8.3.3).
  if (!open_) move_to(current_);
}

void OutlineBuilder::line_to(const Vec2& p) {
  ensure_open();
  emit(to_root_.apply(p));
  current_ = p;
}

void OutlineBuilder::flatten_cubic(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, int depth) {
  // The curve lies in the hull of its control points: if they are within tolerance of the
  // chord, so is the curve.
  if (depth >= max_subdivision_depth ||
      std::max(model::segment_distance(p1, p0, p3), model::segment_distance(p2, p0, p3)) <= tolerance_) {
    emit(p3);
    return;
  }
  const Vec2 p01 = (p0 + p1) / 2, p12 = (p1 + p2) / 2, p23 = (p2 + p3) / 2;
  const Vec2 p012 = (p01 + p12) / 2, p123 = (p12 + p23) / 2, mid = (p012 + p123) / 2;
  flatten_cubic(p0, p01, p012, mid, depth + 1);
  flatten_cubic(mid, p123, p23, p3, depth + 1);
}

void OutlineBuilder::cubic_to(const Vec2& c1, const Vec2& c2, const Vec2& p) {
  ensure_open();
  // Affine maps carry Bezier curves to Bezier curves: flatten in root units.
  flatten_cubic(to_root_.apply(current_), to_root_.apply(c1), to_root_.apply(c2), to_root_.apply(p), 0);
  current_ = p;
}

void OutlineBuilder::quad_to(const Vec2& c, const Vec2& p) {
  // Degree elevation: the same curve as a cubic.
  cubic_to(current_ + 2.0 / 3.0 * (c - current_), p + 2.0 / 3.0 * (c - p), p);
}

void OutlineBuilder::arc_to(double rx, double ry, double rotation_deg, bool large_arc, bool sweep, const Vec2& p) {
  ensure_open();
  const Vec2 p0 = current_;
  if (p0 == p) return;  // F.6.2: an arc to the current point is omitted
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0.0 || ry == 0.0) {  // F.6.2: zero radius means a straight line
    line_to(p);
    return;
  }
  const double phi = model::deg_to_rad(rotation_deg), cos_phi = std::cos(phi), sin_phi = std::sin(phi);
  // F.6.5 step 1: the midpoint in the ellipse's axes.
  const Vec2 half = (p0 - p) / 2;
  const Vec2 q(cos_phi * half.x() + sin_phi * half.y(), -sin_phi * half.x() + cos_phi * half.y());
  // F.6.6: radii too small to reach are scaled up.
  const double lambda = (q.x() * q.x()) / (rx * rx) + (q.y() * q.y()) / (ry * ry);
  if (lambda > 1.0) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  // Step 2: the centre in the ellipse's axes.
  const double rx2 = rx * rx, ry2 = ry * ry, qx2 = q.x() * q.x(), qy2 = q.y() * q.y();
  double factor = std::sqrt(std::max(0.0, (rx2 * ry2 - rx2 * qy2 - ry2 * qx2) / (rx2 * qy2 + ry2 * qx2)));
  if (large_arc == sweep) factor = -factor;
  const Vec2 centre_q(factor * rx * q.y() / ry, -factor * ry * q.x() / rx);
  // Step 3: the centre in element space.
  const Vec2 mid = (p0 + p) / 2;
  const Vec2 centre(cos_phi * centre_q.x() - sin_phi * centre_q.y() + mid.x(),
                    sin_phi * centre_q.x() + cos_phi * centre_q.y() + mid.y());
  // Step 4: start angle and sweep.
  const Vec2 u((q.x() - centre_q.x()) / rx, (q.y() - centre_q.y()) / ry);
  const Vec2 v((-q.x() - centre_q.x()) / rx, (-q.y() - centre_q.y()) / ry);
  const double theta1 = model::signed_angle(Vec2(1, 0), u);
  double delta = model::signed_angle(u, v);
  if (!sweep && delta > 0) delta -= 2 * std::numbers::pi;
  if (sweep && delta < 0) delta += 2 * std::numbers::pi;
  // Parametric steps of dt keep a circle of radius R within R (1 - cos(dt/2)) of its chords;
  // the ellipse and the transform stretch that by at most max(rx, ry) * max_stretch.
  const double radius = std::max(rx, ry) * to_root_.max_stretch();
  const double ratio = std::clamp(1.0 - tolerance_ / radius, -1.0, 1.0);
  const double step = std::max(2.0 * std::acos(ratio), 1e-4);
  const int pieces = std::clamp(static_cast<int>(std::ceil(std::abs(delta) / step)), 1, 1 << 16);
  for (int k = 1; k < pieces; ++k) {
    const double t = theta1 + delta * k / pieces;
    const Vec2 e(rx * std::cos(t), ry * std::sin(t));
    emit(to_root_.apply(Vec2(cos_phi * e.x() - sin_phi * e.y() + centre.x(),
                             sin_phi * e.x() + cos_phi * e.y() + centre.y())));
  }
  emit(to_root_.apply(p));  // exactly the endpoint, not a rounded one
  current_ = p;
}

void OutlineBuilder::close() {
  if (!open_) return;
  outline_.closed = true;
  end_outline();
  current_ = start_;
}

std::vector<Outline> OutlineBuilder::finish() {
  if (open_) end_outline();
  return std::move(done_);
}

void trace_path_data(std::string_view data, OutlineBuilder& builder) {
  Scanner in(data);
  char command = 0;
  Vec2 last_control(0, 0);   // reflected by S/s and T/t
  char last_command = 0;
  in.skip_separators();
  while (!in.at_end()) {
    if (std::isalpha(static_cast<unsigned char>(in.peek()))) {
      if (std::string_view("MmLlHhVvZzCcSsQqTtAa").find(in.peek()) == std::string_view::npos)
        in.fail("unknown path command");
      if (command == 0 && in.peek() != 'M' && in.peek() != 'm') in.fail("path data must start with a moveto");
      command = in.take();
      in.skip_separators();
    } else if (command == 0) {
      in.fail("path data must start with a moveto");
    } else if (command == 'Z' || command == 'z') {
      in.fail("number after closepath");
    }  // else: the previous command repeats with new arguments
    const bool relative = std::islower(static_cast<unsigned char>(command));
    const Vec2 base = relative ? builder.current() : Vec2(0, 0);
    auto point = [&]() -> Vec2 {
      const double x = in.number();
      in.skip_separators();
      const double y = in.number();
      in.skip_separators();
      return Vec2(x, y) + base;
    };
    auto scalar = [&] {
      const double value = in.number();
      in.skip_separators();
      return value;
    };
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
    const bool smooth_after_cubic = last_command == 'C' || last_command == 'S';
    const bool smooth_after_quad = last_command == 'Q' || last_command == 'T';
    switch (upper) {
      case 'M':
        builder.move_to(point());
        command = relative ? 'l' : 'L';  // further pairs are linetos
        break;
      case 'L': builder.line_to(point()); break;
      case 'H': {
        const double x = scalar() + (relative ? builder.current().x() : 0.0);
        builder.line_to(Vec2(x, builder.current().y()));
        break;
      }
      case 'V': {
        const double y = scalar() + (relative ? builder.current().y() : 0.0);
        builder.line_to(Vec2(builder.current().x(), y));
        break;
      }
      case 'Z': builder.close(); break;
      case 'C': {
        const Vec2 c1 = point(), c2 = point(), p = point();
        builder.cubic_to(c1, c2, p);
        last_control = c2;
        break;
      }
      case 'S': {
        const Vec2 c1 = smooth_after_cubic ? 2 * builder.current() - last_control : builder.current();
        const Vec2 c2 = point(), p = point();
        builder.cubic_to(c1, c2, p);
        last_control = c2;
        break;
      }
      case 'Q': {
        const Vec2 c = point(), p = point();
        builder.quad_to(c, p);
        last_control = c;
        break;
      }
      case 'T': {
        const Vec2 c = smooth_after_quad ? 2 * builder.current() - last_control : builder.current();
        builder.quad_to(c, point());
        last_control = c;
        break;
      }
      case 'A': {
        const double rx = scalar(), ry = scalar(), rotation = scalar();
        const bool large = in.flag();
        in.skip_separators();
        const bool sweep = in.flag();
        in.skip_separators();
        builder.arc_to(rx, ry, rotation, large, sweep, point());
        break;
      }
    }
    last_command = upper;
  }
}

}  // namespace routegraph::importers::svg_detail
