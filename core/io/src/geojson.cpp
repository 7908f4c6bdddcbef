// Graph GeoJSON (RFC 7946, WGS84 lon/lat; docs/format.md "Graph GeoJSON").
#include <cmath>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/io/formats.hpp"
#include "text.hpp"

namespace routegraph::io {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

/// Ends of a LineString this close (metres) to their nodes count as lying on them: absorbs the
/// rounding of written coordinates (1e-9 degree is about 0.1 mm).
constexpr double kEndTolerance = 1e-3;
/// Written coordinates are rounded to 1 / kDegreesScale degree: below 0.1 mm, and short numbers.
constexpr double kDegreesScale = 1e9;


class GeojsonReader {
 public:
  GeojsonReader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  model::Graph read() {
    if (detail::is_blank(text_)) throw InputError(source_, 1, "", "empty file, expected a GeoJSON FeatureCollection");
    const Json root = parse();
    if (!root.is_object() || root.value("type", Json()) != "FeatureCollection")
      throw InputError(source_, std::nullopt, "top level",
                       "not a GeoJSON FeatureCollection (expected an object with \"type\": \"FeatureCollection\")");
    model::Graph graph;
    if (auto it = root.find("name"); it != root.end() && !it->is_null()) {
      if (!it->is_string()) throw InputError(source_, std::nullopt, "top level", "\"name\" must be a string");
      graph.name = it->get<std::string>();
    }
    if (auto it = root.find("origin"); it != root.end()) graph.origin = read_origin(*it);
    if (auto it = root.find("levels"); it != root.end() && !it->is_null()) graph.levels = read_levels(*it);
    auto features = root.find("features");
    if (features == root.end() || !features->is_array())
      throw InputError(source_, std::nullopt, "top level", "missing \"features\" array");

    std::vector<std::size_t> node_features, corridor_features;
    for (std::size_t i = 0; i < features->size(); ++i) {
      const std::string kind = feature_kind((*features)[i], i);
      (kind == "node" ? node_features : corridor_features).push_back(i);
    }
    if (!graph.origin) graph.origin = origin_from_first_position(*features, node_features, corridor_features);
    if (!graph.origin) return graph;  // no features at all: nothing to place
    graph.georeferenced = true;
    frame_.emplace(*graph.origin);

    for (std::size_t i : node_features) graph.nodes.push_back(read_node((*features)[i], i));
    std::unordered_map<std::string, const model::Node*> nodes_by_id;
    for (const auto& node : graph.nodes) nodes_by_id.emplace(node.id, &node);  // first wins, like Topology
    for (std::size_t i : corridor_features) graph.corridors.push_back(read_corridor((*features)[i], i, nodes_by_id));
    return graph;
  }

 private:
  Json parse() const {
    try {
      return Json::parse(text_.begin(), text_.end());
    } catch (const Json::parse_error& error) {
      const auto position = detail::position_of(text_, error.byte > 0 ? error.byte - 1 : 0);
      std::string detail = error.what();
      // nlohmann prefixes "[json.exception...] parse error at line L, column C: "; keep the rest.
      if (auto column = detail.find("column "); column != std::string::npos)
        if (auto colon = detail.find(": ", column); colon != std::string::npos) detail = detail.substr(colon + 2);
      throw InputError(source_, position.line, "",
                       "column " + std::to_string(position.column) + ": invalid JSON: " + detail);
    }
  }

  [[noreturn]] void fail(std::size_t index, const Json& feature, const std::string& message) const {
    std::string element = "feature #" + std::to_string(index + 1);
    if (feature.is_object())
      if (auto properties = feature.find("properties"); properties != feature.end() && properties->is_object())
        if (auto id = properties->find("id"); id != properties->end() && id->is_string())
          element += " (id '" + id->get<std::string>() + "')";
    throw InputError(source_, std::nullopt, element, message);
  }

  model::GeoOrigin read_origin(const Json& value) const {
    auto number = [&](const char* key, bool required) -> std::optional<double> {
      auto it = value.find(key);
      if (it == value.end() || it->is_null()) {
        if (required) throw InputError(source_, std::nullopt, "origin", std::string("missing \"") + key + "\"");
        return std::nullopt;
      }
      if (!it->is_number()) throw InputError(source_, std::nullopt, "origin", std::string("\"") + key + "\" must be a number");
      return it->get<double>();
    };
    if (!value.is_object())
      throw InputError(source_, std::nullopt, "origin", "must be an object {\"lat\", \"lon\", \"alt\"}");
    model::GeoOrigin origin{*number("lat", true), *number("lon", true), number("alt", false).value_or(0.0)};
    if (!geo::is_valid_latlon(origin.lat, origin.lon))
      throw InputError(source_, std::nullopt, "origin",
                       "lat/lon out of range: lat must be in [-90, 90], lon in [-180, 180]");
    return origin;
  }

