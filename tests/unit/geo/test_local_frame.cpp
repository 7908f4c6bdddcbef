#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "routegraph/error.hpp"
#include "routegraph/geo/local_frame.hpp"

using namespace routegraph;

TEST(LocalFrame, OriginMapsToZero) {
  geo::LocalFrame frame({53.1065, 8.8526, 10.0});
  const Eigen::Vector3d p = frame.to_local({53.1065, 8.8526, 10.0});
  EXPECT_NEAR(p.norm(), 0.0, 1e-9);
}

TEST(LocalFrame, AxesPointEastAndNorth) {
  geo::LocalFrame frame({30.0, -97.7, 0.0});
  const auto north = frame.to_local_xy(30.001, -97.7);
  const auto east = frame.to_local_xy(30.0, -97.699);
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  EXPECT_NEAR(north.y(), 110.85, 0.1);  // one millidegree of latitude at 30 deg
  EXPECT_GT(east.x(), 96.0);
  EXPECT_NEAR(east.y(), 0.0, 0.01);
}

// Property: lat/lon -> local -> lat/lon agrees to better than 1 mm within 50 km, everywhere.
TEST(LocalFrame, RoundTripBetterThanOneMillimetreWithin50km) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> lat(-89.0, 89.0), lon(-180.0, 180.0), offset(-50000.0, 50000.0),
      alt(-100.0, 3000.0);
  for (int trial = 0; trial < 2000; ++trial) {
    geo::LocalFrame frame({lat(rng), lon(rng), alt(rng)});
    Eigen::Vector3d local(offset(rng), offset(rng), 0.0);
    local *= std::min(1.0, 50000.0 / local.head<2>().norm());
    const geo::GeoPoint g = frame.to_geo(local);
    const Eigen::Vector3d back = frame.to_local(g);
    ASSERT_LT((back - local).norm(), 1e-3) << "origin trial " << trial;
  }
}

TEST(LocalFrame, RejectsOutOfRangeOrigin) {
  EXPECT_THROW(geo::LocalFrame({91.0, 0.0, 0.0}), ContractError);
  EXPECT_THROW(geo::LocalFrame({0.0, 181.0, 0.0}), ContractError);
  EXPECT_THROW(geo::LocalFrame({NAN, 0.0, 0.0}), ContractError);
  geo::LocalFrame frame({0.0, 0.0, 0.0});
  EXPECT_THROW(frame.to_local({-90.5, 0.0, 0.0}), ContractError);
}

TEST(Utm, RoundTripAndZones) {
  const auto p = geo::to_utm(30.3849, -97.7246);  // Austin, zone 14N
  EXPECT_EQ(p.zone, 14);
  EXPECT_TRUE(p.north);
  const auto back = geo::from_utm(p);
  EXPECT_NEAR(back.lat, 30.3849, 1e-9);
  EXPECT_NEAR(back.lon, -97.7246, 1e-9);
  EXPECT_EQ(geo::to_utm(-89.5, 0.0).zone, 0);  // UPS south
  EXPECT_THROW(geo::from_utm({61, true, 500000, 0}), ContractError);
}
