#pragma once
// SVG centre-line reader: each drawn shape of an SVG (svg_shapes.hpp) becomes one SourceLine
// in metres of the local frame, ready for build_graph (polylines.hpp).
//
// Frame and scale: svg_placement.hpp (local = s * (x, -y), or by two control points).
//
// Per shape (own attribute first, else the nearest enclosing <g> that has it):
//   id        "svg:<tag>#<id>", or "svg:<tag>#<index>" without an id attribute; subpaths after
//             the first of a <path> append "/<n>" (n = 2, 3, ...)
//   width     data-width-m (metres). stroke-width is NOT used: it is how the line is drawn.
//   oneway    data-oneway: true/yes/1 (drawing direction), -1/reverse (against it), false/no/0
//   level     data-level (free text)
//   name      the element's own <title>, else data-name
//   skipped   data-centreline="false" (e.g. a scale bar or a note)
// Closed shapes (polygon, rect, Z) repeat their first point at the end: a loop corridor.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/importers/svg/svg_placement.hpp"
#include "routegraph/importers/svg/svg_shapes.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

struct SvgLineOptions {
  /// Metres per root user unit (> 0). Unset: taken from the shapes carrying data-length-m
  /// (metres of the drawn outline; closed shapes: the perimeter), which must agree within 1 %.
  /// Ignored when control points are given (they fix the scale).
  std::optional<double> scale_m_per_unit;
  /// Empty, or exactly two control points at distinct drawing positions: geo-referencing.
  std::vector<SvgControlPoint> control_points;
  SvgReadOptions read;  ///< flattening tolerance (root user units)
};

struct SvgLines {
  std::vector<SourceLine> lines;            ///< document order, metres, local frame
  double scale_m_per_unit = 0.0;            ///< the scale used
  std::string scale_from;                   ///< "--scale", "data-length-m on <id>", "control points"
  std::optional<model::GeoOrigin> origin;   ///< set with control points: the first one's position
  double rotation_deg = 0.0;                ///< counter-clockwise turn from drawing to local axes
};

/// Reads the SVG file at `path` as centre lines. Throws InputError naming the file for
/// everything read_svg_shapes refuses, for "no scale: give --scale or mark an element with
/// data-length-m", for data-length-m values that disagree or are not positive, for bad
/// data-width-m / data-oneway values and for a drawing with no centre line. Throws
/// ContractError for a non-positive or non-finite scale, a number of control points other
/// than 0 or 2, control points at the same drawing position or the same geodetic position,
/// or lat/lon out of range.
SvgLines read_svg_lines(const std::filesystem::path& path, const SvgLineOptions& options = {});

/// The same from shapes already read; `source` names the file in errors.
SvgLines svg_lines_from_shapes(const SvgDrawing& drawing, const std::string& source,
                               const SvgLineOptions& options = {});

}  // namespace routegraph::importers
