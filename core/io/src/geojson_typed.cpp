// The typed reader of graph GeoJSON features (geojson_typed.hpp): the fast path of the GeoJSON
// reader, the way native_fast.cpp is that of the native one. It accepts only what the tree
// reader in geojson.cpp would convert without an error, and builds the same node or corridor;
// for everything else it steps aside and the tree reader decides (docs/performance.md).
#include "geojson_typed.hpp"

#include <string_view>
#include <utility>

#include "routegraph/geo/local_frame.hpp"

namespace routegraph::io::detail {
namespace {

constexpr std::string_view kPropertyNames[] = {"kind", "id", "name", "level", "from", "to",
                                               "width", "length", "oneway", "sources", "vertical", "shaft"};

/// A string (JsonScanner::string_view: valid until the scanner reads the next string).
bool string(JsonScanner& scan, std::string_view& out) { return scan.peek() == '"' && scan.string_view(out); }

/// `{ "key": value, ... }`; `member(key)` reads the value of each (false: give up). The key may
/// live in scan.buffer, which reading the value overwrites: `member` looks at it first.
template <typename Member>
bool object(JsonScanner& scan, Member&& member) {
  if (!scan.take('{')) return false;
  if (scan.take('}')) return true;
  std::string_view key;
  for (;;) {
    if (!string(scan, key) || !scan.take(':')) return false;
    if (!member(key)) return false;
    if (scan.take(',')) continue;
    return scan.take('}');
  }
}

bool starts_number(char c) { return c == '-' || (c >= '0' && c <= '9'); }

/// A string, number, true, false or null, checked and dropped (the tree reader ignores members
/// it does not know; one with an object or array value is left to it).
bool skip_scalar(JsonScanner& scan) {
  const char c = scan.peek();
  std::string_view text;
  if (c == '"') return scan.string_view(text);
  if (starts_number(c)) {
    JsonNumber number;
    return scan.number(number);
  }
  return scan.literal("true") || scan.literal("false") || scan.literal("null");
}

bool number(JsonScanner& scan, double& out) {
  JsonNumber number;
  if (!starts_number(scan.peek()) || !scan.number(number)) return false;
  out = number.as_double();
  return true;
}

}  // namespace

bool TypedFeatureReader::read(JsonScanner& scan) {
  for (Value& value : properties_) value.type = Value::Type::absent;
  has_type_ = has_properties_ = has_geometry_ = has_geometry_type_ = has_coordinates_ = false;
  points_.clear();
  if (!feature(scan)) return false;
  if (!has_type_ || !has_properties_ || !has_geometry_ || !has_geometry_type_ || !has_coordinates_) return false;
  const Value& kind = properties_[kKind];
  if (kind.type != Value::Type::string) return false;
  if (kind.text == "node") return make_node();
  if (kind.text == "corridor") return make_corridor();
  return false;
}

bool TypedFeatureReader::feature(JsonScanner& scan) {
  return object(scan, [&](std::string_view key) {
    if (key == "type") {
      if (has_type_) return false;
      has_type_ = true;
      std::string_view type;
      return string(scan, type) && type == "Feature";
    }
    if (key == "properties") {
      if (has_properties_) return false;
      has_properties_ = true;
      return properties(scan);
    }
    if (key == "geometry") {
      if (has_geometry_) return false;
      has_geometry_ = true;
      return geometry(scan);
    }
    return skip_scalar(scan);
  });
}

bool TypedFeatureReader::properties(JsonScanner& scan) {
  return object(scan, [&](std::string_view key) {
    for (std::size_t i = 0; i < kProperties; ++i)
      if (key == kPropertyNames[i]) return value(scan, properties_[i], i == kSources);
    return skip_scalar(scan);
  });
}

bool TypedFeatureReader::geometry(JsonScanner& scan) {
  return object(scan, [&](std::string_view key) {
    if (key == "type") {
      if (has_geometry_type_) return false;
      has_geometry_type_ = true;
      std::string_view type;
      if (!string(scan, type)) return false;
      geometry_type_ = type;
      return geometry_type_ == "Point" || geometry_type_ == "LineString";
    }
    if (key == "coordinates") {
      if (has_coordinates_) return false;
      has_coordinates_ = true;
      return coordinates(scan);
    }
    return skip_scalar(scan);
  });
}

/// A position `[lon, lat]` or a non-empty array of them.
bool TypedFeatureReader::coordinates(JsonScanner& scan) {
  const char* start = scan.p;
  if (!scan.take('[')) return false;
  coordinates_are_line_ = scan.peek() == '[';
  if (!coordinates_are_line_) {
    scan.p = start;
    return position(scan, points_.emplace_back());
  }
  do {
    if (!position(scan, points_.emplace_back())) return false;
  } while (scan.take(','));
  return scan.take(']');
}

/// `[lon, lat]`, or with more numbers after them (an altitude: ignored, as by the tree reader).
bool TypedFeatureReader::position(JsonScanner& scan, model::Vec2& degrees) {
  double lon = 0.0, lat = 0.0, ignored = 0.0;
  if (!scan.take('[') || !number(scan, lon) || !scan.take(',') || !number(scan, lat)) return false;
  while (scan.take(','))
    if (!number(scan, ignored)) return false;
  degrees = {lon, lat};
  return scan.take(']');
}

bool TypedFeatureReader::value(JsonScanner& scan, Value& out, bool strings_allowed) {
  if (out.type != Value::Type::absent) return false;  // a repeated member: the tree keeps the last
  const char c = scan.peek();
  std::string_view text;
  if (c == '"') {
    if (!scan.string_view(text)) return false;
    out.text.assign(text);
    out.type = Value::Type::string;
    return true;
  }
  if (starts_number(c)) {
    if (!number(scan, out.number)) return false;
    out.type = Value::Type::number;
    return true;
  }
  if (c == '[' && strings_allowed) {
    ++scan.p;
    out.strings.clear();
    if (!scan.take(']')) {
      do {
        if (!string(scan, text)) return false;
        out.strings.emplace_back(text);
      } while (scan.take(','));
      if (!scan.take(']')) return false;
    }
    out.type = Value::Type::strings;
    return true;
  }
  if (scan.literal("true") || scan.literal("false")) {
    out.boolean = c == 't';
    out.type = Value::Type::boolean;
    return true;
  }
  if (scan.literal("null")) {
    out.type = Value::Type::null;
    return true;
  }
  return false;
}

bool TypedFeatureReader::absent(const Value& value) noexcept {
  return value.type == Value::Type::absent || value.type == Value::Type::null;  // null counts as absent
}

bool TypedFeatureReader::valid_degrees(const model::Vec2& degrees) noexcept {
  return geo::is_valid_latlon(degrees.y(), degrees.x());
}

bool TypedFeatureReader::make_node() {
  if (geometry_type_ != "Point" || coordinates_are_line_ || !valid_degrees(points_.front())) return false;
  Value& id = properties_[kId];
  Value& name = properties_[kName];
  Value& level = properties_[kLevel];
  if (id.type != Value::Type::string) return false;
  if (!absent(name) && name.type != Value::Type::string) return false;
  if (!absent(level) && level.type != Value::Type::string) return false;  // a number is written as dump(): the tree's job
  is_node = true;
  node = model::Node{};
  node.id = std::move(id.text);
  if (!absent(name)) node.name = std::move(name.text);
  if (!absent(level)) node.level = std::move(level.text);
  node.position = points_.front();
  return true;
}

bool TypedFeatureReader::make_corridor() {
  if (geometry_type_ != "LineString" || !coordinates_are_line_ || points_.size() < 2) return false;
  for (const model::Vec2& point : points_)
    if (!valid_degrees(point)) return false;
  const auto is = [&](const Value& value, Value::Type type) { return absent(value) || value.type == type; };
  Value* p = properties_.data();
  if (p[kId].type != Value::Type::string || p[kFrom].type != Value::Type::string || p[kTo].type != Value::Type::string) return false;
  if (!is(p[kWidth], Value::Type::number) || !is(p[kLength], Value::Type::number) || !is(p[kOneway], Value::Type::boolean) ||
      !is(p[kName], Value::Type::string) || !is(p[kSources], Value::Type::strings) || !is(p[kVertical], Value::Type::string) ||
      !is(p[kShaft], Value::Type::string))
    return false;
  std::optional<model::VerticalKind> vertical;
  if (!absent(p[kVertical])) {
    vertical = model::parse_vertical_kind(p[kVertical].text);
    if (!vertical) return false;
  } else if (!absent(p[kShaft])) {
    return false;  // a shaft without a kind of link: an error
  }
  is_node = false;
  corridor = model::Corridor{};
  corridor.id = std::move(p[kId].text);
  corridor.from = std::move(p[kFrom].text);
  corridor.to = std::move(p[kTo].text);
  if (!absent(p[kWidth])) corridor.width = p[kWidth].number;
  if (!absent(p[kLength])) corridor.measured_length = p[kLength].number;
  if (!absent(p[kOneway])) corridor.oneway = p[kOneway].boolean;
  if (!absent(p[kName])) corridor.name = std::move(p[kName].text);
  if (!absent(p[kSources])) corridor.provenance = std::move(p[kSources].strings);
  if (vertical) {
    corridor.vertical = model::VerticalLink{*vertical, ""};
    if (!absent(p[kShaft])) corridor.vertical->shaft = std::move(p[kShaft].text);
  }
  corridor.geometry = points_;
  return true;
}

}  // namespace routegraph::io::detail
