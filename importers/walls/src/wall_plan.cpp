// Wall plans: shape roles, the boundary, stroke thickness and fill, and the rasterisation into
// an occupancy grid that import_occupancy then turns into a route graph.
#include "routegraph/importers/walls/walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "routegraph/error.hpp"
#include "routegraph/model/planar.hpp"
#include "routegraph/text.hpp"

namespace routegraph::importers {
namespace {

using model::Vec2;

enum class Role { boundary, wall, obstacle, ignore };

// One shape element (all its subpaths), placed in metres.
struct Element {
  const SvgShape* first = nullptr;          // its first subpath (line, label, attributes)
  std::vector<std::vector<Vec2>> outlines;  // metres, one per subpath
  std::vector<bool> closed;
  Role role = Role::wall;
  double thickness_m = 0.0;  // stroke; 0: none
  bool filled = false;       // a solid obstacle
  double area_m2 = 0.0;      // even-odd area of the closed subpaths
};

[[noreturn]] void fail(const std::string& source, const SvgShape& shape, const std::string& message) {
  throw InputError(source, shape.line, svg_shape_label(shape), message);
}

// The value of a CSS property in a style attribute ("fill:none; stroke-width:2"), if there.
std::optional<std::string> style_property(const std::string* style, const std::string& name) {
  if (!style) return std::nullopt;
  for (const std::string_view item : text::split_trimmed(*style, ';')) {
    const std::size_t colon = item.find(':');
    if (colon != std::string_view::npos && text::trim(item.substr(0, colon)) == name)
      return std::string(text::trim(item.substr(colon + 1)));
  }
  return std::nullopt;
}

// A presentation property: the element's style, its attribute, then the same of the nearest
// enclosing group that has one (SVG's precedence, inheritance simplified to one level).
std::optional<std::string> presentation(const SvgShape& shape, const std::string& name) {
  auto own = [&](const std::map<std::string, std::string>& attributes) -> std::optional<std::string> {
    const auto style = attributes.find("style");
    if (auto value = style_property(style == attributes.end() ? nullptr : &style->second, name)) return value;
    if (auto it = attributes.find(name); it != attributes.end()) return it->second;
    return std::nullopt;
  };
  if (auto value = own(shape.attributes)) return value;
  return own(shape.inherited);
}

bool has_class(const SvgShape& shape, const std::string& word) {
  const std::string* classes = svg_attribute(shape, "class");
  if (!classes) return false;
  for (const std::string_view item : text::split_trimmed(*classes, ' '))
    if (item == word) return true;
  return false;
}

Role role_of(const SvgShape& shape, const std::string& source) {
  static const std::map<std::string, Role> roles{
      {"boundary", Role::boundary}, {"wall", Role::wall}, {"obstacle", Role::obstacle}, {"ignore", Role::ignore}};
  if (const std::string* role = svg_attribute(shape, "data-role")) {
    const auto it = roles.find(*role);
    if (it == roles.end())
      fail(source, shape, "data-role must be boundary, wall, obstacle or ignore, not '" + *role + "'");
    return it->second;
  }
  for (const auto& [word, role] : roles)
    if (has_class(shape, word)) return role;
  return shape.id == "boundary" ? Role::boundary : Role::wall;
}

// stroke-width in root user units (a number, optionally px, mm, cm, in, pt or pc).
std::optional<double> stroke_width_units(const SvgShape& shape, const std::string& source) {
  const std::optional<std::string> text = presentation(shape, "stroke-width");
  if (!text) return std::nullopt;
  static const std::map<std::string, double> px_per_unit{{"", 1.0},         {"px", 1.0},         {"mm", 96.0 / 25.4},
                                                         {"cm", 96.0 / 2.54}, {"in", 96.0},      {"pt", 96.0 / 72.0},
                                                         {"pc", 16.0}};
  std::string number = *text, unit;
  while (!number.empty() && std::isalpha(static_cast<unsigned char>(number.back()))) {
    unit.insert(unit.begin(), number.back());
    number.pop_back();
  }
  const auto value = svg_plain_number(number);
  const auto factor = px_per_unit.find(unit);
  if (!value || *value < 0 || factor == px_per_unit.end())
    fail(source, shape, "stroke-width must be a non-negative length (user units, px, mm, cm, in, pt, pc), not '" +
                            *text + "'");
  return *value * factor->second * shape.unit_scale;
}

double ring_area(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % ring.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

// Inside the even-odd union of the closed outlines, or within tolerance of one of their edges.
bool contains(const Element& element, const Vec2& p, double tolerance) {
  bool inside = false;
  for (std::size_t k = 0; k < element.outlines.size(); ++k) {
    if (!element.closed[k]) continue;
    const auto& ring = element.outlines[k];
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      if (model::segment_distance(p, ring[j], ring[i]) <= tolerance) return true;
      if ((ring[i].y() > p.y()) != (ring[j].y() > p.y()) &&
          p.x() < ring[j].x() + (p.y() - ring[j].y()) * (ring[i].x() - ring[j].x()) / (ring[i].y() - ring[j].y()))
        inside = !inside;
    }
  }
  return inside;
}

// The raster under construction: cells bottom row first, cell centres at origin + (c + 0.5, r + 0.5) * res.
// A cell index computed in doubles (possibly huge, infinite or NaN for a coordinate far off the
// raster: fuzz finding, x1="1e122") as an int in [-1, n], so that the cast is defined and the
// clamps to [0, n - 1] below still leave an empty range for a far-off shape.
int cell_index(double v, int n) {
  if (!(v >= -1.0)) return -1;  // also NaN
  return v > double(n) ? n : static_cast<int>(v);
}

class Raster {
 public:
  Raster(Vec2 origin, double res, int width, int height)
      : origin_(origin), res_(res), width_(width), height_(height),
        cells_(static_cast<std::size_t>(width) * height, Cell::occupied) {}

