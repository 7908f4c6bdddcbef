// Graph GeoJSON (RFC 7946, WGS84 lon/lat; docs/format.md "Graph GeoJSON").
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <array>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"
#include "routegraph/io/formats.hpp"
#include "geojson_typed.hpp"
#include "json_stream.hpp"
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


/// Reads graph GeoJSON in one streaming pass (json_stream.hpp): a feature of the usual shape is
/// read straight into a node or corridor by the typed reader (geojson_typed.hpp, add_typed());
/// any other is built alone as a small JSON tree, converted by read_feature() and dropped, so
/// the whole document is never held as a tree. Positions stay in degrees (x = lon, y = lat) until the end, when the origin
/// is known (it may follow the features, or be the first node's position) and place() converts
/// them to the local frame.
///
/// Errors keep the order of a reader that checks the whole tree in turn: syntax anywhere first,
/// then the top level, then every feature's kind and geometry type, then the implicit origin,
/// then nodes, then corridors; within a stage the first feature in file order.
class GeojsonReader {
 public:
  GeojsonReader(std::string_view text, const std::string& source, bool typed) : text_(text), source_(source), typed_(typed) {}

  model::Graph read() {
    if (detail::is_blank(text_)) throw InputError(source_, 1, "", "empty file, expected a GeoJSON FeatureCollection");
    // The JSON parser stops at a NUL byte: binary junk after the JSON would pass unseen.
    if (auto line = detail::first_nul_line(text_)) throw InputError(source_, *line, "", "binary data (NUL byte), not JSON");
    detail::ElementReader read_typed;
    if (typed_)
      read_typed = [&](detail::JsonScanner& scan, std::size_t index) {
        if (!typed_reader_.read(scan)) return false;
        add_typed(index);
        return true;
      };
    detail::JsonStreamResult stream = detail::stream_json_array(
        text_, "features", [&](Json& feature, std::size_t index) { read_feature(feature, index); }, read_typed);
    if (stream.syntax_error) throw syntax_error(*stream.syntax_error);
    const Json& root = stream.rest;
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
    if (!stream.array_streamed) throw InputError(source_, std::nullopt, "top level", "missing \"features\" array");

    if (errors_[kKindStage]) throw *errors_[kKindStage];
    if (!graph.origin) {
      const std::optional<InputError>& first_position = seen_node_ ? errors_[kFirstNodeStage] : errors_[kFirstCorridorStage];
      if (first_position) throw *first_position;
      if (seen_node_ || seen_corridor_) graph.origin = model::GeoOrigin{first_position_.lat, first_position_.lon, 0.0};
    }
    if (!graph.origin) return graph;  // no features at all: nothing to place
    for (std::size_t stage = kNodeStage; stage < errors_.size(); ++stage)
      if (errors_[stage]) throw *errors_[stage];
    place(graph);
    return graph;
  }

 private:
  /// Error stages, in the order reported (see the class comment).
  enum Stage : std::size_t { kKindStage, kFirstNodeStage, kFirstCorridorStage, kNodeStage, kCorridorStage, kStages };

  InputError syntax_error(const detail::JsonSyntaxError& error) const {
    const auto position = detail::position_of(text_, error.byte > 0 ? error.byte - 1 : 0);
    // A number beyond the double range, e.g. 1e400 (nlohmann's out_of_range.406).
    if (error.message.find("out_of_range.406") != std::string::npos)
      return InputError(source_, position.line, "", "invalid JSON: a number beyond the double range");
    std::string detail = error.message;
    // nlohmann prefixes "[json.exception...] parse error at line L, column C: "; keep the rest.
    if (auto column = detail.find("column "); column != std::string::npos)
      if (auto colon = detail.find(": ", column); colon != std::string::npos) detail = detail.substr(colon + 2);
    return InputError(source_, position.line, "", "column " + std::to_string(position.column) + ": invalid JSON: " + detail);
  }

  /// Runs one check of a feature; its first InputError of a stage is kept for read() to report.
  template <typename Check>
  void record(Stage stage, Check&& check) {
    try {
      check();
    } catch (InputError& error) {
      if (!errors_[stage]) errors_[stage] = std::move(error);
    }
  }

  /// One element of "features": kind and geometry type checked, then converted into nodes_ or
  /// corridors_ (positions in degrees). Failures are recorded by stage, not thrown.
  void read_feature(Json& feature, std::size_t index) {
    if (index == 0) reset();  // a repeated "features" key: the last array counts
    std::string kind;
    record(kKindStage, [&] { kind = feature_kind(feature, index); });
    if (kind.empty() || errors_[kKindStage]) return;  // the kind stage fails anyway: stop converting
    if (kind == "node") {
      if (!seen_node_) record(kFirstNodeStage, [&] { first_position_ = position(coordinates(feature), index, feature); });
      seen_node_ = true;
      record(kNodeStage, [&] { nodes_.push_back(read_node(feature, index)); });
    } else {
      if (!seen_corridor_ && !seen_node_)
        record(kFirstCorridorStage, [&] {
          const Json& line = coordinates(feature);
          if (!line.is_array() || line.empty()) fail(index, feature, "empty LineString");
          first_position_ = position(line[0], index, feature);
        });
      seen_corridor_ = true;
      record(kCorridorStage, [&] { corridors_.push_back(read_corridor(feature, index)); });
    }
  }

