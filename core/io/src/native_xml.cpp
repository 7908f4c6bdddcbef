// Native XML format, version 1 (docs/format.md): strict reader and deterministic writer.
#include <tinyxml2.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <string>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/io/formats.hpp"
#include "native_fast.hpp"
#include "routegraph/io/xml_error.hpp"
#include "text.hpp"

namespace routegraph::io {
namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

constexpr int kNativeVersion = 1;

/// Reads one document; every failure is an InputError naming the source and the line.
class NativeReader {
 public:
  explicit NativeReader(const std::string& source) : source_(source) {}

  model::Graph read(std::string_view text) {
    if (detail::is_blank(text)) fail(1, "", "empty file, expected a <routegraph> document");
    if (auto line = detail::first_nul_line(text)) fail(*line, "", "binary data (NUL byte), not XML");
    tinyxml2::XMLDocument document(true, tinyxml2::PRESERVE_WHITESPACE);
    if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
      fail(document.ErrorLineNum() > 0 ? document.ErrorLineNum() : 1, "", xml_error_text(document.ErrorID()));
    const XMLElement* root = document.RootElement();
    if (!root) fail(1, "", "no XML element found");
    if (std::string_view(root->Name()) != "routegraph")
      fail(root->GetLineNum(), "", std::string("root element is <") + root->Name() +
                                       ">, expected <routegraph> (not a RouteGraph native file)");
    if (const XMLElement* extra = root->NextSiblingElement())
      fail(extra->GetLineNum(), "", std::string("second top-level element <") + extra->Name() +
                                        "> after </routegraph>");
    return read_root(*root);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& element, const std::string& message) const {
    throw InputError(source_, line, element, message);
  }

  static std::string describe(const XMLElement& element) {
    const char* id = element.Attribute("id");
    std::string text = element.Name();
    if (id) text += " '" + std::string(id) + "'";
    return text;
  }

