#pragma once
// OpenStreetMap XML (.osm, API 0.6) -> the lines of the topology builder (polylines.hpp).
//
// The file is streamed: each top-level <node>, <way> and <relation> element is parsed on its
// own (tinyxml2), only node positions (16 bytes each), and the refs and few tags of the ways
// that pass the tag filter are kept, so files of hundreds of MB read in bounded memory. Ways
// become SourceLines in the local ENU frame (geo::LocalFrame) about the origin chosen; what
// was dropped and why is counted in the report. importers/osm/README.md has the rules.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// One clause of a tag filter: the way has tag `key`, with one of `values` (empty: any value).
struct OsmTagRule {
  std::string key;
  std::vector<std::string> values;
  bool operator==(const OsmTagRule&) const = default;
};

/// Which ways become lines: a way passes if it matches any rule and no exclusion. An exclusion
/// {key, values} rejects a way whose `key` tag contains one of `values` as a substring (an
/// Overpass `["key"!~"v1|v2"]` clause, as OSMnx's network filters use them: unanchored and case
/// sensitive); with no values it rejects any way that has the key.
struct OsmTagFilter {
  std::vector<OsmTagRule> rules;
  std::vector<OsmTagRule> exclusions;

  /// The narrow pedestrian filter that was the default before the network presets:
  /// highway=footway|path|pedestrian|steps|corridor|living_street|service|residential and
  /// indoor=corridor (`--tags` with that text gives the same).
  static OsmTagFilter pedestrian();
  /// OSMnx's network_type filter of that name (osmnx/_overpass.py `_get_osm_filter`): "walk",
  /// "bike", "drive" or "all". Every preset keeps ways with a highway tag and drops area=yes,
  /// access=private and service=private; walk also drops cycleways, motor roads and foot=no;
  /// bike footways, steps, corridors, lifts, motor roads and bicycle=no; drive everything that
  /// is not for cars (paths, service roads, tracks, ...) and motor_vehicle/motorcar=no. Throws
  /// ContractError for another name (callers check network_names()).
  static OsmTagFilter network(std::string_view name);
  /// "walk", "bike", "drive", "all".
  static const std::vector<std::string>& network_names();
  /// Parses "key=value|value,key=value,key,key!~value|value": rules separated by ',', values
  /// by '|', "key" or "key=*" alone accepts any value, "key!~values" is an exclusion; blanks
  /// around names are ignored. Throws InputError(source = "tag filter") for empty text, an
  /// empty key or an empty value, or a filter of exclusions only.
  static OsmTagFilter parse(std::string_view text);
  /// The filter in the syntax parse() reads (parse(f.to_string()) == f).
  std::string to_string() const;
  /// True if the tags (key, value pairs) match a rule and no exclusion.
  bool matches(const std::vector<std::pair<std::string, std::string>>& tags) const;
  bool operator==(const OsmTagFilter&) const = default;
};

struct OsmOptions {
  OsmTagFilter filter = OsmTagFilter::network("walk");
  /// Ways that pass the filter but refer to nodes not in the file (an extract clipped at its
  /// border: the graph would end there without saying so). false: an InputError naming the
  /// way, its line and the node; true: such ways are cut where nodes are missing (dropped if no
  /// two consecutive nodes remain) and counted in the report (`routegraph import
  /// --skip-bad-lines`). Ways with fewer than 2 distinct nodes are always dropped and counted.
  bool skip_bad_ways = false;
  /// Origin of the local frame; unset: the centre of the lat/lon bounding box of the nodes of
  /// the kept lines (alt 0).
  std::optional<model::GeoOrigin> origin;
  /// Called after each chunk read (and once at the end) with bytes of the file read so far
  /// (as stored: compressed bytes of a .osm.gz) and the file size, for a progress display.
  /// May be empty.
  std::function<void(std::size_t bytes_done, std::size_t bytes_total)> progress;
};

/// Reasons a way is dropped, the keys of OsmReport::ways_dropped.
namespace osm_drop {
inline constexpr const char* filtered_by_tags = "filtered by tags";
inline constexpr const char* closed_area = "closed area";
inline constexpr const char* fewer_than_two_nodes = "fewer than 2 nodes";
inline constexpr const char* missing_nodes = "node references missing from the file";
}  // namespace osm_drop

struct OsmReport {
  std::size_t nodes_read = 0;       ///< <node> elements (deleted ones not counted)
  std::size_t ways_read = 0;        ///< <way> elements (deleted ones not counted)
  std::size_t relations_skipped = 0;///< <relation> elements: not used
  std::size_t ways_kept = 0;        ///< ways that gave at least one line
  std::size_t lines = 0;            ///< lines made (a way cut by missing nodes gives several)
  std::size_t missing_node_refs = 0;///< <nd> refs to nodes not in the file (skipped, way cut there)
  std::size_t widths_ignored = 0;   ///< width tags that are not metres (see parse_width_m)
  std::map<std::string, std::size_t> ways_dropped;  ///< reason (osm_drop) -> ways
};

/// A read OSM file: lines in metres in the local frame about `origin`.
struct OsmLines {
  std::vector<SourceLine> lines;           ///< ids "osm:way/<id>", in file order
  std::optional<model::GeoOrigin> origin;  ///< the frame's origin; unset only if no line was
                                           ///< kept and none was requested
  OsmReport report;
};

/// Reads an OSM XML file, plain or gzip-compressed (.osm.gz; detected by content, not by name).
/// Throws InputError naming the file, line and element for unreadable
/// files, corrupt or truncated gzip data, malformed or truncated XML, a missing root <osm>, missing ids or coordinates, and
/// lat/lon out of range ("node 123"); ContractError for an out-of-range requested origin.
/// Ways filtered out or closed areas are dropped and counted; bad ways as skip_bad_ways says.
OsmLines read_osm_lines(const std::filesystem::path& path, const OsmOptions& options = {});

/// The same for OSM XML text; `source` names it in errors.
OsmLines parse_osm(std::string_view text, const std::string& source, const OsmOptions& options = {});

}  // namespace routegraph::importers
