#pragma once
// SVG geometry reader: every drawn <line>, <polyline>, <polygon>, <rect> and <path> of an SVG
// file as a polyline in ROOT USER UNITS, with every transform applied and curves flattened.
// Shared by the centre-line reader (svg_lines.hpp) and wall-plan readers.
//
// Root user units, precisely: a point p of an element maps to
//     V * T_1 * ... * T_k * p
// where T_1..T_k are the `transform` attributes of the element's enclosing <g>/<svg>
// elements and of the element itself (outermost first; each list "A B" applied right to left
// as in SVG), nested <svg> elements contribute translate(x, y) and their own viewBox mapping,
// and V is the ROOT viewBox -> viewport mapping (viewBox, width, height, preserveAspectRatio,
// SVG 1.1 section 7.8). The viewport is measured in CSS pixels (1 in = 96 px, so 1 mm =
// 3.7795 px): width="210mm" is 793.7 px. Without a viewBox V is the identity. With a
// viewBox but neither width nor height (or percentages) V is also the identity: coordinates
// stay in viewBox units. With only one of them the other follows the viewBox's aspect
// ratio. Axes are SVG's: x right, y DOWN.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// One drawn outline: a whole <line>/<polyline>/<polygon>/<rect>, or one subpath of a <path>.
struct SvgShape {
  std::string tag;                  ///< element name: "line", "polyline", "polygon", "rect", "path"
                                    ///< (and "circle", "ellipse" with SvgReadOptions::circles)
  std::string id;                   ///< the element's id attribute; empty if it has none
  std::size_t index = 0;            ///< 1-based position among the file's shape elements (document order)
  std::size_t subpath = 0;          ///< 0-based subpath of a <path> (each moveto starts one); else 0
  int line = 0;                     ///< line of the element in the file
  std::vector<model::Vec2> points;  ///< root user units, x right, y down; the closing point is not repeated
  bool closed = false;              ///< outline returns to its first point (polygon, rect, path with Z)
  double unit_scale = 1.0;          ///< sqrt |det| of the element -> root transform: root units per
                                    ///< element unit, for lengths such as stroke-width (> 0 unless degenerate)
  std::map<std::string, std::string> attributes;  ///< the element's own attributes
  std::map<std::string, std::string> inherited;   ///< attributes of enclosing <g>/<svg>, innermost wins
  std::optional<std::string> title; ///< text of the element's own <title> child
};

struct SvgReadOptions {
  /// Root user units, > 0: the flattened polyline of a curve (Bezier, arc, rounded rect
  /// corner) stays within this distance of the true curve.
  double flatten_tolerance = 0.1;
  /// Also read <circle> and <ellipse> as closed outlines (flattened like arcs). Off by
  /// default: in centre-line drawings circles mark nodes; wall plans turn it on (pillars).
  bool circles = false;
};

struct SvgDrawing {
  std::vector<SvgShape> shapes;  ///< document order; shapes inside <defs>, <symbol>, <clipPath>,
                                 ///< <mask>, <marker>, <pattern> are not drawn and not listed
  double viewport_width = 0.0;   ///< root viewport, root user units (CSS px); 0 if unknown
  double viewport_height = 0.0;
};

/// Reads the SVG file at `path`. Elements other than the five shapes (and circle and ellipse
/// with SvgReadOptions::circles) are ignored (text, use, image...), and so is anything under
/// display="none" or style="display:none". Path data: M L H V Z C S Q T A and their relative forms, implicit
/// repeats and the compact number syntax ("1.5.5", "-1-2", arc flags without separators).
/// Numbers may carry px, mm, cm, in, pt or pc (converted to px).
/// Throws InputError (file, line, element, what) for unreadable files, malformed XML, a root
/// that is not <svg>, bad path data (naming the offending token), bad transform, viewBox or
/// number syntax, and non-finite numbers or coordinates. Throws ContractError if
/// options.flatten_tolerance is not > 0.
SvgDrawing read_svg_shapes(const std::filesystem::path& path, const SvgReadOptions& options = {});

/// The same for SVG text in memory; `source` names it in errors.
SvgDrawing parse_svg_shapes(std::string_view text, const std::string& source,
                            const SvgReadOptions& options = {});

}  // namespace routegraph::importers
