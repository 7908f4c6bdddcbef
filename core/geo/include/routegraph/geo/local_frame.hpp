#pragma once
// Geo-referencing: WGS84 geodetic coordinates <-> the graph's local metric frame.
//
// The local frame is GeographicLib's LocalCartesian frame (east-north-up, metres) tangent to
// the WGS84 ellipsoid at the graph's origin: x east, y north, z up. Within 50 km of the origin
// the round trip geo -> local -> geo agrees to better than 1 mm (tested).
#include <memory>

#include <Eigen/Core>

#include "routegraph/model/graph.hpp"

namespace routegraph::geo {

/// A WGS84 geodetic position: lat and lon in degrees, alt in metres above the ellipsoid.
struct GeoPoint {
  double lat = 0.0;
  double lon = 0.0;
  double alt = 0.0;
};

/// True when lat is in [-90, 90], lon in [-180, 180] (after no wrapping) and both finite.
bool is_valid_latlon(double lat, double lon) noexcept;

class LocalFrame {
 public:
  /// Frame tangent at `origin`. Throws ContractError if the origin's lat/lon are out of range
  /// or not finite.
  explicit LocalFrame(const model::GeoOrigin& origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame&);
  LocalFrame& operator=(const LocalFrame&);

  const model::GeoOrigin& origin() const noexcept { return origin_; }

  /// Geodetic -> local ENU metres (x east, y north, z up). Throws ContractError on lat/lon out
  /// of range.
  Eigen::Vector3d to_local(const GeoPoint& p) const;
  /// Geodetic -> local, ignoring height: (x, y) metres.
  model::Vec2 to_local_xy(double lat, double lon) const;
  /// Local ENU metres -> geodetic. Defined everywhere (far points lose meaning, not validity).
  GeoPoint to_geo(const Eigen::Vector3d& local) const;
  GeoPoint to_geo(const model::Vec2& local_xy) const { return to_geo(Eigen::Vector3d(local_xy.x(), local_xy.y(), 0.0)); }

 private:
  struct Impl;
  model::GeoOrigin origin_;
  std::unique_ptr<Impl> impl_;
};

/// A UTM/UPS position (GeographicLib UTMUPS). zone 0 means UPS (polar).
struct UtmPoint {
  int zone = 0;
  bool north = true;
  double easting = 0.0;   ///< metres
  double northing = 0.0;  ///< metres
};

/// Geodetic -> UTM/UPS in the standard zone. Throws ContractError on lat/lon out of range.
UtmPoint to_utm(double lat, double lon);
/// UTM/UPS -> geodetic (alt 0). Throws ContractError for an invalid zone or coordinates.
GeoPoint from_utm(const UtmPoint& p);

}  // namespace routegraph::geo
