// Geo-referencing checks: the origin that ties the local frame to WGS84.
#include <cmath>

#include "checks.hpp"
#include "routegraph/geo/local_frame.hpp"

namespace routegraph::validation::checks {

void origin_invalid(const CheckContext& context) {
  const auto& origin = context.graph.origin;
  if (!origin) return;
  if (!geo::is_valid_latlon(origin->lat, origin->lon))
    context.report(Severity::error, "",
                   "origin lat " + format_number(origin->lat) + ", lon " + format_number(origin->lon) +
                       " is out of range (lat in [-90, 90], lon in [-180, 180] degrees)");
  else if (!std::isfinite(origin->alt))
    context.report(Severity::error, "", "origin altitude " + format_number(origin->alt) + " is not finite");
}

}  // namespace routegraph::validation::checks