  void check_attributes(const XMLElement& element, std::initializer_list<std::string_view> allowed) const {
    for (const XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) {
      if (std::find(allowed.begin(), allowed.end(), std::string_view(a->Name())) == allowed.end()) {
        std::string list;
        for (auto name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
        fail(a->GetLineNum(), describe(element),
             "unknown attribute '" + std::string(a->Name()) + "' (allowed: " + list + ")");
      }
    }
  }

  /// Calls `on_element` for each child element; text or other content is an error.
  void for_each_child(const XMLElement& parent, const std::function<void(const XMLElement&)>& on_element) const {
    for (const XMLNode* child = parent.FirstChild(); child; child = child->NextSibling()) {
      if (const XMLElement* element = child->ToElement()) {
        on_element(*element);
      } else if (const auto* text = child->ToText()) {
        if (!detail::is_blank(text->Value()))
          fail(child->GetLineNum(), describe(parent), "unexpected text content");
      } else if (!child->ToComment()) {
        fail(child->GetLineNum(), describe(parent), "unexpected XML content");
      }
    }
  }

  [[noreturn]] void unknown_child(const XMLElement& parent, const XMLElement& child, std::string_view allowed) const {
    fail(child.GetLineNum(), describe(parent),
         "unknown element <" + std::string(child.Name()) + "> (allowed here: " + std::string(allowed) + ")");
  }

  const XMLAttribute* attribute(const XMLElement& element, const char* name, bool required) const {
    const XMLAttribute* a = element.FindAttribute(name);
    if (!a && required)
      fail(element.GetLineNum(), describe(element), "missing required attribute '" + std::string(name) + "'");
    return a;
  }

  std::string text_attribute(const XMLElement& element, const char* name) const {
    return attribute(element, name, true)->Value();
  }

  std::optional<std::string> optional_text(const XMLElement& element, const char* name) const {
    const XMLAttribute* a = attribute(element, name, false);
    if (!a) return std::nullopt;
    return std::string(a->Value());
  }

  /// Numbers may be nan/inf (validation reports them); text that is no number is an error.
  std::optional<double> number(const XMLElement& element, const char* name, bool required) const {
    const XMLAttribute* a = attribute(element, name, required);
    if (!a) return std::nullopt;
    auto value = detail::parse_number(a->Value());
    if (!value)
      fail(a->GetLineNum(), describe(element),
           "attribute '" + std::string(name) + "' is not a number: '" + a->Value() + "'");
    return value;
  }

  std::optional<bool> boolean(const XMLElement& element, const char* name) const {
    const XMLAttribute* a = attribute(element, name, false);
    if (!a) return std::nullopt;
    std::string_view value = a->Value();
    if (value == "true") return true;
    if (value == "false") return false;
    fail(a->GetLineNum(), describe(element),
         "attribute '" + std::string(name) + "' must be 'true' or 'false', not '" + a->Value() + "'");
  }

  model::Graph read_root(const XMLElement& root) {
    check_attributes(root, {"version", "name", "georeferenced"});
    const XMLAttribute* version = attribute(root, "version", true);
    if (auto v = detail::parse_number(version->Value()); !v || *v != kNativeVersion) {
      std::string why = v && *v > kNativeVersion ? " (written by a newer RouteGraph; please upgrade)" : "";
      fail(version->GetLineNum(), "routegraph",
           "unsupported version '" + std::string(version->Value()) + "', this reader supports version 1" + why);
    }
    model::Graph graph;
    graph.name = optional_text(root, "name").value_or("");
    // Read for compatibility: the origin is the graph's geo-reference (docs/format.md).
    const bool declared = boolean(root, "georeferenced").value_or(false);
    bool seen_nodes = false, seen_corridors = false, seen_levels = false;
    for_each_child(root, [&](const XMLElement& child) {
      std::string_view name = child.Name();
      if (name == "origin") {
        if (graph.origin) fail(child.GetLineNum(), "origin", "more than one <origin>");
        graph.origin = read_origin(child);
      } else if (name == "levels") {
        if (seen_levels) fail(child.GetLineNum(), "levels", "more than one <levels> section");
        seen_levels = true;
        read_levels(child, graph);
      } else if (name == "nodes") {
        if (seen_nodes) fail(child.GetLineNum(), "nodes", "more than one <nodes> section");
        seen_nodes = true;
        read_nodes(child, graph);
      } else if (name == "corridors") {
        if (seen_corridors) fail(child.GetLineNum(), "corridors", "more than one <corridors> section");
        seen_corridors = true;
        read_corridors(child, graph);
      } else {
        unknown_child(root, child, "origin, levels, nodes, corridors");
      }
    });
    if (declared && !graph.origin)
      fail(root.GetLineNum(), "routegraph", "georeferenced=\"true\" but no <origin> (give the origin, or drop the attribute)");
    return graph;
  }

  model::GeoOrigin read_origin(const XMLElement& element) {
    check_attributes(element, {"lat", "lon", "alt"});
    for_each_child(element, [&](const XMLElement& child) { unknown_child(element, child, "nothing"); });
    model::GeoOrigin origin;
    origin.lat = *number(element, "lat", true);
    origin.lon = *number(element, "lon", true);
    origin.alt = number(element, "alt", false).value_or(0.0);
    if (!geo::is_valid_latlon(origin.lat, origin.lon))
      fail(element.GetLineNum(), "origin",
           "lat/lon out of range (" + detail::format_shortest(origin.lat) + ", " +
               detail::format_shortest(origin.lon) + "): lat must be in [-90, 90], lon in [-180, 180]");
    return origin;
  }

  void read_levels(const XMLElement& section, model::Graph& graph) {
    check_attributes(section, {});
    for_each_child(section, [&](const XMLElement& element) {
      if (std::string_view(element.Name()) != "level") unknown_child(section, element, "level");
      check_attributes(element, {"id", "elevation", "name"});
      for_each_child(element, [&](const XMLElement& child) { unknown_child(element, child, "nothing"); });
      model::Level level;
      level.id = text_attribute(element, "id");
      level.elevation = number(element, "elevation", false);
      level.name = optional_text(element, "name");
      graph.levels.push_back(std::move(level));
    });
  }

  void read_nodes(const XMLElement& section, model::Graph& graph) {
    check_attributes(section, {});
    for_each_child(section, [&](const XMLElement& element) {
      if (std::string_view(element.Name()) != "node") unknown_child(section, element, "node");
      check_attributes(element, {"id", "x", "y", "name", "level"});
      for_each_child(element, [&](const XMLElement& child) { unknown_child(element, child, "nothing"); });
      model::Node node;
      node.id = text_attribute(element, "id");
      node.position = {*number(element, "x", true), *number(element, "y", true)};
      node.name = optional_text(element, "name");
      node.level = optional_text(element, "level");
      graph.nodes.push_back(std::move(node));
    });
  }

  void read_corridors(const XMLElement& section, model::Graph& graph) {
    check_attributes(section, {});
    for_each_child(section, [&](const XMLElement& element) {
      if (std::string_view(element.Name()) != "corridor") unknown_child(section, element, "corridor");
      graph.corridors.push_back(read_corridor(element));
    });
  }

  model::Corridor read_corridor(const XMLElement& element) {
    check_attributes(element, {"id", "from", "to", "width", "length", "oneway", "name", "vertical", "shaft"});
    model::Corridor corridor;
    corridor.id = text_attribute(element, "id");
    corridor.from = text_attribute(element, "from");
    corridor.to = text_attribute(element, "to");
    corridor.width = number(element, "width", false);
    corridor.measured_length = number(element, "length", false);
    corridor.oneway = boolean(element, "oneway").value_or(false);
    corridor.name = optional_text(element, "name");
    if (auto kind_text = optional_text(element, "vertical")) {
      auto kind = model::parse_vertical_kind(*kind_text);
      if (!kind)
        fail(element.GetLineNum(), "corridor",
             "vertical=\"" + *kind_text + "\" is not one of lift, stairs, ramp, escalator");
      corridor.vertical = model::VerticalLink{*kind, optional_text(element, "shaft").value_or("")};
    } else if (element.Attribute("shaft")) {
      fail(element.GetLineNum(), "corridor", "shaft= without vertical= (say which kind of link it is)");
    }
    for_each_child(element, [&](const XMLElement& child) {
      std::string_view name = child.Name();
      for_each_child(child, [&](const XMLElement& inner) { unknown_child(child, inner, "nothing"); });
      if (name == "point") {
        check_attributes(child, {"x", "y"});
        corridor.geometry.emplace_back(*number(child, "x", true), *number(child, "y", true));
      } else if (name == "source") {
        check_attributes(child, {"id"});
        corridor.provenance.push_back(text_attribute(child, "id"));
      } else {
        unknown_child(element, child, "point, source");
      }
    });
    return corridor;
  }

  const std::string& source_;
};

/// Builds the text of one element: name, then attributes in the order they are added.
class ElementWriter {
 public:
  ElementWriter(std::string& out, int depth, std::string_view name) : out_(out) {
    out_.append(static_cast<std::size_t>(depth) * 2, ' ');
    out_ += '<';
    out_ += name;
  }
  ElementWriter& text(std::string_view name, std::string_view value) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    out_ += detail::xml_escape(value);
    out_ += '"';
    return *this;
  }
  ElementWriter& optional_text(std::string_view name, const std::optional<std::string>& value) {
    return value ? text(name, *value) : *this;
  }
  ElementWriter& number(std::string_view name, double value) { return text(name, detail::format_shortest(value)); }
  ElementWriter& optional_number(std::string_view name, const std::optional<double>& value) {
    return value ? number(name, *value) : *this;
  }
  void close_empty() { out_ += "/>\n"; }
  void open() { out_ += ">\n"; }

