// Centre lines from SVG shapes: the scale (given, from data-length-m or from control points),
// the y flip, optional geo-referencing and the per-shape attributes.
#include "routegraph/importers/svg/svg_lines.hpp"

#include <algorithm>
#include <cmath>

#include "routegraph/error.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;

class LineMaker {
 public:
  LineMaker(const SvgDrawing& drawing, const std::string& source, const SvgLineOptions& options)
      : drawing_(drawing), source_(source), options_(options) {}

  SvgLines make() {
    SvgLines out;
    const SvgPlacement placement =
        place_svg_drawing(drawing_, source_, options_.scale_m_per_unit, options_.control_points);
    out.scale_m_per_unit = placement.scale_m_per_unit;
    out.scale_from = placement.scale_from;
    out.origin = placement.origin;
    out.rotation_deg = placement.rotation_deg;
    for (const SvgShape& shape : drawing_.shapes) {
      const std::string* role = svg_attribute(shape, "data-centreline");
      if (role && *role == "false") continue;
      out.lines.push_back(line_of(shape, placement));
    }
    if (out.lines.empty())
      throw InputError(source_, "no centre lines: no line, polyline, polygon, rect or path is drawn");
    return out;
  }

 private:
  [[noreturn]] void fail(const SvgShape& shape, const std::string& message) const {
    throw InputError(source_, shape.line, svg_shape_label(shape), message);
  }

  double positive_metres(const SvgShape& shape, const char* name, const std::string& text) const {
    const auto value = svg_plain_number(text);
    if (!value || *value <= 0) fail(shape, std::string(name) + " must be a positive number of metres, not '" + text + "'");
    return *value;
  }

  SourceLine line_of(const SvgShape& shape, const SvgPlacement& placement) const {
    SourceLine line;
    line.id = "svg:" + svg_shape_label(shape);
    for (const Vec2& p : shape.points) line.points.push_back(placement.apply(p));
    if (shape.closed && !line.points.empty()) line.points.push_back(line.points.front());
    if (const std::string* width = svg_attribute(shape, "data-width-m"))
      line.width = positive_metres(shape, "data-width-m", *width);
    if (const std::string* oneway = svg_attribute(shape, "data-oneway")) {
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
    if (const std::string* level = svg_attribute(shape, "data-level")) line.level = *level;
    if (shape.title && !shape.title->empty()) {
      line.name = *shape.title;
    } else if (const std::string* name = svg_attribute(shape, "data-name")) {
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
