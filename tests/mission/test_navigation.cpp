// mission/navigation: the crab angle, dead reckoning's speed, off the easy axis.
#include <gtest/gtest.h>

#include <cmath>

#include "glidekit/mission/navigation.hpp"

namespace glidekit::mission {
namespace {

constexpr double kDeg = kPi / 180.0;

TEST(Steer, NoCurrentSteersTheBearing) {
  const Steer s = steer(-1000, -1000, 0.3, 0, 0);  // south-west
  EXPECT_NEAR(s.heading_rad, 225 * kDeg, 1e-12);
  EXPECT_NEAR(s.speed_made_good_m_s, 0.3, 1e-12);
  EXPECT_FALSE(s.current_too_strong);
}

TEST(Steer, CurrentFromTheNorthCrabsNorthOfEast) {
  // Waypoint east, water flowing south at 0.3 m/s, glider 0.47 m/s through the water:
  // psi = 90 deg - asin(0.3 / 0.47), speed made good sqrt(U^2 - c^2).
  const Steer s = steer(0, 20000, 0.47, -0.3, 0);
  EXPECT_NEAR(s.heading_rad, (90 - std::asin(0.3 / 0.47) / kDeg) * kDeg, 1e-12);
  EXPECT_LT(s.heading_rad, 90 * kDeg);
  EXPECT_NEAR(s.speed_made_good_m_s, std::sqrt(0.47 * 0.47 - 0.09), 1e-12);
  // The water velocity plus the current points east.
  const double vn = 0.47 * std::cos(s.heading_rad) - 0.3;
  EXPECT_NEAR(vn, 0, 1e-12);
}

TEST(Steer, SouthWestWaypointWithACrossCurrent) {
  // To the south-west, current 0.2 m/s towards the north-west (across the track, from the
  // left of it): the glider heads left of 225 deg, and its course over ground is 225 deg.
  const double c = 0.2, dir = 315 * kDeg;
  const double cn = c * std::cos(dir), ce = c * std::sin(dir);
  const Steer s = steer(-3000, -3000, 0.3, cn, ce);
  EXPECT_FALSE(s.current_too_strong);
  EXPECT_LT(s.heading_rad, 225 * kDeg);
  const double gn = 0.3 * std::cos(s.heading_rad) + cn, ge = 0.3 * std::sin(s.heading_rad) + ce;
  EXPECT_NEAR(std::atan2(ge, gn) + 2 * kPi, 225 * kDeg, 1e-9);
  EXPECT_NEAR(std::hypot(gn, ge), s.speed_made_good_m_s, 1e-12);
  EXPECT_NEAR(s.speed_made_good_m_s, std::sqrt(0.09 - 0.04), 1e-12);
}

TEST(Steer, CurrentStrongerThanTheGliderHeadsIntoIt) {
  const Steer s = steer(0, 5000, 0.3, -0.5, 0);  // flowing south at 0.5 m/s
  EXPECT_TRUE(s.current_too_strong);
  EXPECT_NEAR(s.heading_rad, 0.0, 1e-12);          // north, into the current
  EXPECT_NEAR(s.speed_made_good_m_s, 0.0, 1e-12);  // nothing along the bearing (east)
}

TEST(DeadReckoning, SpeedFromDepthRateAndGlideAngle) {
  EXPECT_NEAR(dead_reckoned_speed(0.2, -30 * kDeg), 0.2 / std::tan(30 * kDeg), 1e-12);
  EXPECT_NEAR(dead_reckoned_speed(-0.2, 30 * kDeg), 0.2 / std::tan(30 * kDeg), 1e-12);
  EXPECT_EQ(dead_reckoned_speed(0.2, 0.0), 0.0);
}

}  // namespace
}  // namespace glidekit::mission