  /// "levels": [{"id": "0", "elevation": 0.0, "name": "Ground floor"}, ...]
  std::vector<model::Level> read_levels(const Json& value) const {
    if (!value.is_array()) throw InputError(source_, std::nullopt, "levels", "must be an array of {\"id\", \"elevation\", \"name\"}");
    std::vector<model::Level> levels;
    for (std::size_t i = 0; i < value.size(); ++i) {
      const Json& entry = value[i];
      const std::string element = "levels[" + std::to_string(i) + "]";
      if (!entry.is_object()) throw InputError(source_, std::nullopt, element, "must be an object {\"id\", \"elevation\", \"name\"}");
      model::Level level;
      const auto id = entry.find("id");
      if (id == entry.end() || !(id->is_string() || id->is_number()))
        throw InputError(source_, std::nullopt, element, "needs an \"id\" (a string or number)");
      level.id = id->is_string() ? id->get<std::string>() : id->dump();
      if (auto it = entry.find("elevation"); it != entry.end() && !it->is_null()) {
        if (!it->is_number()) throw InputError(source_, std::nullopt, element, "\"elevation\" must be a number (metres)");
        level.elevation = it->get<double>();
      }
      if (auto it = entry.find("name"); it != entry.end() && !it->is_null()) {
        if (!it->is_string()) throw InputError(source_, std::nullopt, element, "\"name\" must be a string");
        level.name = it->get<std::string>();
      }
      levels.push_back(std::move(level));
    }
    return levels;
  }

  const Json& properties(const Json& feature, std::size_t index) const {
    if (!feature.is_object() || feature.value("type", Json()) != "Feature")
      fail(index, feature, "not a GeoJSON Feature object");
    auto it = feature.find("properties");
    if (it == feature.end() || !it->is_object()) fail(index, feature, "has no \"properties\" object");
    return *it;
  }

  std::string feature_kind(const Json& feature, std::size_t index) const {
    const Json& props = properties(feature, index);
    auto kind = props.find("kind");
    if (kind == props.end() || !kind->is_string())
      fail(index, feature, "has no \"kind\" property (\"node\" or \"corridor\")");
    const std::string text = kind->get<std::string>();
    if (text != "node" && text != "corridor")
      fail(index, feature, "unknown kind '" + text + "' (expected \"node\" or \"corridor\")");
    const std::string expected = text == "node" ? "Point" : "LineString";
    auto geometry = feature.find("geometry");
    if (geometry == feature.end() || !geometry->is_object() || geometry->value("type", Json()) != expected)
      fail(index, feature, "a " + text + " needs a " + expected + " geometry");
    if (!geometry->contains("coordinates")) fail(index, feature, "geometry has no \"coordinates\"");
    return text;
  }

  /// [lon, lat] (an altitude, if any, is ignored), checked for range.
  geo::GeoPoint position(const Json& value, std::size_t index, const Json& feature) const {
    if (!value.is_array() || value.size() < 2 || !value[0].is_number() || !value[1].is_number())
      fail(index, feature, "a position must be an array [lon, lat] of numbers, not " + value.dump());
    geo::GeoPoint point{value[1].get<double>(), value[0].get<double>(), 0.0};
    if (!geo::is_valid_latlon(point.lat, point.lon))
      fail(index, feature, "position " + value.dump() + " out of range: lon must be in [-180, 180], lat in [-90, 90]");
    return point;
  }

  const Json& coordinates(const Json& feature) const { return feature.at("geometry").at("coordinates"); }

  std::optional<model::GeoOrigin> origin_from_first_position(const Json& features, const std::vector<std::size_t>& nodes,
                                                             const std::vector<std::size_t>& corridors) const {
    geo::GeoPoint first;
    if (!nodes.empty()) {
      first = position(coordinates(features[nodes.front()]), nodes.front(), features[nodes.front()]);
    } else if (!corridors.empty()) {
      const Json& line = coordinates(features[corridors.front()]);
      if (!line.is_array() || line.empty()) fail(corridors.front(), features[corridors.front()], "empty LineString");
      first = position(line[0], corridors.front(), features[corridors.front()]);
    } else {
      return std::nullopt;
    }
    return model::GeoOrigin{first.lat, first.lon, 0.0};
  }

  model::Vec2 local(const Json& value, std::size_t index, const Json& feature) const {
    const geo::GeoPoint p = position(value, index, feature);
    return frame_->to_local_xy(p.lat, p.lon);
  }

