#pragma once
// What `routegraph edit` shows under and over the graph: the occupancy map (--map) or a
// background image (--background, --extent), a localization trace (--trace), and the
// localizability heat map of the current graph. Each is read once at start (the heat map per
// request) and served as JSON or bytes by server.cpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::cli::web {

/// The layer under the graph, in the graph's local frame.
struct Backdrop {
  /// {"kind": "none"} | {"kind": "occupancy", "width", "height", "resolution", "origin": [x, y],
  /// "yaw", "source"} | {"kind": "image", "extent": [x0, y0, x1, y1], "type", "source"}
  Json description = Json{{"kind", "none"}};
  /// occupancy: one byte a cell, row 0 = bottom (0 free, 1 occupied, 2 unknown); image: its file.
  std::string bytes;
  std::string content_type = "application/octet-stream";
};

/// --map MAP.yaml through the occupancy importer's map reader (origin, resolution and yaw kept).
Backdrop occupancy_backdrop(const std::filesystem::path& yaml_path);
/// --background IMAGE (PNG, JPEG, GIF, WebP or SVG, by extension) stretched over the extent
/// x0,y0 (lower left) to x1,y1 (upper right), metres. Throws UsageError for another extension.
Backdrop image_backdrop(const std::filesystem::path& image_path, const model::Vec2& lower_left, const model::Vec2& upper_right);

/// --trace TRACE.csv: a header line, then rows. Columns by name: t (seconds, required); the
/// estimate x,y (or estimate_x,estimate_y), empty while not localized; truth_x,truth_y if the
/// trace carries the truth. Returns {"t": [...], "estimate": [[x,y]|null...], "truth":
/// [[x,y]|null...] or null, "source"}. Throws InputError naming the file and line.
Json read_trace(const std::filesystem::path& csv_path);

/// The localizability heat map (validation::assess_localizability with its default options):
/// {"max_corners": K, "corridors": [{"id", "forward", "corners"}...]} per directed corridor,
/// corners as in Localizability::corridor_corners_needed (0 never, -1 not entered); or
/// {"error": "..."} when the graph is too broken to assess.
Json localizability_json(const model::Graph& graph);

}  // namespace routegraph::cli::web
