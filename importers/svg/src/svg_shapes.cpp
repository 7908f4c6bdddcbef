// The SVG element walk: groups, nested viewports and transforms down to the shape elements.
#include "routegraph/importers/svg/svg_shapes.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/io/xml_error.hpp"
#include "svg_geometry.hpp"

namespace routegraph::importers {
namespace {

using svg_detail::Affine;
using svg_detail::Outline;
using svg_detail::OutlineBuilder;
using svg_detail::SyntaxError;
using tinyxml2::XMLElement;

std::string_view local_name(const char* name) {
  std::string_view text(name);
  const auto colon = text.find(':');
  return colon == std::string_view::npos ? text : text.substr(colon + 1);
}

bool is_not_rendered(std::string_view tag) {
  return tag == "defs" || tag == "symbol" || tag == "clipPath" || tag == "mask" || tag == "marker" ||
         tag == "pattern" || tag == "title" || tag == "desc" || tag == "metadata" || tag == "style" ||
         tag == "script" || tag == "foreignObject";
}

/// display="none" or style="...display:none..." hides the element and everything in it.
bool is_hidden(const XMLElement& element) {
  const char* display = element.Attribute("display");
  if (display && std::string_view(display) == "none") return true;
  std::string style = element.Attribute("style") ? element.Attribute("style") : "";
  std::erase_if(style, [](char c) { return c == ' ' || c == '\t'; });
  return style.find("display:none") != std::string::npos;
}

bool is_shape(std::string_view tag, const SvgReadOptions& options) {
  return tag == "line" || tag == "polyline" || tag == "polygon" || tag == "rect" || tag == "path" ||
         (options.circles && (tag == "circle" || tag == "ellipse"));
}

class ShapeReader {
 public:
  ShapeReader(const std::string& source, const SvgReadOptions& options) : source_(source), options_(options) {}

  SvgDrawing read(const XMLElement& root) {
    if (local_name(root.Name()) != "svg")
      throw InputError(source_, root.GetLineNum(), "", "root element is <" + std::string(root.Name()) + ">, not <svg>");
    const std::string label = "svg";
    auto size = [&](const char* name) -> std::optional<double> {
      const char* text = root.Attribute(name);
      if (!text || std::string_view(text).find('%') != std::string_view::npos) return std::nullopt;
      return checked(root, label, name, [&] { return svg_detail::parse_length(text); });
    };
    std::optional<double> width = size("width"), height = size("height");
    Affine to_root;
    if (const char* box = root.Attribute("viewBox")) {
      const auto numbers = checked(root, label, "viewBox", [&] { return svg_detail::parse_number_list(box); });
      if (numbers.size() == 4 && numbers[2] > 0 && numbers[3] > 0) {
        if (width && !height) height = *width * numbers[3] / numbers[2];
        if (height && !width) width = *height * numbers[2] / numbers[3];
        if (!width) {
          width = numbers[2];
          height = numbers[3];
        } else {
          to_root = viewport(root, label, *width, *height);
        }
      } else {
        viewport(root, label, 1.0, 1.0);  // reports the bad viewBox
      }
    }
    drawing_.viewport_width = width.value_or(0.0);
    drawing_.viewport_height = height.value_or(0.0);
    walk_children(root, to_root, attributes_of(root));
    return std::move(drawing_);
  }

 private:
  template <class F>
  auto checked(const XMLElement& element, const std::string& label, const char* attribute, F&& parse) const
      -> decltype(parse()) {
    try {
      return parse();
    } catch (const SyntaxError& error) {
      throw InputError(source_, element.GetLineNum(), label, std::string(attribute) + ": " + error.what());
    }
  }

  double length(const XMLElement& element, const std::string& label, const char* name) const {
    const char* text = element.Attribute(name);
    return text ? checked(element, label, name, [&] { return svg_detail::parse_length(text); }) : 0.0;
  }

