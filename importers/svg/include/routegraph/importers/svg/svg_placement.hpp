#pragma once
// Placing an SVG drawing (root user units, y down; svg_shapes.hpp) in local metres: the scale
// from an option, from elements marked data-length-m or from two control points, and the y
// flip. Shared by the centre-line reader (svg_lines.hpp) and the wall-plan reader
// (importers/walls).
//
// Frame: local x = s * svg_x, local y = -s * svg_y (SVG y points down, local y north), with s
// metres per root user unit; SVG (0, 0) is the local origin. With two control points the
// drawing is instead placed by the similarity transform (rotation, uniform scale,
// translation of the y-flipped drawing) that maps them onto their geodetic positions, in the
// ENU frame (routegraph::geo::LocalFrame) tangent at the first control point.
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/importers/svg/svg_shapes.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// A drawing point with its known geodetic position.
struct SvgControlPoint {
  model::Vec2 svg{0.0, 0.0};  ///< root user units (as SvgShape::points)
  double lat = 0.0;           ///< degrees, WGS84
  double lon = 0.0;           ///< degrees, WGS84
};

/// Drawing (root user units, y down) -> local metres: local = z * (x, -y) + t, z and t complex
/// (z = scale and rotation, t = translation in metres).
struct SvgPlacement {
  std::complex<double> z{1.0, 0.0};
  std::complex<double> t{0.0, 0.0};
  double scale_m_per_unit = 1.0;            ///< |z|
  double rotation_deg = 0.0;                ///< arg z: counter-clockwise turn from drawing to local axes
  std::string scale_from;                   ///< "--scale", "data-length-m on <tag>#<id>", "control points"
  std::optional<model::GeoOrigin> origin;   ///< set with control points: the first one's position

  /// Local metres of a drawing point.
  model::Vec2 apply(const model::Vec2& svg) const {
    const std::complex<double> local = z * std::complex<double>(svg.x(), -svg.y()) + t;
    return {local.real(), local.imag()};
  }
};

/// "tag#id" (or "tag#index" without an id; later subpaths "/2", "/3"...): how errors name a shape.
std::string svg_shape_label(const SvgShape& shape);

/// A plain decimal number ("1.5", "+2", " 3e-1 "; no unit), nullopt if the text is not one
/// or not finite.
std::optional<double> svg_plain_number(std::string_view text);

/// The shape's own attribute, else the nearest enclosing group's; nullptr if neither has it.
const std::string* svg_attribute(const SvgShape& shape, const std::string& name);

/// Places the drawing: with two control points by them (the scale option is then ignored),
/// else scale_m_per_unit if set, else from the elements carrying data-length-m (metres of
/// the element's drawn outline, all subpaths; closed shapes: the perimeter), which must agree
/// within 1 %. Throws InputError(source, line, element) for data-length-m values that are not
/// positive, on an element of zero length or that disagree, and InputError(source) "no scale:
/// give --scale or mark an element with data-length-m". Throws ContractError for a
/// non-positive or non-finite scale, a number of control points other than 0 or 2, control
/// points at the same drawing position or the same geodetic position, or lat/lon out of range.
SvgPlacement place_svg_drawing(const SvgDrawing& drawing, const std::string& source,
                               const std::optional<double>& scale_m_per_unit,
                               const std::vector<SvgControlPoint>& control_points);

}  // namespace routegraph::importers
