// Placing a drawing in local metres: scale from an option, data-length-m or control points.
#include "routegraph/importers/svg/svg_placement.hpp"

#include <charconv>
#include <cmath>

#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"
#include "routegraph/text.hpp"
#include "routegraph/geo/local_frame.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;

double outline_length(const SvgShape& shape) {
  double length = model::polyline_length(shape.points);
  if (shape.closed && shape.points.size() > 1) length += (shape.points.back() - shape.points.front()).norm();
  return length;
}

[[noreturn]] void fail(const std::string& source, const SvgShape& shape, const std::string& message) {
  throw InputError(source, shape.line, svg_shape_label(shape), message);
}

// Every element with data-length-m gives the metres of its drawn outline (all subpaths).
void scale_from_marked_lengths(const SvgDrawing& drawing, const std::string& source, SvgPlacement& out) {
  std::optional<double> scale;
  std::string first;
  for (std::size_t k = 0; k < drawing.shapes.size(); ++k) {
    const SvgShape& shape = drawing.shapes[k];
    const auto marked = shape.attributes.find("data-length-m");
    if (marked == shape.attributes.end() || shape.subpath != 0) continue;
    const auto metres = svg_plain_number(marked->second);
    if (!metres || *metres <= 0)
      fail(source, shape, "data-length-m must be a positive number of metres, not '" + marked->second + "'");
    double drawn = 0.0;
    for (std::size_t j = k; j < drawing.shapes.size() && drawing.shapes[j].index == shape.index; ++j)
      drawn += outline_length(drawing.shapes[j]);
    if (!(drawn > 0)) fail(source, shape, "data-length-m on an element of zero drawn length");
    const double this_scale = *metres / drawn;
    if (!scale) {
      scale = this_scale;
      first = svg_shape_label(shape);
    } else if (std::abs(this_scale - *scale) > 0.01 * *scale) {
      fail(source, shape,
           "data-length-m gives " + std::to_string(this_scale) + " m per unit, but " + first + " gives " +
               std::to_string(*scale) + " (more than 1 % apart)");
    }
  }
  if (!scale) throw InputError(source, "no scale: give --scale or mark an element with data-length-m");
  out.scale_m_per_unit = *scale;
  out.scale_from = "data-length-m on " + first;
}

}  // namespace

std::optional<double> svg_plain_number(std::string_view text) {
  text = text::trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::string svg_shape_label(const SvgShape& shape) {
  std::string label = shape.tag + "#" + (shape.id.empty() ? std::to_string(shape.index) : shape.id);
  if (shape.subpath > 0) label += "/" + std::to_string(shape.subpath + 1);
  return label;
}

const std::string* svg_attribute(const SvgShape& shape, const std::string& name) {
  if (auto it = shape.attributes.find(name); it != shape.attributes.end()) return &it->second;
  if (auto it = shape.inherited.find(name); it != shape.inherited.end()) return &it->second;
  return nullptr;
}

SvgPlacement place_svg_drawing(const SvgDrawing& drawing, const std::string& source,
                               const std::optional<double>& scale_m_per_unit,
                               const std::vector<SvgControlPoint>& control) {
  if (scale_m_per_unit && !(*scale_m_per_unit > 0 && std::isfinite(*scale_m_per_unit)))
    throw ContractError("SVG scale_m_per_unit must be > 0 and finite");
  if (!control.empty() && control.size() != 2)
    throw ContractError("SVG control_points: give none or exactly 2, not " + std::to_string(control.size()));
  SvgPlacement placement;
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
    placement.origin = origin;
    placement.scale_m_per_unit = std::abs(placement.z);
    placement.rotation_deg = model::rad_to_deg(std::arg(placement.z));
    placement.scale_from = "control points";
    return placement;
  }
  if (scale_m_per_unit) {
    placement.scale_m_per_unit = *scale_m_per_unit;
    placement.scale_from = "--scale";
  } else {
    scale_from_marked_lengths(drawing, source, placement);
  }
  placement.z = placement.scale_m_per_unit;
  return placement;
}

}  // namespace routegraph::importers