 private:
  std::string& out_;
};

void close_element(std::string& out, int depth, std::string_view name) {
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
  out += "</";
  out += name;
  out += ">\n";
}

void write_corridor(std::string& out, const model::Corridor& corridor) {
  ElementWriter element(out, 2, "corridor");
  element.text("id", corridor.id).text("from", corridor.from).text("to", corridor.to);
  element.optional_number("width", corridor.width).optional_number("length", corridor.measured_length);
  if (corridor.oneway) element.text("oneway", "true");
  element.optional_text("name", corridor.name);
  if (corridor.vertical) {
    element.text("vertical", model::to_string(corridor.vertical->kind));
    if (!corridor.vertical->shaft.empty()) element.text("shaft", corridor.vertical->shaft);
  }
  if (corridor.geometry.empty() && corridor.provenance.empty()) return element.close_empty();
  element.open();
  for (const auto& point : corridor.geometry) ElementWriter(out, 3, "point").number("x", point.x()).number("y", point.y()).close_empty();
  for (const auto& source : corridor.provenance) ElementWriter(out, 3, "source").text("id", source).close_empty();
  close_element(out, 2, "corridor");
}

}  // namespace

model::Graph parse_native(std::string_view text, const std::string& source) {
  // Most files are in the subset the one-pass reader knows; anything else (and every error)
  // goes through tinyxml2 (docs/performance.md).
  if (!detail::is_blank(text) && !detail::first_nul_line(text))
    if (auto graph = detail::parse_native_fast(text)) return std::move(*graph);
  return NativeReader(source).read(text);
}

model::Graph detail::parse_native_full(std::string_view text, const std::string& source) {
  return NativeReader(source).read(text);
}

std::string write_native(const model::Graph& graph) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  ElementWriter root(out, 0, "routegraph");
  root.text("version", std::to_string(kNativeVersion));
  if (!graph.name.empty()) root.text("name", graph.name);
  if (graph.origin) root.text("georeferenced", "true");
  root.open();
  if (graph.origin) {
    ElementWriter origin(out, 1, "origin");
    origin.number("lat", graph.origin->lat).number("lon", graph.origin->lon);
    if (graph.origin->alt != 0.0) origin.number("alt", graph.origin->alt);
    origin.close_empty();
  }
  if (!graph.levels.empty()) {
    ElementWriter(out, 1, "levels").open();
    for (const auto& level : graph.levels)
      ElementWriter(out, 2, "level")
          .text("id", level.id)
          .optional_number("elevation", level.elevation)
          .optional_text("name", level.name)
          .close_empty();
    close_element(out, 1, "levels");
  }
  if (graph.nodes.empty()) {
    ElementWriter(out, 1, "nodes").close_empty();
  } else {
    ElementWriter(out, 1, "nodes").open();
    for (const auto& node : graph.nodes)
      ElementWriter(out, 2, "node")
          .text("id", node.id)
          .number("x", node.position.x())
          .number("y", node.position.y())
          .optional_text("name", node.name)
          .optional_text("level", node.level)
          .close_empty();
    close_element(out, 1, "nodes");
  }
  if (graph.corridors.empty()) {
    ElementWriter(out, 1, "corridors").close_empty();
  } else {
    ElementWriter(out, 1, "corridors").open();
    for (const auto& corridor : graph.corridors) write_corridor(out, corridor);
    close_element(out, 1, "corridors");
  }
  close_element(out, 0, "routegraph");
  return out;
}

}  // namespace routegraph::io