  /// What read_feature() does with a feature the typed reader read (it has no errors).
  void add_typed(std::size_t index) {
    if (index == 0) reset();
    if (errors_[kKindStage]) return;  // as read_feature(): the kind stage fails anyway
    if (typed_reader_.is_node) {
      const model::Vec2& degrees = typed_reader_.node.position;
      if (!seen_node_) first_position_ = geo::GeoPoint{degrees.y(), degrees.x(), 0.0};
      seen_node_ = true;
      nodes_.push_back(std::move(typed_reader_.node));
    } else {
      const model::Vec2& degrees = typed_reader_.corridor.geometry.front();
      if (!seen_corridor_ && !seen_node_) first_position_ = geo::GeoPoint{degrees.y(), degrees.x(), 0.0};
      seen_corridor_ = true;
      corridors_.push_back(std::move(typed_reader_.corridor));
    }
  }

  void reset() {
    nodes_.clear();
    corridors_.clear();
    errors_ = {};
    seen_node_ = seen_corridor_ = false;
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

  /// A checked position in degrees, x = lon, y = lat: place() turns it into local metres.
  model::Vec2 degrees(const Json& value, std::size_t index, const Json& feature) const {
    const geo::GeoPoint p = position(value, index, feature);
    return {p.lon, p.lat};
  }

  /// A required string property (a copy: fail() names the feature by its "id").
  std::string required_string(const Json& feature, std::size_t index, const char* key) const {
    const Json& props = feature.at("properties");
    auto it = props.find(key);
    if (it == props.end() || it->is_null()) fail(index, feature, std::string("missing property \"") + key + "\"");
    if (!it->is_string()) fail(index, feature, std::string("property \"") + key + "\" must be a string");
    return it->get<std::string>();
  }

  /// An optional property; null counts as absent. `check` names the JSON type wanted.
  Json* optional(Json& feature, std::size_t index, const char* key, bool (Json::*check)() const noexcept,
                 const char* wanted) const {
    Json& props = feature.at("properties");
    auto it = props.find(key);
    if (it == props.end() || it->is_null()) return nullptr;
    if (!((*it).*check)()) fail(index, feature, std::string("property \"") + key + "\" must be " + wanted);
    return &*it;
  }

  /// A node feature; its position in degrees (x = lon, y = lat).
  model::Node read_node(Json& feature, std::size_t index) const {
    model::Node node;
    node.id = required_string(feature, index, "id");
    if (Json* name = optional(feature, index, "name", &Json::is_string, "a string")) node.name = std::move(name->get_ref<std::string&>());
    if (const Json* level = optional(feature, index, "level", &Json::is_primitive, "a string or number"))
      node.level = level->is_string() ? level->get<std::string>() : level->dump();  // "level": 1 means "1"
    node.position = degrees(coordinates(feature), index, feature);
    return node;
  }

  /// A corridor feature; its geometry in degrees (x = lon, y = lat), ends not yet matched
  /// against the nodes (place_corridor()).
  model::Corridor read_corridor(Json& feature, std::size_t index) const {
    model::Corridor corridor;
    corridor.id = required_string(feature, index, "id");
    corridor.from = required_string(feature, index, "from");
    corridor.to = required_string(feature, index, "to");
    if (const Json* width = optional(feature, index, "width", &Json::is_number, "a number")) corridor.width = width->get<double>();
    if (const Json* length = optional(feature, index, "length", &Json::is_number, "a number"))
      corridor.measured_length = length->get<double>();
    if (const Json* oneway = optional(feature, index, "oneway", &Json::is_boolean, "true or false")) corridor.oneway = oneway->get<bool>();
    if (Json* name = optional(feature, index, "name", &Json::is_string, "a string")) corridor.name = std::move(name->get_ref<std::string&>());
    if (Json* sources = optional(feature, index, "sources", &Json::is_array, "an array of strings")) {
      for (Json& source : *sources) {
        if (!source.is_string()) fail(index, feature, "property \"sources\" must be an array of strings");
        corridor.provenance.push_back(std::move(source.get_ref<std::string&>()));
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
    corridor.geometry.reserve(line.size());
    for (const Json& value : line) corridor.geometry.push_back(degrees(value, index, feature));
    return corridor;
  }

  /// Moves the converted features into `graph`, from degrees to its local frame.
  void place(model::Graph& graph) {
    const geo::LocalFrame frame(*graph.origin);
    std::vector<model::Vec2> node_degrees;
    node_degrees.reserve(nodes_.size());
    for (auto& node : nodes_) {
      node_degrees.push_back(node.position);
      node.position = frame.to_local_xy(node.position.y(), node.position.x());
    }
    graph.nodes = std::move(nodes_);
    NodeIndex nodes_by_id;
    nodes_by_id.reserve(graph.nodes.size());
    for (std::size_t i = 0; i < graph.nodes.size(); ++i) nodes_by_id.emplace(graph.nodes[i].id, i);  // first wins, like Topology
    for (auto& corridor : corridors_) place_corridor(frame, graph.nodes, node_degrees, nodes_by_id, corridor);
    graph.corridors = std::move(corridors_);
  }

  using NodeIndex = std::unordered_map<std::string_view, std::size_t>;

  static void place_corridor(const geo::LocalFrame& frame, const std::vector<model::Node>& nodes,
                             const std::vector<model::Vec2>& node_degrees, const NodeIndex& nodes_by_id,
                             model::Corridor& corridor) {
    const auto node_of = [&](const std::string& id) -> std::optional<std::size_t> {
      auto it = nodes_by_id.find(id);
      return it == nodes_by_id.end() ? std::nullopt : std::optional<std::size_t>(it->second);
    };
    // An end point to the local frame; true when it lies on its node. An end written with the
    // very degrees of its node (the usual case) is its node's position without converting again.
    const auto to_local_at = [&](model::Vec2& point, std::optional<std::size_t> node) {
      if (node && std::memcmp(point.data(), node_degrees[*node].data(), sizeof(double) * 2) == 0) {
        point = nodes[*node].position;
        return true;
      }
      point = frame.to_local_xy(point.y(), point.x());
      return node && (point - nodes[*node].position).norm() <= kEndTolerance;
    };
    auto& points = corridor.geometry;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) points[i] = frame.to_local_xy(points[i].y(), points[i].x());
    const std::optional<std::size_t> from = node_of(corridor.from), to = node_of(corridor.to);
    const bool starts_at_from = to_local_at(points.front(), from);
    const bool ends_at_to = to_local_at(points.back(), to);
    if (points.size() == 2 && starts_at_from && ends_at_to) {  // the straight segment
      points = {};
      return;
    }
    // Snap ends that lie on their nodes, so that rounding is not mistaken for a defect; keep
    // ends that do not, so that validation can report them.
    if (starts_at_from) points.front() = nodes[*from].position;
    if (ends_at_to) points.back() = nodes[*to].position;
  }

  std::string_view text_;
  const std::string& source_;
  bool typed_;                               ///< offer features to the typed reader first
  detail::TypedFeatureReader typed_reader_;
  std::vector<model::Node> nodes_;          ///< node features in file order, positions in degrees
  std::vector<model::Corridor> corridors_;  ///< corridor features in file order, geometry in degrees
  std::array<std::optional<InputError>, kStages> errors_;
  bool seen_node_ = false, seen_corridor_ = false;
  geo::GeoPoint first_position_;  ///< of the first node, else of the first corridor: the implicit origin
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

using NodesById = std::unordered_map<std::string_view, const model::Node*>;

/// model::corridor_polyline() through an id table (it searches the nodes linearly, which made
/// writing a 100,000-node graph quadratic: minutes).
std::vector<model::Vec2> corridor_polyline(const NodesById& nodes, const model::Corridor& corridor) {
  if (corridor.geometry.size() >= 2) return corridor.geometry;
  const auto from = nodes.find(corridor.from), to = nodes.find(corridor.to);
  if (from == nodes.end() || to == nodes.end())
    throw ContractError("corridor '" + corridor.id + "' refers to missing node '" +
                        (from != nodes.end() ? corridor.to : corridor.from) + "'");
  return {from->second->position, to->second->position};
}

OrderedJson corridor_feature(const geo::LocalFrame& frame, const NodesById& nodes, const model::Corridor& corridor) {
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
  for (const auto& point : corridor_polyline(nodes, corridor)) line.push_back(geo_position(frame, point, what + " point"));
  return feature(std::move(properties), "LineString", std::move(line));
}

}  // namespace

model::Graph parse_geojson(std::string_view text, const std::string& source) {
  return GeojsonReader(text, source, true).read();
}

model::Graph detail::parse_geojson_trees(std::string_view text, const std::string& source) {
  return GeojsonReader(text, source, false).read();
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
  NodesById nodes;
  nodes.reserve(graph.nodes.size());
  for (const auto& node : graph.nodes) nodes.emplace(node.id, &node);  // the first of a duplicate id, as Graph::find_node
  for (const auto& corridor : graph.corridors) append(corridor_feature(frame, nodes, corridor));
  out += first ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace routegraph::io
