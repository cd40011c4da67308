// Navigation with what a glider knows (no I/O; angles in radians, headings clockwise from
// north, vectors (north, east)).
//
//   dead reckoning   underwater, from the depth rate w (pressure sensor) and the flight model's
//                    steady glide-path angle xi of the phase: horizontal speed through water
//                    U = |w| / tan|xi| along the compass heading psi ([E01]: Seaglider's
//                    flight-model speed); the position p_dr = p_fix + integral of U (cos psi,
//                    sin psi) dt (+ c_est t for the estimate of where it is).
//   current estimate at a surfacing: c_est = (p_gps - p_dr,water) / T_underwater, the
//                    depth-averaged current ([E01]: the GPS fix against the flight-model dead
//                    reckoning; what glider data centres publish as u, v).
//   steering         the heading whose water velocity U (cos psi, sin psi) plus c_est points
//                    at the waypoint (the navigation triangle, [F21]: course = heading + crab
//                    angle): with the bearing beta and c = c_a b + c_x n (n to starboard of b),
//                    psi = beta - asin(c_x / U), speed made good U cos(psi - beta) + c_a > 0.
//                    When |c_est| >= U no heading makes good towards every waypoint: the glider
//                    heads straight into the estimated current (it loses the least ground) and
//                    the segment is flagged current_too_strong.
#pragma once

#include "glidekit/core/types.hpp"

namespace glidekit::mission {

struct Steer {
  double heading_rad = 0;
  double crab_rad = 0;  // heading - bearing, wrapped to (-pi, pi]
  double speed_made_good_m_s = 0;
  bool current_too_strong = false;
};

/// (vector to the waypoint, glider speed through water U > 0, estimated current) => heading.
Steer steer(double to_north_m, double to_east_m, double water_speed_m_s, double c_north_m_s,
            double c_east_m_s) noexcept;

/// Dead-reckoned horizontal speed through the water from the depth rate and the glide-path
/// angle the flight model predicts for the phase: |w| / tan|xi| (0 when |xi| is ~0).
double dead_reckoned_speed(double depth_rate_m_s, double glide_angle_rad) noexcept;

/// Wrap an angle to [0, 2 pi).
double wrap_2pi(double a) noexcept;

}  // namespace glidekit::mission
