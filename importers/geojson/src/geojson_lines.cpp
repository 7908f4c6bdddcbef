// GeoJSON LineString / MultiLineString features -> SourceLines (geojson_lines.hpp).
#include "routegraph/importers/geojson/geojson_lines.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "routegraph/error.hpp"
#include "routegraph/io/formats.hpp"
#include "routegraph/importers/polylines/wgs84_lines.hpp"

namespace routegraph::importers {
namespace {

using Json = nlohmann::json;

std::string number_text(const Json& value) {
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  if (value.is_number_float()) {
    const double x = value.get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    return value.dump();
  }
  return value.get<std::string>();
}

/// The string member `key` of an object, "" if absent or not a string.
std::string string_member(const Json& object, const char* key) {
  if (!object.is_object()) return "";
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : "";
}

class LinesReader {
 public:
  LinesReader(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  GeojsonLines read(const GeojsonLinesOptions& options) {
    const Json root = parse();
    if (!root.is_object()) fail_top("expected a GeoJSON object (FeatureCollection, Feature or geometry)");
    const std::string type = string_member(root, "type");
    if (root.contains("origin")) result_.report.looks_like_graph_geojson = true;
    if (type == "FeatureCollection") {
      const auto features = root.find("features");
      if (features == root.end() || !features->is_array()) fail_top("FeatureCollection without a \"features\" array");
      for (std::size_t i = 0; i < features->size(); ++i) read_feature((*features)[i], i);
    } else if (type == "Feature") {
      read_feature(root, 0);
    } else if (!type.empty()) {
      ++result_.report.features;
      SourceLine attributes;
      attributes.id = "geojson:0";
      read_geometry(root, attributes, false, "geometry");
    } else {
      fail_top("no \"type\" member: not GeoJSON");
    }
    result_.report.lines = result_.lines.size();
    result_.origin = choose_origin(result_.lines, options.origin);
    if (result_.origin) place_in_local_frame(result_.lines, *result_.origin);
    return std::move(result_);
  }

 private:
  Json parse() const {
    // The JSON parser stops at a NUL byte: binary junk after the JSON would pass unseen.
    if (const auto nul = text_.find('\0'); nul != std::string_view::npos)
      throw InputError(source_, line_at(nul), "", "binary data (NUL byte), not JSON");
    try {
      return Json::parse(text_.begin(), text_.end());
    } catch (const Json::out_of_range&) {  // a number beyond the double range, e.g. 1e400
      throw InputError(source_, std::nullopt, "", "malformed JSON: a number beyond the double range");
    } catch (const Json::parse_error& error) {
      const std::size_t at = std::min<std::size_t>(error.byte > 0 ? error.byte - 1 : 0, text_.size());
      const int line = line_at(at);
      std::string what = error.what();
      if (const auto colon = what.rfind(": "); colon != std::string::npos) what = what.substr(colon + 2);
      throw InputError(source_, line, "", "malformed JSON: " + what);
    }
  }

  int line_at(std::size_t at) const {
    return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }

  [[noreturn]] void fail_top(const std::string& message) const {
    throw InputError(source_, std::nullopt, "top level", message);
  }
  [[noreturn]] void fail(const std::string& element, const std::string& message) const {
    throw InputError(source_, std::nullopt, element, message);
  }

  void read_feature(const Json& feature, std::size_t index) {
    const std::string element = "feature " + std::to_string(index);
    if (!feature.is_object() || string_member(feature, "type") != "Feature") fail(element, "not a GeoJSON Feature object");
    ++result_.report.features;
    SourceLine attributes;
    bool reverse = false;
    attributes.id = "geojson:" + std::to_string(index);
    if (const auto id = feature.find("id"); id != feature.end() && (id->is_string() || id->is_number()))
      attributes.id = "geojson:" + number_text(*id);
    if (const auto props = feature.find("properties"); props != feature.end() && !props->is_null()) {
      if (!props->is_object()) fail(element, "\"properties\" must be an object or null");
      reverse = read_properties(*props, element, attributes);
    }
    const auto geometry = feature.find("geometry");
    if (geometry == feature.end() || geometry->is_null()) {
      ++result_.report.skipped["null"];
      return;
    }
    read_geometry(*geometry, attributes, reverse, element);
  }

  /// Fills the line's attributes; true if the line is one-way against its drawing order.
  bool read_properties(const Json& props, const std::string& element, SourceLine& line) {
    bool reverse = false;
    if (const std::string kind = string_member(props, "kind"); kind == "node" || kind == "corridor")
      result_.report.looks_like_graph_geojson = true;
    if (const auto id = props.find("id"); id != props.end() && (id->is_string() || id->is_number()))
      line.id = "geojson:" + number_text(*id);
    if (const auto width = props.find("width"); width != props.end() && !width->is_null()) {
      if (width->is_number() && std::isfinite(width->get<double>()) && width->get<double>() > 0)
        line.width = width->get<double>();
      else if (width->is_string())
        line.width = parse_width_m(width->get<std::string>());
      if (!line.width) ++result_.report.widths_ignored;
    }
    if (const auto oneway = props.find("oneway"); oneway != props.end() && !oneway->is_null()) {
      Oneway direction = Oneway::none;
      if (oneway->is_boolean()) direction = oneway->get<bool>() ? Oneway::forward : Oneway::none;
      else if (oneway->is_number() || oneway->is_string()) direction = parse_oneway(number_text(*oneway));
      else fail(element, "\"oneway\" must be a boolean, number or string");
      line.oneway = direction != Oneway::none;
      reverse = direction == Oneway::reverse;
    }
    if (const auto level = props.find("level"); level != props.end() && !level->is_null()) {
      if (!level->is_string() && !level->is_number()) fail(element, "\"level\" must be a string or number");
      line.level = number_text(*level);
    }
    if (const auto name = props.find("name"); name != props.end() && !name->is_null()) {
      if (!name->is_string()) fail(element, "\"name\" must be a string");
      line.name = name->get<std::string>();
    }
    return reverse;
  }

  void read_geometry(const Json& geometry, const SourceLine& attributes, bool reverse, const std::string& element) {
    if (!geometry.is_object() || !geometry.contains("type") || !geometry["type"].is_string())
      fail(element, "\"geometry\" must be a GeoJSON geometry object with a \"type\"");
    const std::string type = geometry["type"].get<std::string>();
    if (type == "GeometryCollection") {
      const auto parts = geometry.find("geometries");
      if (parts == geometry.end() || !parts->is_array()) fail(element, "GeometryCollection without \"geometries\" array");
      for (const Json& part : *parts) read_geometry(part, attributes, reverse, element);
      return;
    }
    if (type != "LineString" && type != "MultiLineString") {
      ++result_.report.skipped[type];
      return;
    }
    const auto coordinates = geometry.find("coordinates");
    if (coordinates == geometry.end() || !coordinates->is_array()) fail(element, type + " without \"coordinates\" array");
    if (type == "LineString") {
      add_line(*coordinates, attributes, reverse, element);
    } else {
      for (const Json& part : *coordinates) add_line(part, attributes, reverse, element);
    }
  }

  void add_line(const Json& positions, const SourceLine& attributes, bool reverse, const std::string& element) {
    if (!positions.is_array() || positions.size() < 2) fail(element, "a line needs an array of at least 2 positions");
    SourceLine line = attributes;
    line.points.reserve(positions.size());
    for (std::size_t k = 0; k < positions.size(); ++k) {
      const Json& p = positions[k];
      const std::string where = "position " + std::to_string(k);
      if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
        fail(element, where + " is not [lon, lat] numbers");
      const double lon = p[0].get<double>(), lat = p[1].get<double>();
      if (!(std::isfinite(lon) && lon >= -180.0 && lon <= 180.0))
        fail(element, where + ": lon " + p[0].dump() + " out of range [-180, 180] (positions are [lon, lat])");
      if (!(std::isfinite(lat) && lat >= -90.0 && lat <= 90.0))
        fail(element, where + ": lat " + p[1].dump() + " out of range [-90, 90] (positions are [lon, lat])");
      line.points.emplace_back(lon, lat);
    }
    if (reverse) std::reverse(line.points.begin(), line.points.end());
    result_.lines.push_back(std::move(line));
  }

  std::string_view text_;
  std::string source_;
  GeojsonLines result_;
};

}  // namespace

GeojsonLines parse_geojson_lines(std::string_view text, const std::string& source,
                                       const GeojsonLinesOptions& options) {
  return LinesReader(text, source).read(options);
}

GeojsonLines read_geojson_lines(const std::filesystem::path& path, const GeojsonLinesOptions& options) {
  return parse_geojson_lines(io::read_file(path), path.string(), options);
}

}  // namespace routegraph::importers