  // Sets the cells whose centres are inside the element's closed outlines (even-odd).
  void fill(const Element& element, Cell value) {
    std::vector<double> crossings;
    for (int r = 0; r < height_; ++r) {
      const double y = origin_.y() + (r + 0.5) * res_;
      crossings.clear();
      for (std::size_t k = 0; k < element.outlines.size(); ++k) {
        if (!element.closed[k]) continue;
        const auto& ring = element.outlines[k];
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
          if ((ring[i].y() > y) != (ring[j].y() > y))
            crossings.push_back(ring[j].x() + (y - ring[j].y()) * (ring[i].x() - ring[j].x()) / (ring[i].y() - ring[j].y()));
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
        const int c0 = std::max(0, cell_index(std::ceil((crossings[i] - origin_.x()) / res_ - 0.5), width_));
        const int c1 = std::min(width_ - 1, cell_index(std::ceil((crossings[i + 1] - origin_.x()) / res_ - 0.5), width_) - 1);
        for (int c = c0; c <= c1; ++c) cells_[static_cast<std::size_t>(r) * width_ + c] = value;
      }
    }
  }

  // Occupies the cells whose centres are within radius of the segment a-b.
  void stroke(const Vec2& a, const Vec2& b, double radius) {
    const int c0 = std::max(0, cell_index(std::floor((std::min(a.x(), b.x()) - radius - origin_.x()) / res_), width_));
    const int c1 = std::min(width_ - 1, cell_index(std::floor((std::max(a.x(), b.x()) + radius - origin_.x()) / res_), width_));
    const int r0 = std::max(0, cell_index(std::floor((std::min(a.y(), b.y()) - radius - origin_.y()) / res_), height_));
    const int r1 = std::min(height_ - 1, cell_index(std::floor((std::max(a.y(), b.y()) + radius - origin_.y()) / res_), height_));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const Vec2 centre = origin_ + Vec2((c + 0.5) * res_, (r + 0.5) * res_);
        if (model::segment_distance(centre, a, b) <= radius) cells_[static_cast<std::size_t>(r) * width_ + c] = Cell::occupied;
      }
  }

  std::vector<Cell> take() { return std::move(cells_); }

 private:
  Vec2 origin_;
  double res_;
  int width_, height_;
  std::vector<Cell> cells_;
};

void check_options(const WallPlanOptions& o) {
  if (!(o.resolution_m > 0.0) || !std::isfinite(o.resolution_m))
    throw ContractError("WallPlanOptions::resolution_m must be > 0 and finite");
  if (!(o.default_wall_thickness_m >= 0.0) || !std::isfinite(o.default_wall_thickness_m))
    throw ContractError("WallPlanOptions::default_wall_thickness_m must be >= 0 and finite");
}

}  // namespace

