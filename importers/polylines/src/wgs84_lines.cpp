// Tag values and the local frame for WGS84 line readers (wgs84_lines.hpp).
#include "routegraph/importers/polylines/wgs84_lines.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "routegraph/geo/local_frame.hpp"
#include "routegraph/text.hpp"

namespace routegraph::importers {
namespace {

using text::trim;

}  // namespace

std::optional<double> parse_width_m(std::string_view text) {
  text = trim(text);
  if (text.empty() || !(std::isdigit(static_cast<unsigned char>(text.front())) || text.front() == '.'))
    return std::nullopt;  // also rejects signs: a width is positive
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value,
                                            std::chars_format::fixed);
  if (error != std::errc()) return std::nullopt;
  const std::string_view unit = trim(text.substr(static_cast<std::size_t>(end - text.data())));
  if (!unit.empty() && unit != "m") return std::nullopt;
  if (!std::isfinite(value) || value <= 0.0) return std::nullopt;
  return value;
}

Oneway parse_oneway(std::string_view text) noexcept {
  text = trim(text);
  if (text == "yes" || text == "true" || text == "1") return Oneway::forward;
  if (text == "-1" || text == "reverse") return Oneway::reverse;
  return Oneway::none;
}

std::optional<model::GeoOrigin> choose_origin(const std::vector<SourceLine>& lines_in_degrees,
                                              const std::optional<model::GeoOrigin>& requested) {
  if (requested) return requested;
  constexpr double inf = std::numeric_limits<double>::infinity();
  double min_lat = inf, max_lat = -inf, min_lon = inf, max_lon = -inf;
  for (const auto& line : lines_in_degrees)
    for (const auto& p : line.points) {
      min_lon = std::min(min_lon, p.x());
      max_lon = std::max(max_lon, p.x());
      min_lat = std::min(min_lat, p.y());
      max_lat = std::max(max_lat, p.y());
    }
  if (min_lat > max_lat) return std::nullopt;
  return model::GeoOrigin{0.5 * (min_lat + max_lat), 0.5 * (min_lon + max_lon), 0.0};
}

void place_in_local_frame(std::vector<SourceLine>& lines_in_degrees, const model::GeoOrigin& origin) {
  const geo::LocalFrame frame(origin);
  for (auto& line : lines_in_degrees)
    for (auto& p : line.points) p = frame.to_local_xy(p.y(), p.x());
}

}  // namespace routegraph::importers
