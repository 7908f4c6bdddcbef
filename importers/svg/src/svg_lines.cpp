// Centre lines from SVG shapes: the scale (given, from data-length-m or from control points),
// the y flip, optional geo-referencing and the per-shape attributes.
#include "routegraph/importers/svg_lines.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <complex>
#include <numbers>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;

std::string shape_label(const SvgShape& shape) {
  std::string label = shape.tag + "#" + (shape.id.empty() ? std::to_string(shape.index) : shape.id);
  if (shape.subpath > 0) label += "/" + std::to_string(shape.subpath + 1);
  return label;
}

/// The shape's own attribute, else the nearest enclosing group's.
const std::string* attribute(const SvgShape& shape, const std::string& name) {
  if (auto it = shape.attributes.find(name); it != shape.attributes.end()) return &it->second;
  if (auto it = shape.inherited.find(name); it != shape.inherited.end()) return &it->second;
  return nullptr;
}

std::optional<double> parse_plain_number(std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

double outline_length(const SvgShape& shape) {
  double length = model::polyline_length(shape.points);
  if (shape.closed && shape.points.size() > 1) length += (shape.points.back() - shape.points.front()).norm();
  return length;
}

/// Drawing (root user units, y down) -> local metres: local = z * (x, -y) + t, z complex.
struct Placement {
  std::complex<double> z{1.0, 0.0};
  std::complex<double> t{0.0, 0.0};
  Vec2 apply(const Vec2& p) const {
    const std::complex<double> local = z * std::complex<double>(p.x(), -p.y()) + t;
    return {local.real(), local.imag()};
  }
};

class LineMaker {
 public:
  LineMaker(const SvgDrawing& drawing, const std::string& source, const SvgLineOptions& options)
      : drawing_(drawing), source_(source), options_(options) {}

  SvgLines make() {
    SvgLines out;
    const Placement placement = place(out);
    for (const SvgShape& shape : drawing_.shapes) {
      const std::string* role = attribute(shape, "data-centreline");
      if (role && *role == "false") continue;
      out.lines.push_back(line_of(shape, placement));
    }
    if (out.lines.empty())
      throw InputError(source_, "no centre lines: no line, polyline, polygon, rect or path is drawn");
    return out;
  }

 private:
  [[noreturn]] void fail(const SvgShape& shape, const std::string& message) const {
    throw InputError(source_, shape.line, shape_label(shape), message);
  }

  double positive_metres(const SvgShape& shape, const char* name, const std::string& text) const {
    const auto value = parse_plain_number(text);
    if (!value || *value <= 0) fail(shape, std::string(name) + " must be a positive number of metres, not '" + text + "'");
    return *value;
  }

  Placement place(SvgLines& out) const {
    Placement placement;
    const auto& control = options_.control_points;
    if (control.size() == 2) {
      const model::GeoOrigin origin{control[0].lat, control[0].lon, 0.0};
      const geo::LocalFrame frame(origin);  // checks the first lat/lon
      if (!geo::is_valid_latlon(control[1].lat, control[1].lon))
        throw ContractError("SVG control point 2: lat/lon out of range");
      const Vec2 second = frame.to_local_xy(control[1].lat, control[1].lon);
      const std::complex<double> q1(control[0].svg.x(), -control[0].svg.y());
      const std::complex<double> q2(control[1].svg.x(), -control[1].svg.y());
      if (q1 == q2) throw ContractError("SVG control points are at the same drawing position");
      if (second.norm() < 1e-6) throw ContractError("SVG control points are at the same geodetic position");
      placement.z = std::complex<double>(second.x(), second.y()) / (q2 - q1);
      placement.t = -placement.z * q1;
      out.origin = origin;
      out.scale_m_per_unit = std::abs(placement.z);
      out.rotation_deg = std::arg(placement.z) * 180.0 / std::numbers::pi;
      out.scale_from = "control points";
      return placement;
    }
    if (options_.scale_m_per_unit) {
      out.scale_m_per_unit = *options_.scale_m_per_unit;
      out.scale_from = "--scale";
    } else {
      scale_from_marked_lengths(out);
    }
    placement.z = out.scale_m_per_unit;
    return placement;
  }

  // Every element with data-length-m gives the metres of its drawn outline (all subpaths).
  void scale_from_marked_lengths(SvgLines& out) const {
    std::optional<double> scale;
    std::string first;
    for (std::size_t k = 0; k < drawing_.shapes.size(); ++k) {
      const SvgShape& shape = drawing_.shapes[k];
      const auto marked = shape.attributes.find("data-length-m");
      if (marked == shape.attributes.end() || shape.subpath != 0) continue;
      const double metres = positive_metres(shape, "data-length-m", marked->second);
      double drawn = 0.0;
      for (std::size_t j = k; j < drawing_.shapes.size() && drawing_.shapes[j].index == shape.index; ++j)
        drawn += outline_length(drawing_.shapes[j]);
      if (!(drawn > 0)) fail(shape, "data-length-m on an element of zero drawn length");
      const double this_scale = metres / drawn;
      if (!scale) {
        scale = this_scale;
        first = shape_label(shape);
      } else if (std::abs(this_scale - *scale) > 0.01 * *scale) {
        fail(shape, "data-length-m gives " + std::to_string(this_scale) + " m per unit, but " + first + " gives " +
                        std::to_string(*scale) + " (more than 1 % apart)");
      }
    }
    if (!scale) throw InputError(source_, "no scale: give --scale or mark an element with data-length-m");
    out.scale_m_per_unit = *scale;
    out.scale_from = "data-length-m on " + first;
  }

  SourceLine line_of(const SvgShape& shape, const Placement& placement) const {
    SourceLine line;
    line.id = "svg:" + shape_label(shape);
    for (const Vec2& p : shape.points) line.points.push_back(placement.apply(p));
    if (shape.closed && !line.points.empty()) line.points.push_back(line.points.front());
    if (const std::string* width = attribute(shape, "data-width-m"))
      line.width = positive_metres(shape, "data-width-m", *width);
    if (const std::string* oneway = attribute(shape, "data-oneway")) {
      const std::string& v = *oneway;
      if (v == "true" || v == "yes" || v == "1") {
        line.oneway = true;
      } else if (v == "-1" || v == "reverse") {
        line.oneway = true;
        std::reverse(line.points.begin(), line.points.end());
      } else if (!(v == "false" || v == "no" || v == "0")) {
        fail(shape, "data-oneway must be true, false, yes, no, 1, 0, -1 or reverse, not '" + v + "'");
      }
    }
    if (const std::string* level = attribute(shape, "data-level")) line.level = *level;
    if (shape.title && !shape.title->empty()) {
      line.name = *shape.title;
    } else if (const std::string* name = attribute(shape, "data-name")) {
      line.name = *name;
    }
    return line;
  }

  const SvgDrawing& drawing_;
  const std::string& source_;
  const SvgLineOptions& options_;
};

void check_options(const SvgLineOptions& options) {
  if (options.scale_m_per_unit && !(*options.scale_m_per_unit > 0 && std::isfinite(*options.scale_m_per_unit)))
    throw ContractError("SvgLineOptions::scale_m_per_unit must be > 0 and finite");
  if (!options.control_points.empty() && options.control_points.size() != 2)
    throw ContractError("SvgLineOptions::control_points: give none or exactly 2, not " +
                        std::to_string(options.control_points.size()));
}

}  // namespace

SvgLines svg_lines_from_shapes(const SvgDrawing& drawing, const std::string& source, const SvgLineOptions& options) {
  check_options(options);
  return LineMaker(drawing, source, options).make();
}

SvgLines read_svg_lines(const std::filesystem::path& path, const SvgLineOptions& options) {
  check_options(options);
  return svg_lines_from_shapes(read_svg_shapes(path, options.read), path.string(), options);
}

}  // namespace routegraph::importers
