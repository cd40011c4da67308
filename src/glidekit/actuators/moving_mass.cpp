#include "glidekit/actuators/moving_mass.hpp"

#include <algorithm>

#include "glidekit/core/types.hpp"

namespace glidekit::actuators {

namespace {
// Built-in defaults (docs/actuators-control.md, "Moving mass").
constexpr double kTravelRateMS = 0.002;  // ball-screw drive: 15 cm full travel in 75 s
constexpr double kMotorPowerW = 5.0;     // small geared DC motor while moving
constexpr double kRollRateDegS = 10.0;   // roll of the mass about x
constexpr double kRollPowerW = 3.0;
}  // namespace

MovingMassParams read_moving_mass(cfg::Reader& r, double x_min_m, double x_max_m,
                                  double max_roll_rad) {
  MovingMassParams p;
  p.x_min_m = x_min_m;
  p.x_max_m = x_max_m;
  if (x_max_m < x_min_m) r.fail_here("moving-mass travel limits are reversed");
  p.max_roll_rad = max_roll_rad;
  // Ranges: a lead screw moves mm/s (1 m/s bounds any); motors of at most a kilowatt.
  p.travel_rate_m_s = r.number_or("travel_rate_m_s", kTravelRateMS, cfg::range_open_low(0, 1));
  p.power_w = r.number_or("power_w", kMotorPowerW, cfg::range(0, 1000));
  p.roll_rate_rad_s =
      r.number_or("roll_rate_deg_s", kRollRateDegS, cfg::range_open_low(0, 360)) * kDegToRad;
  p.roll_power_w = r.number_or("roll_power_w", kRollPowerW, cfg::range(0, 1000));
  return p;
}

MovingMassState initial_moving_mass(const MovingMassParams& p, double x0_m, double roll0_rad,
                                    double t0_s) noexcept {
  MovingMassState s;
  s.x = hold(t0_s, std::clamp(x0_m, p.x_min_m, p.x_max_m));
  s.roll = hold(t0_s, std::clamp(roll0_rad, -p.max_roll_rad, p.max_roll_rad));
  return s;
}

void command(const MovingMassParams& p, MovingMassState& s, double t0_s, double x_target_m,
             double roll_target_rad) noexcept {
  const double x = x_at(s, t0_s);
  const double roll = roll_at(s, t0_s);
  s.x = start_motion(t0_s, x, std::clamp(x_target_m, p.x_min_m, p.x_max_m), p.travel_rate_m_s,
                     p.power_w);
  s.roll = start_motion(t0_s, roll, std::clamp(roll_target_rad, -p.max_roll_rad, p.max_roll_rad),
                        p.roll_rate_rad_s, p.roll_power_w);
}

double power_at(const MovingMassState& s, double t_s) noexcept {
  return power_at(s.x, t_s) + power_at(s.roll, t_s);
}

double energy_between(const MovingMassState& s, double ta_s, double tb_s) noexcept {
  return energy_between(s.x, ta_s, tb_s) + energy_between(s.roll, ta_s, tb_s);
}

}  // namespace glidekit::actuators