  Affine viewport(const XMLElement& element, const std::string& label, double width, double height) const {
    const char* box = element.Attribute("viewBox");
    const char* par = element.Attribute("preserveAspectRatio");
    return checked(element, label, "viewBox",
                   [&] { return svg_detail::viewbox_transform(box, par ? par : "", width, height); });
  }

  static std::map<std::string, std::string> attributes_of(const XMLElement& element) {
    std::map<std::string, std::string> out;
    for (const auto* a = element.FirstAttribute(); a; a = a->Next()) out[a->Name()] = a->Value();
    return out;
  }

  void walk_children(const XMLElement& parent, const Affine& to_root, const std::map<std::string, std::string>& inherited) {
    for (const XMLElement* child = parent.FirstChildElement(); child; child = child->NextSiblingElement())
      walk(*child, to_root, inherited);
  }

  void walk(const XMLElement& element, Affine to_root, const std::map<std::string, std::string>& inherited) {
    const std::string tag(local_name(element.Name()));
    if (is_not_rendered(tag) || is_hidden(element)) return;
    const bool shape = is_shape(tag, options_);
    if (shape) ++shape_count_;
    const char* id = element.Attribute("id");
    const std::string label = tag + "#" + (id ? std::string(id) : std::to_string(shape_count_));
    if (const char* transform = element.Attribute("transform"))
      to_root = to_root * checked(element, label, "transform", [&] { return svg_detail::parse_transform(transform); });
    if (shape) {
      add_shape(element, tag, id, label, to_root, inherited);
      return;
    }
    std::map<std::string, std::string> scope = inherited;
    for (auto& [name, value] : attributes_of(element))
      if (name != "id" && name != "transform") scope[name] = value;
    if (tag == "svg") {  // nested viewport
      to_root = to_root * Affine{1, 0, 0, 1, length(element, label, "x"), length(element, label, "y")};
      if (element.Attribute("viewBox") && element.Attribute("width") && element.Attribute("height"))
        to_root = to_root * viewport(element, label, length(element, label, "width"), length(element, label, "height"));
    }
    walk_children(element, to_root, scope);
  }

  std::vector<Outline> outlines(const XMLElement& element, const std::string& tag, const std::string& label,
                                const Affine& to_root) const {
    OutlineBuilder builder(to_root, options_.flatten_tolerance);
    auto number = [&](const char* name) { return length(element, label, name); };
    if (tag == "line") {
      builder.move_to({number("x1"), number("y1")});
      builder.line_to({number("x2"), number("y2")});
    } else if (tag == "polyline" || tag == "polygon") {
      const char* text = element.Attribute("points");
      const auto values = checked(element, label, "points", [&] { return svg_detail::parse_number_list(text ? text : ""); });
      if (values.size() % 2 != 0)
        throw InputError(source_, element.GetLineNum(), label, "points: odd number of coordinates");
      for (std::size_t k = 0; k + 1 < values.size(); k += 2) {
        if (k == 0) builder.move_to({values[k], values[k + 1]});
        else builder.line_to({values[k], values[k + 1]});
      }
      if (tag == "polygon") builder.close();
    } else if (tag == "rect") {
      trace_rect(element, label, builder);
    } else if (tag == "circle" || tag == "ellipse") {
      trace_ellipse(element, tag, label, builder);
    } else {  // path
      const char* data = element.Attribute("d");
      checked(element, label, "d", [&] {
        svg_detail::trace_path_data(data ? data : "", builder);
        return 0;
      });
    }
    return builder.finish();
  }

  // SVG 9.3-9.4: cx, cy default 0; r (circle) or rx, ry (ellipse: a missing one takes the
  // other's value, as SVG 2's "auto"); a zero radius disables rendering, a negative one is an error.
  void trace_ellipse(const XMLElement& element, const std::string& tag, const std::string& label,
                     OutlineBuilder& builder) const {
    auto number = [&](const char* name) { return length(element, label, name); };
    const double cx = number("cx"), cy = number("cy");
    double rx = number(tag == "circle" ? "r" : "rx"), ry = tag == "circle" ? rx : number("ry");
    if (tag == "ellipse" && !element.Attribute("rx")) rx = ry;
    if (tag == "ellipse" && !element.Attribute("ry")) ry = rx;
    if (rx < 0 || ry < 0) throw InputError(source_, element.GetLineNum(), label, "negative radius");
    if (rx == 0 || ry == 0) return;
    builder.move_to({cx + rx, cy});
    builder.arc_to(rx, ry, 0, false, true, {cx - rx, cy});
    builder.arc_to(rx, ry, 0, false, true, {cx + rx, cy});
    builder.close();
  }