  std::string required_string(const Json& feature, std::size_t index, const char* key) const {
    const Json& props = feature.at("properties");
    auto it = props.find(key);
    if (it == props.end() || it->is_null()) fail(index, feature, std::string("missing property \"") + key + "\"");
    if (!it->is_string()) fail(index, feature, std::string("property \"") + key + "\" must be a string");
    return it->get<std::string>();
  }

  /// An optional property; null counts as absent. `check` names the JSON type wanted.
  const Json* optional(const Json& feature, std::size_t index, const char* key, bool (Json::*check)() const noexcept,
                       const char* wanted) const {
    const Json& props = feature.at("properties");
    auto it = props.find(key);
    if (it == props.end() || it->is_null()) return nullptr;
    if (!((*it).*check)()) fail(index, feature, std::string("property \"") + key + "\" must be " + wanted);
    return &*it;
  }

  model::Node read_node(const Json& feature, std::size_t index) const {
    model::Node node;
    node.id = required_string(feature, index, "id");
    if (const Json* name = optional(feature, index, "name", &Json::is_string, "a string")) node.name = name->get<std::string>();
    if (const Json* level = optional(feature, index, "level", &Json::is_primitive, "a string or number"))
      node.level = level->is_string() ? level->get<std::string>() : level->dump();  // "level": 1 means "1"
    node.position = local(coordinates(feature), index, feature);
    return node;
  }

  model::Corridor read_corridor(const Json& feature, std::size_t index,
                                const std::unordered_map<std::string, const model::Node*>& nodes_by_id) const {
    model::Corridor corridor;
    corridor.id = required_string(feature, index, "id");
    corridor.from = required_string(feature, index, "from");
    corridor.to = required_string(feature, index, "to");
    if (const Json* width = optional(feature, index, "width", &Json::is_number, "a number")) corridor.width = width->get<double>();
    if (const Json* length = optional(feature, index, "length", &Json::is_number, "a number"))
      corridor.measured_length = length->get<double>();
    if (const Json* oneway = optional(feature, index, "oneway", &Json::is_boolean, "true or false")) corridor.oneway = oneway->get<bool>();
    if (const Json* name = optional(feature, index, "name", &Json::is_string, "a string")) corridor.name = name->get<std::string>();
    if (const Json* sources = optional(feature, index, "sources", &Json::is_array, "an array of strings")) {
      for (const Json& source : *sources) {
        if (!source.is_string()) fail(index, feature, "property \"sources\" must be an array of strings");
        corridor.provenance.push_back(source.get<std::string>());
      }
    }
    if (const Json* vertical = optional(feature, index, "vertical", &Json::is_string, "a string")) {
      const auto kind = model::parse_vertical_kind(vertical->get<std::string>());
      if (!kind)
        fail(index, feature, "property \"vertical\" is '" + vertical->get<std::string>() +
                                 "', not one of lift, stairs, ramp, escalator");
      corridor.vertical = model::VerticalLink{*kind, ""};
      if (const Json* shaft = optional(feature, index, "shaft", &Json::is_string, "a string"))
        corridor.vertical->shaft = shaft->get<std::string>();
    } else if (optional(feature, index, "shaft", &Json::is_string, "a string")) {
      fail(index, feature, "property \"shaft\" without \"vertical\" (say which kind of link it is)");
    }
    const Json& line = coordinates(feature);
    if (!line.is_array() || line.size() < 2) fail(index, feature, "a LineString needs at least 2 positions");
    std::vector<model::Vec2> points;
    for (const Json& value : line) points.push_back(local(value, index, feature));

    auto node_position = [&](const std::string& id) -> const model::Vec2* {
      auto it = nodes_by_id.find(id);
      return it == nodes_by_id.end() ? nullptr : &it->second->position;
    };
    const model::Vec2* from = node_position(corridor.from);
    const model::Vec2* to = node_position(corridor.to);
    const bool starts_at_from = from && (points.front() - *from).norm() <= kEndTolerance;
    const bool ends_at_to = to && (points.back() - *to).norm() <= kEndTolerance;
    if (points.size() == 2 && starts_at_from && ends_at_to) return corridor;  // the straight segment
    // Snap ends that lie on their nodes, so that rounding is not mistaken for a defect; keep
    // ends that do not, so that validation can report them.
    if (starts_at_from) points.front() = *from;
    if (ends_at_to) points.back() = *to;
    corridor.geometry = std::move(points);
    return corridor;
  }

