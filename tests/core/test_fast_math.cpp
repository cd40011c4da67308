// atan2_near_axis (core/fast_math.hpp) against the C library's atan2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "glidekit/core/fast_math.hpp"

namespace glidekit {
namespace {

// Distance in units in the last place of the reference value.
double ulps_apart(double a, double ref) {
  if (a == ref) return 0.0;
  const double ulp =
      std::nextafter(std::abs(ref), std::numeric_limits<double>::infinity()) - std::abs(ref);
  return std::abs(a - ref) / ulp;
}

TEST(FastMath, Atan2NearAxisWithinTwoUlpsOfTheLibrary) {
  // Dense over the series' whole range |y| <= x / 4, at the glider's speeds and far from them,
  // including the branch's edge and tiny angles.
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> ratio(-0.25, 0.25), speed(1e-3, 3.0);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = speed(rng), y = ratio(rng) * x;
    worst = std::max(worst, ulps_apart(atan2_near_axis(y, x), std::atan2(y, x)));
  }
  for (const double t : {0.25, -0.25, std::nextafter(0.25, 0.0), 1e-300, -1e-12, 0.0, -0.0}) {
    worst = std::max(worst, ulps_apart(atan2_near_axis(t * 0.3, 0.3), std::atan2(t * 0.3, 0.3)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_TRUE(std::signbit(atan2_near_axis(-0.0, 1.0)));
}

TEST(FastMath, Atan2NearAxisIsTheLibraryElsewhere) {
  // Beyond 14 deg, backwards (x <= 0), on the axis and for NaN: exactly std::atan2.
  for (const double y : {0.26, -0.5, 1.0, 3.0, -7.0, 0.0, -0.0}) {
    for (const double x : {1.0, 0.5, 0.0, -0.0, -1.0, -0.2}) {
      if (x > 0 && std::abs(y) <= 0.25 * x) continue;
      EXPECT_EQ(atan2_near_axis(y, x), std::atan2(y, x)) << y << " " << x;
    }
  }
  EXPECT_TRUE(std::isnan(atan2_near_axis(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(atan2_near_axis(0.1, std::nan(""))));
}

TEST(FastMath, ExpNearZeroWithinTwoUlpsOfTheLibrary) {
  // The hull volume law's exponents (1e-3) and the whole series range |x| <= 1/32.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> x_of(-0.03125, 0.03125), small(-2e-3, 2e-3);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = (i % 2 ? x_of : small)(rng);
    worst = std::max(worst, ulps_apart(exp_near_zero(x), std::exp(x)));
  }
  for (const double x : {0.03125, -0.03125, 0.0, -0.0, 1e-300, -1e-17})
    worst = std::max(worst, ulps_apart(exp_near_zero(x), std::exp(x)));
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(exp_near_zero(0.0), 1.0);
}

TEST(FastMath, ExpNearZeroIsTheLibraryElsewhere) {
  for (const double x : {0.0313, -0.04, 1.0, -3.0, 700.0})
    EXPECT_EQ(exp_near_zero(x), std::exp(x)) << x;
  EXPECT_TRUE(std::isnan(exp_near_zero(std::nan(""))));
}

}  // namespace
}  // namespace glidekit