WallPlanRaster rasterize_wall_plan(const SvgDrawing& drawing, const std::string& source, const WallPlanOptions& options) {
  check_options(options);
  WallPlanRaster out;
  WallPlanReport& report = out.report;

  // The placement sees every shape: a scale bar may be data-role="ignore" and still carry
  // data-length-m. Then the elements with their roles and placed outlines (a <path>'s subpaths
  // are one element).
  const SvgPlacement placement = place_svg_drawing(drawing, source, options.scale_m_per_unit, options.control_points);
  report.scale_m_per_unit = placement.scale_m_per_unit;
  report.scale_from = placement.scale_from;
  report.rotation_deg = placement.rotation_deg;
  report.origin = placement.origin;
  std::vector<Element> elements;
  for (const SvgShape& shape : drawing.shapes) {
    if (shape.subpath == 0) {
      Element element;
      element.first = &shape;
      element.role = role_of(shape, source);
      elements.push_back(std::move(element));
    }
    elements.back().closed.push_back(shape.closed);
    std::vector<Vec2> placed;
    placed.reserve(shape.points.size());
    for (const Vec2& p : shape.points) placed.push_back(placement.apply(p));
    elements.back().outlines.push_back(std::move(placed));
  }
  const std::size_t drawn = static_cast<std::size_t>(
      std::count_if(elements.begin(), elements.end(), [](const Element& e) { return e.role != Role::ignore; }));
  if (drawn == 0)
    throw InputError(source, "no walls and no boundary: no line, polyline, polygon, rect or path is drawn (other than "
                             "data-role=\"ignore\")");


  double max_thickness = 0.0;
  for (Element& element : elements) {
    if (element.role == Role::ignore) {
      ++report.ignored;
      continue;
    }
    const SvgShape& shape = *element.first;
    for (std::size_t k = 0; k < element.outlines.size(); ++k)
      if (element.closed[k] && element.outlines[k].size() >= 3) element.area_m2 += ring_area(element.outlines[k]);
    element.area_m2 = std::abs(element.area_m2);
    const std::optional<std::string> stroke = presentation(shape, "stroke");
    if (!(stroke && *stroke == "none")) {
      const std::optional<double> units = stroke_width_units(shape, source);
      element.thickness_m = units ? *units * placement.scale_m_per_unit : options.default_wall_thickness_m;
    }
    const std::optional<std::string> fill = presentation(shape, "fill");
    const bool any_closed = std::find(element.closed.begin(), element.closed.end(), true) != element.closed.end();
    element.filled = element.role == Role::obstacle || (element.role == Role::wall && any_closed && !(fill && *fill == "none"));
    if (element.role == Role::boundary) {
      if (!std::all_of(element.closed.begin(), element.closed.end(), [](bool c) { return c; }))
        fail(source, shape, "the boundary must be closed (a polygon, rect or path whose subpaths end in Z)");
      if (!(element.area_m2 > 0)) fail(source, shape, "the boundary encloses no area");
    }
    if (element.role == Role::obstacle && !any_closed)
      fail(source, shape, "an obstacle must be closed (a polygon, rect or path ending in Z)");
    max_thickness = std::max(max_thickness, element.thickness_m);
  }

  // The boundary: the marked shapes, else the largest closed wall that contains all others.
  std::vector<Element*> boundaries;
  for (Element& element : elements)
    if (element.role == Role::boundary) boundaries.push_back(&element);
  if (!boundaries.empty()) {
    report.boundary_from = "data-role";
  } else {
    Element* largest = nullptr;
    for (Element& element : elements)
      if (element.role == Role::wall && element.area_m2 > 0 && (!largest || element.area_m2 > largest->area_m2))
        largest = &element;
    if (!largest)
      throw InputError(source, "no boundary: mark the outer boundary with data-role=\"boundary\" (no closed shape is drawn)");
    const double tolerance = 0.5 * largest->thickness_m + 1e-6;
    for (const Element& element : elements) {
      if (&element == largest || element.role == Role::ignore) continue;
      for (const auto& outline : element.outlines)
        for (const Vec2& p : outline)
          if (!contains(*largest, p, tolerance))
            fail(source, *element.first,
                 "lies outside the largest closed shape " + svg_shape_label(*largest->first) +
                     ": mark the outer boundary with data-role=\"boundary\"");
    }
    largest->filled = false;  // the floor, not an obstacle
    boundaries.push_back(largest);
    report.boundary_from = "largest closed shape";
  }
  report.boundary = svg_shape_label(*boundaries.front()->first);
  for (const Element& element : elements) {
    if (element.role == Role::ignore) continue;
    const bool is_boundary = std::find(boundaries.begin(), boundaries.end(), &element) != boundaries.end();
    report.boundaries += is_boundary;
    report.walls += !is_boundary && !element.filled && element.thickness_m > 0;
    report.obstacles += element.filled;
  }

  // Raster extent: the boundaries' box plus the thickest wall and a cell of margin.
  Vec2 low(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 high = -low;
  for (const Element* boundary : boundaries)
    for (const auto& outline : boundary->outlines)
      for (const Vec2& p : outline) low = low.cwiseMin(p), high = high.cwiseMax(p);
  report.width_m = high.x() - low.x();
  report.height_m = high.y() - low.y();
  const double res = options.resolution_m;
  const double margin = 0.5 * max_thickness + 2.0 * res;
  low -= Vec2(margin, margin);
  high += Vec2(margin, margin);
  const double columns = std::ceil((high.x() - low.x()) / res), rows = std::ceil((high.y() - low.y()) / res);
  if (columns * rows > static_cast<double>(options.max_cells)) {
    char text[200];
    std::snprintf(text, sizeof text, "the plan is %.6g x %.6g m: at %.6g m per cell that is more than %zu cells", report.width_m,
                  report.height_m, res, options.max_cells);
    throw InputError(source, std::string(text) + " (is the scale right? else a coarser resolution)");
  }

  Raster raster(low, res, static_cast<int>(columns), static_cast<int>(rows));
  for (const Element* boundary : boundaries) raster.fill(*boundary, Cell::free);
  for (const Element& element : elements)
    if (element.filled) raster.fill(element, Cell::occupied);
  // At least one cell thick (a cell the line crosses has its centre within res / sqrt 2 of it),
  // so that no wall leaks.
  const double thinnest = 0.5 * std::sqrt(2.0) * res;
  for (const Element& element : elements) {
    if (element.role == Role::ignore || element.thickness_m <= 0) continue;
    const double radius = std::max(0.5 * element.thickness_m, thinnest);
    for (std::size_t k = 0; k < element.outlines.size(); ++k) {
      const auto& outline = element.outlines[k];
      for (std::size_t i = 0; i + 1 < outline.size(); ++i) raster.stroke(outline[i], outline[i + 1], radius);
      if (element.closed[k] && outline.size() > 1) raster.stroke(outline.back(), outline.front(), radius);
      if (outline.size() == 1) raster.stroke(outline[0], outline[0], radius);
    }
  }

  OccupancyMap& map = out.map;
  map.source = source;
  map.width = static_cast<int>(columns);
  map.height = static_cast<int>(rows);
  map.resolution_m = res;
  map.origin = low;
  map.cells = raster.take();
  if (std::find(map.cells.begin(), map.cells.end(), Cell::free) == map.cells.end())
    throw InputError(source, "no free space: walls and obstacles fill the boundary " + report.boundary);
  return out;
}

WallPlanRaster read_wall_plan(const std::filesystem::path& path, const WallPlanOptions& options) {
  check_options(options);
  return rasterize_wall_plan(read_svg_shapes(path, options.read), path.string(), options);
}

WallsImport import_walls(const std::filesystem::path& path, const WallPlanOptions& plan_options,
                         const OccupancyOptions& options, const OccupancyProgress& progress) {
  if (progress) progress("read", 0.0);
  check_options(plan_options);
  const SvgDrawing drawing = read_svg_shapes(path, plan_options.read);
  if (progress) progress("rasterise", 0.0);
  WallPlanRaster raster = rasterize_wall_plan(drawing, path.string(), plan_options);
  WallsImport result;
  result.plan = std::move(raster.report);
  result.occupancy = import_occupancy(raster.map, options, progress);
  if (result.plan.origin) {  // placed by control points: the graph's frame is ENU at the first one
    result.occupancy.graph.origin = *result.plan.origin;
  }
  return result;
}

}  // namespace routegraph::importers
