#include "glidekit/actuators/buoyancy_engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "glidekit/core/config_ranges.hpp"
#include "glidekit/core/types.hpp"

namespace glidekit::actuators {

namespace {

// Built-in defaults (docs/actuators-control.md, "Buoyancy engine"). Derived from mechanics
// for [Seed]'s engine (piston 18 cm, 36 V, tested 0-25 bar in 5 bar steps), since
// its eq. 6-7 tables are not in our text:
constexpr double kFullStrokeTimeS = 100.0;    // pump 2*range at 0 bar in 100 s (12 cc/s at
                                              // +/-600 cc; Slocum 200 m ext.: 20.5 cc/s)
constexpr double kPumpSlipAt25Bar = 0.05;     // internal leakage: rate 5 % lower at 25 bar
constexpr double kPumpEfficiency = 0.65;      // motor (~0.8) x pump and screw (~0.8)
constexpr double kNoLoadPowerW = 5.0;         // motor + driver at zero pressure (0.14 A at 36 V)
constexpr double kReturnStrokeTimeS = 120.0;  // valve return of 2*range at 0 dbar gauge
constexpr double kAtmosphereDbar = 10.1325;   // internal vacuum: driving head p + 1 atm
constexpr double kValvePowerW = 4.0;          // small 36 V solenoid valve while open
constexpr double kEngineSupplyV = 36.0;       // [Seed]'s test supply
constexpr double kTestMaxDbar = 250.0;        // 25 bar, [Seed]'s test range
constexpr int kTablePoints = 6;               // 0, 5, ..., 25 bar as in [Seed]'s test

std::vector<double> test_pressures_dbar() {
  std::vector<double> p(kTablePoints);
  for (int i = 0; i < kTablePoints; ++i) p[i] = kTestMaxDbar * i / (kTablePoints - 1);
  return p;
}

}  // namespace

BuoyancyEngineParams default_buoyancy_engine(double range_m3) {
  BuoyancyEngineParams e;
  const double q0 = 2.0 * range_m3 / kFullStrokeTimeS;
  const double qr0 = 2.0 * range_m3 / kReturnStrokeTimeS;
  const std::vector<double> p = test_pressures_dbar();
  std::vector<double> q(p.size()), w(p.size()), qr(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Pump (eq. 6 shape): rate nearly constant; power = no-load + hydraulic p*Q/eta.
    q[i] = q0 * (1.0 - kPumpSlipAt25Bar * p[i] / kTestMaxDbar);
    w[i] = kNoLoadPowerW + p[i] * kPaPerDbar * q[i] / kPumpEfficiency;
    // Return (eq. 7 shape): orifice flow driven by external pressure against the vacuum,
    // Q ~ sqrt(delta p), delta p = p_gauge + 1 atm.
    qr[i] = qr0 * std::sqrt((p[i] + kAtmosphereDbar) / kAtmosphereDbar);
  }
  if (range_m3 > 0) {
    e.pump_rate_m3_s = Table1D(p, q, "default pump_rate_m3_s");
    e.pump_power_w = Table1D(p, std::move(w), "default pump_power_w");
    e.return_rate_m3_s = Table1D(p, std::move(qr), "default return_rate_m3_s");
  } else {
    // No engine: zero rates hold the volume at 0.
    const std::vector<double> zero(p.size(), 0.0);
    e.pump_rate_m3_s = Table1D(p, zero);
    e.pump_power_w = Table1D(p, zero);
    e.return_rate_m3_s = Table1D(p, zero);
  }
  e.valve_power_w = kValvePowerW;
  e.supply_voltage_v = kEngineSupplyV;
  return e;
}

namespace {
constexpr double kMaxPressureDbar = 12000.0;
constexpr double kMaxRateM3S = 1e-3;
constexpr double kMaxPowerW = 1e4;
constexpr double kMaxVoltageV = 1000.0;
}  // namespace

BuoyancyEngineParams read_buoyancy_engine(cfg::Reader& r, double range_m3) {
  BuoyancyEngineParams e = default_buoyancy_engine(range_m3);
  const std::string base = r.path().empty() ? "" : r.path() + ".";

  // Ranges: pressures to full ocean depth (11 000 m ~ 11 200 dbar); a glider's pump moves a
  // few cc/s at up to a few hundred watts (glider-facts.md), so 1 L/s and 10 kW bound any.
  auto pump_p =
      cfg::optional_increasing_numbers(r, "pump_pressure_dbar", cfg::range(0, kMaxPressureDbar));
  auto pump_q = r.optional_numbers("pump_rate_m3_s", cfg::range(0, kMaxRateM3S));
  auto pump_w = r.optional_numbers("pump_power_w", cfg::range(0, kMaxPowerW));
  if (pump_p || pump_q || pump_w) {
    if (!pump_p) r.fail("pump_pressure_dbar", "is required with pump_rate_m3_s/pump_power_w");
    if (!pump_q) r.fail("pump_rate_m3_s", "is required with pump_pressure_dbar");
    if (!pump_w) r.fail("pump_power_w", "is required with pump_pressure_dbar");
    if (pump_q->size() != pump_p->size())
      r.fail("pump_rate_m3_s", fmt::format("expected {} values (one per pump_pressure_dbar), "
                                           "got {}",
                                           pump_p->size(), pump_q->size()));
    if (pump_w->size() != pump_p->size())
      r.fail("pump_power_w", fmt::format("expected {} values (one per pump_pressure_dbar), "
                                         "got {}",
                                         pump_p->size(), pump_w->size()));
    e.pump_rate_m3_s = Table1D(*pump_p, *pump_q, base + "pump_rate_m3_s");
    e.pump_power_w = Table1D(*pump_p, *pump_w, base + "pump_power_w");
  }
  auto ret_p =
      cfg::optional_increasing_numbers(r, "return_pressure_dbar", cfg::range(0, kMaxPressureDbar));
  auto ret_q = r.optional_numbers("return_rate_m3_s", cfg::range(0, kMaxRateM3S));
  if (ret_p || ret_q) {
    if (!ret_p) r.fail("return_pressure_dbar", "is required with return_rate_m3_s");
    if (!ret_q) r.fail("return_rate_m3_s", "is required with return_pressure_dbar");
    if (ret_q->size() != ret_p->size())
      r.fail("return_rate_m3_s", fmt::format("expected {} values (one per "
                                             "return_pressure_dbar), got {}",
                                             ret_p->size(), ret_q->size()));
    e.return_rate_m3_s = Table1D(*ret_p, *ret_q, base + "return_rate_m3_s");
  }
  e.valve_power_w = r.number_or("valve_power_w", e.valve_power_w, cfg::range(0, kMaxPowerW));
  e.supply_voltage_v =
      r.number_or("supply_voltage_v", e.supply_voltage_v, cfg::range_open_low(0, kMaxVoltageV));
  return e;
}

double deep_pump_efficiency(const BuoyancyEngineParams& e) noexcept {
  const std::vector<double>& p = e.pump_power_w.x();
  const std::vector<double>& w = e.pump_power_w.y();
  const std::vector<double>& q = e.pump_rate_m3_s.y();
  const std::size_t n = p.size();
  if (n == 0 || q.size() != n) return 1.0;
  const auto hydraulic_w = [&](std::size_t i) { return p[i] * kPaPerDbar * q[i]; };  // p*Q
  const auto physical = [](double eta) { return eta > 0.0 && eta <= 1.0; };
  if (n >= 2) {
    const double dh = hydraulic_w(n - 1) - hydraulic_w(n - 2);
    const double dw = w[n - 1] - w[n - 2];
    if (dw > 0.0 && physical(dh / dw)) return dh / dw;
  }
  if (w[n - 1] > 0.0 && physical(hydraulic_w(n - 1) / w[n - 1]))
    return hydraulic_w(n - 1) / w[n - 1];
  return 1.0;
}

double pump_power(const BuoyancyEngineParams& e, double pressure_dbar) noexcept {
  const std::vector<double>& p = e.pump_power_w.x();
  if (p.empty() || e.pump_rate_m3_s.empty() || !(pressure_dbar > p.back()))
    return e.pump_power_w(pressure_dbar);
  // Past the table: hydraulic power p*Q over the deep-end efficiency, added to the table's
  // last power (glider-facts.md: work p*dV; docs/actuators-control.md, "Deeper than the
  // table"). The rate is the table's, held (Fig. 10 of [Seed]: almost constant with p).
  const double q_end = e.pump_rate_m3_s(p.back());
  return e.pump_power_w.y().back() +
         (pressure_dbar - p.back()) * kPaPerDbar * q_end / deep_pump_efficiency(e);
}

BuoyancyEngineState initial_buoyancy_engine(double range_m3, double v0_m3, double t0_s) noexcept {
  BuoyancyEngineState s;
  s.motion = hold(t0_s, std::clamp(v0_m3, -range_m3, range_m3));
  s.direction = EngineDirection::idle;
  return s;
}

void command(const BuoyancyEngineParams& p, double range_m3, BuoyancyEngineState& s, double t0_s,
             double target_m3, double pressure_dbar) noexcept {
  const double v = volume_at(s, t0_s);
  const double target = std::clamp(target_m3, -range_m3, range_m3);
  if (target > v) {
    // Pump-out (forward): rate and power at the tick's pressure ([Seed] eq. 6).
    s.motion = start_motion(t0_s, v, target, p.pump_rate_m3_s(pressure_dbar),
                            pump_power(p, pressure_dbar));
    s.direction = EngineDirection::pump;
  } else if (target < v) {
    // Return (backward) through the solenoid valve: rate at the pressure (eq. 7).
    s.motion = start_motion(t0_s, v, target, p.return_rate_m3_s(pressure_dbar), p.valve_power_w);
    s.direction = EngineDirection::ret;
  } else {
    s.motion = hold(t0_s, v);
    s.direction = EngineDirection::idle;
  }
  if (s.motion.rate == 0.0) s.direction = EngineDirection::idle;
}

double pump_power_at(const BuoyancyEngineState& s, double t_s) noexcept {
  return s.direction == EngineDirection::pump ? power_at(s.motion, t_s) : 0.0;
}
double return_power_at(const BuoyancyEngineState& s, double t_s) noexcept {
  return s.direction == EngineDirection::ret ? power_at(s.motion, t_s) : 0.0;
}
double pump_energy_between(const BuoyancyEngineState& s, double ta_s, double tb_s) noexcept {
  return s.direction == EngineDirection::pump ? energy_between(s.motion, ta_s, tb_s) : 0.0;
}
double return_energy_between(const BuoyancyEngineState& s, double ta_s, double tb_s) noexcept {
  return s.direction == EngineDirection::ret ? energy_between(s.motion, ta_s, tb_s) : 0.0;
}

}  // namespace glidekit::actuators
