#include "routegraph/geo/local_frame.hpp"

#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include <cmath>
#include <sstream>

#include "routegraph/error.hpp"

namespace routegraph::geo {
namespace {
void require_latlon(double lat, double lon) {
  if (!is_valid_latlon(lat, lon)) {
    std::ostringstream message;
    message << "latitude/longitude out of range: (" << lat << ", " << lon
            << "); latitude must be in [-90, 90] and longitude in [-180, 180]";
    throw ContractError(message.str());
  }
}
}  // namespace

bool is_valid_latlon(double lat, double lon) noexcept {
  return std::isfinite(lat) && std::isfinite(lon) && lat >= -90.0 && lat <= 90.0 && lon >= -180.0 && lon <= 180.0;
}

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian cartesian;
};

LocalFrame::LocalFrame(const model::GeoOrigin& origin) : origin_(origin) {
  require_latlon(origin.lat, origin.lon);
  if (!std::isfinite(origin.alt)) throw ContractError("origin altitude is not finite");
  impl_ = std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(origin.lat, origin.lon, origin.alt)});
}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other) : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  if (this != &other) {
    origin_ = other.origin_;
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}

Eigen::Vector3d LocalFrame::to_local(const GeoPoint& p) const {
  require_latlon(p.lat, p.lon);
  Eigen::Vector3d out;
  impl_->cartesian.Forward(p.lat, p.lon, p.alt, out.x(), out.y(), out.z());
  return out;
}

model::Vec2 LocalFrame::to_local_xy(double lat, double lon) const {
  const Eigen::Vector3d local = to_local(GeoPoint{lat, lon, origin_.alt});
  return {local.x(), local.y()};
}

GeoPoint LocalFrame::to_geo(const Eigen::Vector3d& local) const {
  GeoPoint p;
  impl_->cartesian.Reverse(local.x(), local.y(), local.z(), p.lat, p.lon, p.alt);
  return p;
}

UtmPoint to_utm(double lat, double lon) {
  require_latlon(lat, lon);
  UtmPoint p;
  GeographicLib::UTMUPS::Forward(lat, lon, p.zone, p.north, p.easting, p.northing);
  return p;
}

GeoPoint from_utm(const UtmPoint& p) {
  GeoPoint out;
  try {
    GeographicLib::UTMUPS::Reverse(p.zone, p.north, p.easting, p.northing, out.lat, out.lon);
  } catch (const GeographicLib::GeographicErr& e) {
    throw ContractError(std::string("invalid UTM/UPS coordinates: ") + e.what());
  }
  return out;
}

}  // namespace routegraph::geo
