// Buoyancy engine: displaced-volume offset v in [-range, +range] m^3.
//
// Hydraulic engine of [Seed] (piston 18 cm, ball screw, 36 V): pumping oil out into
// the piston (forward, v increasing) is driven by the motor, whose advance rate is almost
// constant with external pressure and whose power rises with it ([Seed] eq. 6, Fig. 10-11);
// the return (backward, v decreasing) is through a solenoid valve, driven by the external
// pressure against the internal vacuum, so its rate rises with pressure ([Seed] eq. 7, Fig.
// 12), at a constant valve power. The paper's tables are not in our text: the built-in
// defaults are derived in docs/actuators-control.md (hydraulic power p*Q/eta + no-load).
//
// Zero-order hold: the rate and power are taken at the pressure of the commanding tick.
//
// Deeper than the pump tables' last pressure the rate is held (the paper's "advancing speed
// remained almost constant, regardless of the pressure", Fig. 10) and the power keeps rising
// with the hydraulic power p*Q (mechanical work p*dV, glider-facts.md) at the efficiency of the
// table's deep end: pump_power(), not the table's held end value.
#pragma once

#include "glidekit/actuators/motion.hpp"
#include "glidekit/core/config.hpp"
#include "glidekit/core/table.hpp"

namespace glidekit::actuators {

// The half-range of v is not a parameter here: its one owner is the vehicle
// (vehicle::Vehicle::buoyancy_engine.range_m3, key vehicle.buoyancy_engine.range_m3); the
// functions that clamp to it take it as `range_m3`.
struct BuoyancyEngineParams {
  Table1D pump_rate_m3_s;    // forward rate vs external pressure [dbar] (eq. 6 curve)
  Table1D pump_power_w;      // forward electrical power vs pressure [dbar] (eq. 6); read it
                             // through pump_power(), which continues it past its last point
  Table1D return_rate_m3_s;  // backward rate vs pressure [dbar] (eq. 7)
  double valve_power_w = 0;  // solenoid valve power while returning
  double supply_voltage_v = 0;
};

/// Built-in defaults (docs/actuators-control.md) for an engine of half-range `range_m3`.
BuoyancyEngineParams default_buoyancy_engine(double range_m3);
/// Reads the performance keys of the engine map (vehicle.buoyancy_engine); the range comes
/// from the vehicle. Absent keys take the built-in defaults. Keys: pump_pressure_dbar,
/// pump_rate_m3_s, pump_power_w, return_pressure_dbar, return_rate_m3_s, valve_power_w,
/// supply_voltage_v.
BuoyancyEngineParams read_buoyancy_engine(cfg::Reader& r, double range_m3);

/// Forward electrical power at external pressure p [dbar], W. Within the table: the table.
/// Past its last point p_e: P(p) = P(p_e) + (p - p_e) * Q(p_e) / eta_e, the hydraulic power
/// p*Q (rate held at Q(p_e)) over the deep-end efficiency eta_e = deep_pump_efficiency().
double pump_power(const BuoyancyEngineParams& e, double pressure_dbar) noexcept;
/// eta_e, hydraulic over electrical power at the table's deep end: the incremental efficiency
/// d(p*Q)/dP of its last segment when that lies in (0, 1] (0.65 for the built-in table, whose
/// P = P0 + p*Q/0.65); else the mean p*Q/P at the last point when in (0, 1]; else 1 (the
/// mechanical work p*dV alone, the least any pump can draw).
double deep_pump_efficiency(const BuoyancyEngineParams& e) noexcept;

enum class EngineDirection { idle, pump, ret };

struct BuoyancyEngineState {
  Motion motion;  // volume offset v [m^3] over time
  EngineDirection direction = EngineDirection::idle;
};

/// Engine resting at v0 (clamped to [-range_m3, range_m3]) from t0.
BuoyancyEngineState initial_buoyancy_engine(double range_m3, double v0_m3,
                                            double t0_s = 0) noexcept;
/// Tick at t0: (state, target, pressure at t0) => new motion from v(t0) toward the target
/// clamped to [-range_m3, range_m3], at the table rate for p_dbar (pump when increasing,
/// return when decreasing).
void command(const BuoyancyEngineParams& p, double range_m3, BuoyancyEngineState& s, double t0_s,
             double target_m3, double pressure_dbar) noexcept;

/// Volume offset v(t) [m^3].
inline double volume_at(const BuoyancyEngineState& s, double t_s) noexcept {
  return position_at(s.motion, t_s);
}
/// Pump-out (forward) and return (valve) power at t [W].
double pump_power_at(const BuoyancyEngineState& s, double t_s) noexcept;
double return_power_at(const BuoyancyEngineState& s, double t_s) noexcept;
/// Energy over [ta, tb] [J] attributed to the pump and to the valve.
double pump_energy_between(const BuoyancyEngineState& s, double ta_s, double tb_s) noexcept;
double return_energy_between(const BuoyancyEngineState& s, double ta_s, double tb_s) noexcept;

}  // namespace glidekit::actuators
