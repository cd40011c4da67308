#include "glidekit/mission/navigation.hpp"

#include <cmath>

namespace glidekit::mission {

double wrap_2pi(double a) noexcept {
  const double r = std::fmod(a, 2 * kPi);
  return r < 0 ? r + 2 * kPi : r;
}

Steer steer(double to_north_m, double to_east_m, double water_speed_m_s, double c_north_m_s,
            double c_east_m_s) noexcept {
  Steer s;
  const double beta = std::atan2(to_east_m, to_north_m);  // bearing, clockwise from north
  const double bn = std::cos(beta), be = std::sin(beta);
  // Components of the current along the bearing and to starboard of it, n = (-sin b, cos b).
  const double c_a = c_north_m_s * bn + c_east_m_s * be;
  const double c_x = -c_north_m_s * be + c_east_m_s * bn;
  const double U = water_speed_m_s;
  const double c = std::hypot(c_north_m_s, c_east_m_s);
  if (!(U > c)) {
    // No heading makes way against it in every direction: head into the current.
    s.heading_rad = c > 0 ? wrap_2pi(std::atan2(-c_east_m_s, -c_north_m_s)) : wrap_2pi(beta);
    s.current_too_strong = true;
    s.speed_made_good_m_s = U * std::cos(s.heading_rad - beta) + c_a;
  } else {
    // The navigation triangle: U sin(psi - beta) + c_x = 0 ([F21], crab angle).
    const double crab = -std::asin(c_x / U);
    s.heading_rad = wrap_2pi(beta + crab);
    s.speed_made_good_m_s = U * std::cos(crab) + c_a;
  }
  s.crab_rad = std::remainder(s.heading_rad - beta, 2 * kPi);
  return s;
}

double dead_reckoned_speed(double depth_rate_m_s, double glide_angle_rad) noexcept {
  const double t = std::tan(std::abs(glide_angle_rad));
  return t > 1e-3 ? std::abs(depth_rate_m_s) / t : 0.0;
}

}  // namespace glidekit::mission
