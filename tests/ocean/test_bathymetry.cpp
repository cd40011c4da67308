// ocean::Bathymetry: bilinear water depth under a position, axes in either order, longitude
// conventions, the outside policies, the Ocean's bottom under the glider.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "glidekit/core/error.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/ocean/bathymetry.hpp"
#include "glidekit/ocean/local_frame.hpp"
#include "glidekit/ocean/ocean.hpp"
#include "glidekit/ocean/profile.hpp"

namespace glidekit::ocean {
namespace {

// elevation = a + b lat + c lon + d lat lon: bilinear, so interpolation reproduces it exactly.
double plane(double lat, double lon) {
  return -200.0 + 3000.0 * (lat - 37.5) - 2000.0 * (lon - 130.9) +
         40000.0 * (lat - 37.5) * (lon - 130.9);
}

BathymetryGrid bilinear_grid(bool decreasing_lat = false) {
  BathymetryGrid g;
  g.latitude_deg = {37.48, 37.50, 37.53};
  g.longitude_deg = {130.88, 130.91, 130.92, 130.95};
  if (decreasing_lat) g.latitude_deg = {37.53, 37.50, 37.48};
  for (double lat : g.latitude_deg)
    for (double lon : g.longitude_deg) g.elevation_m.push_back(plane(lat, lon));
  g.source = "test grid";
  return g;
}

TEST(Bathymetry, BilinearGridIsReproducedExactlyInEitherAxisOrder) {
  for (bool dec : {false, true}) {
    const Bathymetry b(bilinear_grid(dec), {37.5, 130.9}, BathymetryOutside::Error);
    for (double lat : {37.48, 37.4911, 37.5, 37.517, 37.53})
      for (double lon : {130.88, 130.8999, 130.915, 130.95}) {
        const Bathymetry::Sample s = b.at_geodetic(lat, lon);
        EXPECT_TRUE(s.inside);
        EXPECT_NEAR(s.depth_m, -plane(lat, lon), 1e-9) << lat << " " << lon;
      }
    EXPECT_NEAR(b.deepest_m(), 200.0 + 3000.0 * 0.02 + 2000.0 * 0.05 + 40000.0 * 0.02 * 0.05,
                1e-9);  // at 37.48 N 130.95 E
  }
}

TEST(Bathymetry, LocalPositionGoesThroughTheLocalFrame) {
  const LocalOrigin o{37.5, 130.9};
  const Bathymetry b(bilinear_grid(), o, BathymetryOutside::Error);
  const LocalFrame f(o);
  const Vector3 p(1234.0, -567.0, 80.0);  // the depth is ignored
  const Geodetic g = f.to_geodetic(Vector3(p.x(), p.y(), 0.0));
  EXPECT_NEAR(b.at(p).depth_m, -plane(g.latitude_deg, g.longitude_deg), 1e-9);
  EXPECT_NEAR(b.at(Vector3::Zero()).depth_m, 200.0, 1e-6);
  // 1234 m north is about 0.0111 deg of latitude: the bottom there is 3000 * 0.0111 m shallower
  // (plus the longitude terms).
  EXPECT_GT(b.at(Vector3(1234.0, 0, 0)).depth_m, 200.0 - 3000.0 * 0.0112);
  EXPECT_LT(b.at(Vector3(1234.0, 0, 0)).depth_m, 200.0 - 3000.0 * 0.0110);
}

TEST(Bathymetry, LongitudeInEitherConvention) {
  BathymetryGrid g;
  g.latitude_deg = {-1.0, 1.0};
  g.longitude_deg = {-170.0, -160.0};
  g.elevation_m = {-100.0, -300.0, -100.0, -300.0};
  const Bathymetry b(g, {0.0, -165.0}, BathymetryOutside::Error);
  EXPECT_NEAR(b.at_geodetic(0.0, 195.0).depth_m, 200.0, 1e-9);  // 195 E = -165 E
  EXPECT_TRUE(b.at_geodetic(0.0, 195.0).inside);
}

TEST(Bathymetry, OutsideClampHoldsTheEdgeAndErrorNamesThePointAndExtent) {
  const LocalOrigin o{37.5, 130.9};
  const Bathymetry clamp(bilinear_grid(), o, BathymetryOutside::Clamp);
  const Bathymetry error(bilinear_grid(), o, BathymetryOutside::Error);
  const Vector3 far_north(10000.0, 0.0, 0.0);  // 37.59 N: beyond 37.53 N
  EXPECT_FALSE(clamp.at(far_north).inside);
  EXPECT_TRUE(clamp.covers(far_north));
  EXPECT_FALSE(error.covers(far_north));
  EXPECT_TRUE(error.covers(Vector3::Zero()));
  EXPECT_TRUE(error.outside_reason(Vector3::Zero()).empty());
  const LocalFrame f(o);
  const double lon = f.to_geodetic(far_north).longitude_deg;
  EXPECT_NEAR(clamp.at(far_north).depth_m, -plane(37.53, lon), 1e-9);
  const std::string why = error.outside_reason(far_north);
  EXPECT_NE(why.find("position 37.59"), std::string::npos) << why;
  EXPECT_NE(why.find("outside the bathymetry grid of test grid"), std::string::npos) << why;
  EXPECT_NE(why.find("latitude 37.48 to 37.53 deg N"), std::string::npos) << why;
}

TEST(Bathymetry, InvalidGridsAreInputErrors) {
  BathymetryGrid g = bilinear_grid();
  g.elevation_m.pop_back();
  EXPECT_THROW(Bathymetry(g, {37.5, 130.9}, BathymetryOutside::Error), InputError);
  g = bilinear_grid();
  g.elevation_m[3] = std::nan("");
  EXPECT_THROW(Bathymetry(g, {37.5, 130.9}, BathymetryOutside::Error), InputError);
  g = bilinear_grid();
  g.longitude_deg = {130.88, 130.91, 130.91, 130.95};
  EXPECT_THROW(Bathymetry(g, {37.5, 130.9}, BathymetryOutside::Error), InputError);
}

TEST(Bathymetry, OceanGivesTheBottomUnderThePositionAndTheDeepestForTheWaterColumn) {
  ProfileLevels lv;
  lv.source = "test";
  lv.z = {0.0, 1000.0};
  lv.temperature_c = {10.0, 10.0};
  lv.salinity_psu = {35.0, 35.0};
  lv.where = {"test:1", "test:2"};
  ProfileOptions po;
  po.latitude_deg = 37.5;
  const Profile profile(lv, po);
  auto b = std::make_shared<const Bathymetry>(bilinear_grid(), LocalOrigin{37.5, 130.9},
                                              BathymetryOutside::Error);
  const Ocean o(profile, {37.5, 130.9}, std::nullopt, nullptr, b);
  ASSERT_TRUE(o.bottom_depth_m());
  EXPECT_DOUBLE_EQ(*o.bottom_depth_m(), b->deepest_m());
  EXPECT_NEAR(*o.bottom_depth_at(Vector3(0, 0, 50)), 200.0, 1e-6);
  EXPECT_NEAR(*o.bottom_depth_at(Vector3(1000, 0, 50)), b->at(Vector3(1000, 0, 0)).depth_m, 1e-12);
  EXPECT_FALSE(o.covers_bottom(Vector3(10000, 0, 0)));
  // One owner of the bottom: a constant and a grid together are refused.
  EXPECT_THROW(Ocean(profile, {37.5, 130.9}, 500.0, nullptr, b), InputError);
  // The constant bottom is the same everywhere.
  const Ocean flat(profile, {37.5, 130.9}, 500.0);
  EXPECT_DOUBLE_EQ(*flat.bottom_depth_at(Vector3(5000, 5000, 0)), 500.0);
  EXPECT_TRUE(flat.covers_bottom(Vector3(1e6, 0, 0)));
}

}  // namespace
}  // namespace glidekit::ocean
