#pragma once
// GeoJSON line features (RFC 7946, WGS84 [lon, lat]) -> the lines of the topology builder
// (polylines.hpp): a street or corridor network drawn in a GIS tool or exported from OSM
// (overpass turbo, QGIS, osmnx), without graph ids.
//
// Not the project's graph GeoJSON (core/io, docs/format.md "Graph GeoJSON"): that one holds
// a finished graph, node Point features and corridor LineStrings with kind/id/from/to, and is
// read by io::read_graph as it is. This reader ignores kind/from/to, skips Points, and hands
// every line to build_graph, which finds the junctions itself. importers/geojson/README.md.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

struct GeojsonLinesOptions {
  /// Origin of the local frame; unset: the centre of the lat/lon bounding box of all line
  /// points (alt 0).
  std::optional<model::GeoOrigin> origin;
};

struct GeojsonLinesReport {
  std::size_t features = 0;      ///< Feature objects read (a bare geometry counts as one)
  std::size_t lines = 0;         ///< lines made (a MultiLineString gives one per part)
  std::size_t widths_ignored = 0;///< width properties that are not metres
  /// Geometries not used, by type ("Point", "Polygon", "null" for a feature without geometry).
  std::map<std::string, std::size_t> skipped;
  /// The text has the graph GeoJSON's marks (a top-level "origin", or features with "kind"
  /// "node"/"corridor"): io::read_graph reads it as a graph, which is most likely what is meant.
  bool looks_like_graph_geojson = false;
};

/// Read lines, in metres in the local frame about `origin`.
struct GeojsonLines {
  std::vector<SourceLine> lines;           ///< ids "geojson:<id>" or "geojson:<feature index>"
  std::optional<model::GeoOrigin> origin;  ///< unset only if there is no line and none requested
  GeojsonLinesReport report;
};

/// Parses GeoJSON text: a FeatureCollection, a Feature or a bare geometry. LineString and
/// MultiLineString geometries (also inside a GeometryCollection) become lines; others are
/// counted in report.skipped. Feature properties used: "id" (string or number; else the
/// Feature's own "id" member; else the index in "features", 0-based), "width" (metres, number
/// or text such as "2 m"), "oneway" (true/false, 1/-1/0 or OSM text: "yes", "-1", ...; -1
/// reverses the line), "level" (string or number, kept as text), "name" (string).
/// Throws InputError naming `source`, the line for JSON syntax errors, and the feature
/// ("feature 3") for a position that is not [lon, lat] numbers in range, a line with fewer than
/// two positions, or malformed structure; ContractError for an out-of-range requested origin.
GeojsonLines parse_geojson_lines(std::string_view text, const std::string& source,
                                       const GeojsonLinesOptions& options = {});

/// Reads a file with parse_geojson_lines. Throws InputError if it cannot be read.
GeojsonLines read_geojson_lines(const std::filesystem::path& path, const GeojsonLinesOptions& options = {});

}  // namespace routegraph::importers
