#pragma once
// The typed reader of graph GeoJSON features (not installed; geojson_typed.cpp): one feature of
// the usual shape read straight from the text into a node or corridor, without a JSON tree.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "json_scan.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::io::detail {

/// Reads features of the usual shape; holds its buffers between features (reuse one reader).
class TypedFeatureReader {
 public:
  /// What the last successful read() gave: a node or a corridor, positions in degrees
  /// (x = lon, y = lat; checked for range), corridor ends not yet matched against the nodes.
  bool is_node = false;
  model::Node node;
  model::Corridor corridor;

  /// Reads the element of "features" at `scan`'s position when it is a Feature that the tree
  /// reader (GeojsonReader::read_feature in geojson.cpp) would convert without an error and
  /// this reader knows every part of it: then true, the scanner stands just after the element
  /// and `node` or `corridor` holds what the tree reader would have made of it. False for
  /// anything else (invalid JSON, an error of any kind, duplicate or unknown members with
  /// object or array values, a numeric "level", positions with non-numbers, ...): the scanner's
  /// position is then unspecified and the caller reads the element as a tree, which reports
  /// or accepts it exactly. Unknown members with scalar values are skipped, as the tree
  /// reader ignores them.
  bool read(JsonScanner& scan);

 private:
  /// A member's value as far as this reader keeps it.
  struct Value {
    enum class Type { absent, null, boolean, number, string, strings };
    Type type = Type::absent;
    bool boolean = false;
    double number = 0.0;
    std::string text;
    std::vector<std::string> strings;
  };
  /// The properties this reader knows (the union of those of nodes and corridors).
  enum Property : std::size_t { kKind, kId, kName, kLevel, kFrom, kTo, kWidth, kLength, kOneway, kSources, kVertical, kShaft, kProperties };

  bool feature(JsonScanner& scan);
  bool properties(JsonScanner& scan);
  bool geometry(JsonScanner& scan);
  bool coordinates(JsonScanner& scan);
  bool position(JsonScanner& scan, model::Vec2& degrees);
  bool value(JsonScanner& scan, Value& out, bool strings_allowed);
  static bool absent(const Value& value) noexcept;
  static bool valid_degrees(const model::Vec2& degrees) noexcept;
  bool make_node();
  bool make_corridor();

  std::array<Value, kProperties> properties_;
  std::string type_, geometry_type_;
  bool has_type_ = false, has_properties_ = false, has_geometry_ = false, has_geometry_type_ = false, has_coordinates_ = false;
  bool coordinates_are_line_ = false;
  std::vector<model::Vec2> points_;  ///< the coordinates: one position (Point) or the line
};

/// parse_geojson() without the typed reader: every feature as a tree (the reader before the
/// typed one existed). For the tests that compare the two.
model::Graph parse_geojson_trees(std::string_view text, const std::string& source);

}  // namespace routegraph::io::detail
