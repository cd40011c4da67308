#include "glidekit/actuators/rudder.hpp"

#include <algorithm>

#include "glidekit/core/types.hpp"

namespace glidekit::actuators {

namespace {
// Built-in defaults (docs/actuators-control.md, "Rudder").
constexpr double kMaxAngleDeg = 25.0;  // typical AUV/glider rudder stop
constexpr double kRateDegS = 20.0;     // small waterproof servo
constexpr double kServoPowerW = 0.5;   // servo while moving
}  // namespace

RudderParams read_rudder(cfg::Reader& r, double max_angle_rad) {
  RudderParams p;
  const double fallback_deg = max_angle_rad > 0 ? max_angle_rad * kRadToDeg : kMaxAngleDeg;
  p.max_angle_rad =
      r.number_or("max_angle_deg", fallback_deg, cfg::range_open_low(0, 90)) * kDegToRad;
  p.rate_rad_s = r.number_or("rate_deg_s", kRateDegS, cfg::range_open_low(0, 360)) * kDegToRad;
  p.power_w = r.number_or("power_w", kServoPowerW, cfg::range(0, 1000));
  return p;
}

RudderState initial_rudder(const RudderParams& p, double angle0_rad, double t0_s) noexcept {
  return RudderState{hold(t0_s, std::clamp(angle0_rad, -p.max_angle_rad, p.max_angle_rad))};
}

void command(const RudderParams& p, RudderState& s, double t0_s, double target_rad) noexcept {
  const double a = angle_at(s, t0_s);
  s.angle = start_motion(t0_s, a, std::clamp(target_rad, -p.max_angle_rad, p.max_angle_rad),
                         p.rate_rad_s, p.power_w);
}

}  // namespace glidekit::actuators