  void trace_rect(const XMLElement& element, const std::string& label, OutlineBuilder& builder) const {
    auto number = [&](const char* name) { return length(element, label, name); };
    const double x = number("x"), y = number("y"), w = number("width"), h = number("height");
    if (w < 0 || h < 0) throw InputError(source_, element.GetLineNum(), label, "negative width or height");
    if (w == 0 || h == 0) return;  // SVG: rendering disabled
    // SVG 1.1 9.2: a missing corner radius takes the other's value; both at most half the side.
    double rx = element.Attribute("rx") ? number("rx") : -1, ry = element.Attribute("ry") ? number("ry") : -1;
    if (rx < 0) rx = ry;
    if (ry < 0) ry = rx;
    rx = std::clamp(rx, 0.0, w / 2);
    ry = std::clamp(ry, 0.0, h / 2);
    builder.move_to({x + rx, y});
    builder.line_to({x + w - rx, y});
    builder.arc_to(rx, ry, 0, false, true, {x + w, y + ry});
    builder.line_to({x + w, y + h - ry});
    builder.arc_to(rx, ry, 0, false, true, {x + w - rx, y + h});
    builder.line_to({x + rx, y + h});
    builder.arc_to(rx, ry, 0, false, true, {x, y + h - ry});
    builder.line_to({x, y + ry});
    builder.arc_to(rx, ry, 0, false, true, {x + rx, y});
    builder.close();
  }

  void add_shape(const XMLElement& element, const std::string& tag, const char* id, const std::string& label,
                 const Affine& to_root, const std::map<std::string, std::string>& inherited) {
    std::optional<std::string> title;
    if (const XMLElement* t = element.FirstChildElement("title"))
      title = t->GetText() ? t->GetText() : "";
    std::size_t subpath = 0;
    for (Outline& outline : outlines(element, tag, label, to_root)) {
      for (const auto& p : outline.points)
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
          throw InputError(source_, element.GetLineNum(), label, "coordinates are not finite after the transforms");
      SvgShape shape;
      shape.tag = tag;
      shape.id = id ? id : "";
      shape.index = shape_count_;
      shape.subpath = subpath++;
      shape.line = element.GetLineNum();
      shape.points = std::move(outline.points);
      shape.closed = outline.closed;
      shape.unit_scale = std::sqrt(std::abs(to_root.a * to_root.d - to_root.b * to_root.c));
      shape.attributes = attributes_of(element);
      shape.inherited = inherited;
      shape.title = title;
      drawing_.shapes.push_back(std::move(shape));
    }
  }

  const std::string& source_;
  const SvgReadOptions& options_;
  SvgDrawing drawing_;
  std::size_t shape_count_ = 0;
};

}  // namespace

SvgDrawing parse_svg_shapes(std::string_view text, const std::string& source, const SvgReadOptions& options) {
  if (!(options.flatten_tolerance > 0) || !std::isfinite(options.flatten_tolerance))
    throw ContractError("SvgReadOptions::flatten_tolerance must be > 0 and finite");
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(source, document.ErrorLineNum() > 0 ? document.ErrorLineNum() : 1, "", io::xml_error_text(document.ErrorID()));
  const XMLElement* root = document.RootElement();
  if (!root) throw InputError(source, "no XML element found");
  return ShapeReader(source, options).read(*root);
}

SvgDrawing read_svg_shapes(const std::filesystem::path& path, const SvgReadOptions& options) {
  return parse_svg_shapes(io::read_file(path), path.string(), options);  // the parser names an empty file
}

}  // namespace routegraph::importers