  std::string_view text_;
  const std::string& source_;
  std::optional<geo::LocalFrame> frame_;
};

double require_finite(double value, const std::string& what) {
  if (!std::isfinite(value))
    throw ContractError(what + " is " + detail::format_shortest(value) + "; GeoJSON can only hold finite numbers");
  return value;
}

OrderedJson geo_position(const geo::LocalFrame& frame, const model::Vec2& local, const std::string& what) {
  require_finite(local.x(), what + " x");
  require_finite(local.y(), what + " y");
  const geo::GeoPoint point = frame.to_geo(local);
  // Dividing the rounded integer gives the double nearest to the 9-decimal value, which then
  // prints with at most 9 decimals.
  auto quantise = [](double degrees) { return std::round(degrees * kDegreesScale) / kDegreesScale; };
  return OrderedJson::array({quantise(point.lon), quantise(point.lat)});
}

OrderedJson feature(OrderedJson properties, const char* geometry_type, OrderedJson coordinates) {
  OrderedJson out;
  out["type"] = "Feature";
  out["properties"] = std::move(properties);
  out["geometry"] = OrderedJson{{"type", geometry_type}, {"coordinates", std::move(coordinates)}};
  return out;
}

OrderedJson node_feature(const geo::LocalFrame& frame, const model::Node& node) {
  OrderedJson properties{{"kind", "node"}, {"id", node.id}};
  if (node.name) properties["name"] = *node.name;
  if (node.level) properties["level"] = *node.level;
  return feature(std::move(properties), "Point", geo_position(frame, node.position, "node '" + node.id + "' position"));
}

OrderedJson corridor_feature(const geo::LocalFrame& frame, const model::Graph& graph, const model::Corridor& corridor) {
  const std::string what = "corridor '" + corridor.id + "'";
  OrderedJson properties{{"kind", "corridor"}, {"id", corridor.id}, {"from", corridor.from}, {"to", corridor.to}};
  if (corridor.width) properties["width"] = require_finite(*corridor.width, what + " width");
  properties["oneway"] = corridor.oneway;
  if (corridor.measured_length) properties["length"] = require_finite(*corridor.measured_length, what + " length");
  if (corridor.name) properties["name"] = *corridor.name;
  if (!corridor.provenance.empty()) properties["sources"] = corridor.provenance;
  if (corridor.vertical) {
    properties["vertical"] = model::to_string(corridor.vertical->kind);
    if (!corridor.vertical->shaft.empty()) properties["shaft"] = corridor.vertical->shaft;
  }
  OrderedJson line = OrderedJson::array();
  for (const auto& point : model::corridor_polyline(graph, corridor)) line.push_back(geo_position(frame, point, what + " point"));
  return feature(std::move(properties), "LineString", std::move(line));
}

}  // namespace

model::Graph parse_geojson(std::string_view text, const std::string& source) {
  return GeojsonReader(text, source).read();
}

std::string write_geojson(const model::Graph& graph) {
  if (!graph.origin)
    throw ContractError("graph" + (graph.name.empty() ? std::string() : " '" + graph.name + "'") +
                        " has no geo origin, so it cannot be written as GeoJSON; set one first with "
                        "`routegraph set GRAPH origin LAT,LON`");
  const geo::LocalFrame frame(*graph.origin);
  const auto& origin = *graph.origin;
  // One member or feature per line: stable, diff-friendly, and still valid JSON.
  std::string out = "{\n  \"type\": \"FeatureCollection\",\n";
  if (!graph.name.empty()) out += "  \"name\": " + OrderedJson(graph.name).dump() + ",\n";
  const OrderedJson origin_json{{"lat", origin.lat}, {"lon", origin.lon}, {"alt", require_finite(origin.alt, "origin alt")}};
  out += "  \"origin\": " + origin_json.dump() + ",\n";
  if (!graph.levels.empty()) {
    OrderedJson levels = OrderedJson::array();
    for (const model::Level& level : graph.levels) {
      OrderedJson entry{{"id", level.id}};
      if (level.elevation) entry["elevation"] = require_finite(*level.elevation, "level '" + level.id + "' elevation");
      if (level.name) entry["name"] = *level.name;
      levels.push_back(std::move(entry));
    }
    out += "  \"levels\": " + levels.dump() + ",\n";
  }
  out += "  \"features\": [";
  bool first = true;
  auto append = [&](const OrderedJson& item) {
    out += first ? "\n    " : ",\n    ";
    out += item.dump();
    first = false;
  };
  for (const auto& node : graph.nodes) append(node_feature(frame, node));
  for (const auto& corridor : graph.corridors) append(corridor_feature(frame, graph, corridor));
  out += first ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace routegraph::io
