// Geo-referencing: a point given in WGS84 latitude/longitude is mapped into a graph's local
// frame (east-north-up metres about the graph's origin), back again, and to UTM.
//
// Usage: example_georeference [lat lon]   (degrees, WGS84; default: a point on the campus of
//        the Universitaet Bremen, about 130 m from the origin of graphs/campus.rgx).
//        Exit 0, or 1 for a latitude/longitude out of range.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"

using namespace routegraph;

int main(int argc, char** argv) {
  if (argc != 1 && argc != 3) {
    std::fprintf(stderr, "usage: example_georeference [lat lon]\n");
    return 2;
  }
  try {
    const model::GeoOrigin origin{53.1065, 8.8526, 0.0};  // as in graphs/campus.rgx
    const geo::LocalFrame frame(origin);
    const double lat = argc == 3 ? std::strtod(argv[1], nullptr) : 53.1058;
    const double lon = argc == 3 ? std::strtod(argv[2], nullptr) : 8.8542;

    const model::Vec2 local = frame.to_local_xy(lat, lon);
    std::printf("origin        %.6f N %.6f E\n", origin.lat, origin.lon);
    std::printf("point         %.6f N %.6f E\n", lat, lon);
    std::printf("local frame   x %.3f m east, y %.3f m north (%.3f m from the origin)\n", local.x(), local.y(),
                local.norm());

    const geo::GeoPoint back = frame.to_geo(local);
    const double error_m = (frame.to_local_xy(back.lat, back.lon) - local).norm();
    std::printf("back to geo   %.9f N %.9f E (round trip within %.1e m)\n", back.lat, back.lon, error_m);

    const geo::UtmPoint utm = geo::to_utm(lat, lon);
    std::printf("UTM           zone %d%c, E %.3f m, N %.3f m\n", utm.zone, utm.north ? 'N' : 'S', utm.easting,
                utm.northing);
    const geo::GeoPoint from_utm = geo::from_utm(utm);
    std::printf("UTM to geo    %.9f N %.9f E\n", from_utm.lat, from_utm.lon);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_georeference: %s\n", e.what());
    return 1;
  }
}
