// Stage: the glider's sensors (sim/stages.hpp).
#include <algorithm>
#include <cmath>

#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/sim/stages.hpp"

namespace glidekit::sim {

control::Measurements measure(const Model& m, const Data& d) noexcept {
  const Vector3 p = dynamics::position(d.x);
  const Vector3 e = dynamics::euler_from_quaternion(dynamics::attitude(d.x));
  control::Measurements meas;
  meas.depth_m = p.z();
  // The altimeter: the altitude above the bottom under the glider, within its range.
  if (const auto b = m.ocean->bottom_depth_at(p); b && *b - p.z() <= m.altimeter_range_m)
    meas.altitude_m = *b - p.z();
  meas.pitch_rad = e[1];
  meas.yaw_rad = e[2];
  // Heading rate from the body rates, as a glider's attitude sensor gives it (Fossen 2021,
  // eq. 2.29): psi_dot = (q sin phi + r cos phi) / cos theta.
  meas.yaw_rate_rad_s = (d.dyn.nu[4] * std::sin(e[0]) + d.dyn.nu[5] * std::cos(e[0])) /
                        std::max(std::cos(e[1]), 1e-3);
  meas.v_north_m_s = d.dyn.p_dot.x();
  meas.v_east_m_s = d.dyn.p_dot.y();
  return meas;
}

}  // namespace glidekit::sim
