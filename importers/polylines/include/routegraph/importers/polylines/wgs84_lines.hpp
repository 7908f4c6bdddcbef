#pragma once
// Helpers shared by the readers of WGS84 line data (OpenStreetMap XML, GeoJSON lines): tag
// values as OSM writes them, and placing lines given in degrees in the local metric frame.
#include <optional>
#include <string_view>
#include <vector>

#include "routegraph/importers/polylines/polylines.hpp"
#include "routegraph/model/graph.hpp"

namespace routegraph::importers {

/// A width tag value in metres: "2", "2.5", "2 m", "2.5m" (blanks around allowed). nullopt for
/// anything else (other units such as "6'", lists "2;3", text, zero, negative, non-finite).
std::optional<double> parse_width_m(std::string_view text);

/// How a oneway tag value reads: forward for "yes", "true", "1"; reverse for "-1", "reverse";
/// none for "no", "false", "0", and for any other value (e.g. "reversible", "alternating":
/// both directions are possible at some time, so the line stays two-way).
enum class Oneway { none, forward, reverse };
Oneway parse_oneway(std::string_view text) noexcept;

/// The origin a reader uses: `requested` if set, else the centre of the lat/lon bounding box of
/// every point of `lines_in_degrees` (points as x = lon, y = lat, degrees; alt 0). nullopt if no
/// origin is requested and there is no point. Data across the antimeridian is not supported (the
/// box is taken over plain longitudes).
std::optional<model::GeoOrigin> choose_origin(const std::vector<SourceLine>& lines_in_degrees,
                                              const std::optional<model::GeoOrigin>& requested);

/// Replaces every point (x = lon, y = lat, degrees, all valid) by its position in metres in the
/// local ENU frame about `origin` (geo::LocalFrame: x east, y north). Throws ContractError if
/// the origin is out of range.
void place_in_local_frame(std::vector<SourceLine>& lines_in_degrees, const model::GeoOrigin& origin);

}  // namespace routegraph::importers
