#include <gtest/gtest.h>

#include <cmath>

#include "glidekit/actuators/buoyancy_engine.hpp"
#include "glidekit/core/error.hpp"
#include "support/config_helpers.hpp"

namespace glidekit::actuators {
namespace {

using glidekit::testing::list;
using glidekit::testing::map;
using glidekit::testing::num;

constexpr double kRange = 600e-6;  // east-sea-60kg: +/-600 cc

TEST(BuoyancyEngine, DefaultsArePlausibleForTheEastSeaEngine) {
  const BuoyancyEngineParams p = default_buoyancy_engine(kRange);
  // Table at the paper's test points 0..25 bar.
  ASSERT_EQ(p.pump_rate_m3_s.x().size(), 6u);
  EXPECT_DOUBLE_EQ(p.pump_rate_m3_s.x().back(), 250.0);
  // Forward rate almost constant (within 5 %), 12 cc/s at 0 bar.
  EXPECT_NEAR(p.pump_rate_m3_s(0.0), 12e-6, 1e-12);
  EXPECT_NEAR(p.pump_rate_m3_s(250.0) / p.pump_rate_m3_s(0.0), 0.95, 1e-12);
  // Full stroke (1200 cc) between 1 and 2 minutes at every pressure.
  for (double pr : {0.0, 100.0, 200.0, 250.0}) {
    const double t = 2 * kRange / p.pump_rate_m3_s(pr);
    EXPECT_GT(t, 60.0);
    EXPECT_LT(t, 120.0);
  }
  // Power rises with pressure: no-load + p Q / eta.
  EXPECT_NEAR(p.pump_power_w(0.0), 5.0, 1e-12);
  for (std::size_t i = 1; i < p.pump_power_w.y().size(); ++i)
    EXPECT_GT(p.pump_power_w.y()[i], p.pump_power_w.y()[i - 1]);
  const double q200 = p.pump_rate_m3_s(200.0);
  EXPECT_NEAR(p.pump_power_w(200.0), 5.0 + 2.0e6 * q200 / 0.65, 1e-9);
  // Electrical energy to pump the full stroke at 20 bar exceeds the mechanical work p dV.
  const double e200 = p.pump_power_w(200.0) * 2 * kRange / q200;
  EXPECT_GT(e200, 2.0e6 * 2 * kRange);
  // Return rate rises with pressure.
  for (std::size_t i = 1; i < p.return_rate_m3_s.y().size(); ++i)
    EXPECT_GT(p.return_rate_m3_s.y()[i], p.return_rate_m3_s.y()[i - 1]);
  EXPECT_NEAR(p.return_rate_m3_s(0.0), 10e-6, 1e-12);
  EXPECT_DOUBLE_EQ(p.valve_power_w, 4.0);
  EXPECT_DOUBLE_EQ(p.supply_voltage_v, 36.0);
}

TEST(BuoyancyEngine, RatesInterpolateBetweenTablePoints) {
  cfg::Node n = map();
  n.set("pump_pressure_dbar", list({0, 100, 250}));
  n.set("pump_rate_m3_s", list({10e-6, 9e-6, 6e-6}));
  n.set("pump_power_w", list({10, 30, 60}));
  n.set("return_pressure_dbar", list({0, 200}));
  n.set("return_rate_m3_s", list({5e-6, 25e-6}));
  n.set("valve_power_w", num(2.5));
  cfg::Reader r(n, "vehicle.buoyancy_engine");
  const BuoyancyEngineParams p = read_buoyancy_engine(r, kRange);
  EXPECT_NEAR(p.pump_rate_m3_s(50.0), 9.5e-6, 1e-18);
  EXPECT_NEAR(p.pump_rate_m3_s(175.0), 7.5e-6, 1e-18);
  EXPECT_NEAR(p.pump_power_w(175.0), 45.0, 1e-12);
  EXPECT_NEAR(p.pump_power_w(400.0), 60.0, 1e-12);  // the table itself holds its end
  // pump_power() continues it with the hydraulic power at the last segment's incremental
  // efficiency d(pQ)/dP = (2.5e6 * 6e-6 - 1e6 * 9e-6) / (60 - 30) = 0.2:
  // 60 W + 1.5e6 Pa * 6e-6 m3/s / 0.2 = 105 W at 400 dbar.
  EXPECT_NEAR(deep_pump_efficiency(p), 0.2, 1e-12);
  EXPECT_NEAR(pump_power(p, 175.0), 45.0, 1e-12);
  EXPECT_NEAR(pump_power(p, 400.0), 105.0, 1e-9);
  EXPECT_NEAR(p.return_rate_m3_s(50.0), 10e-6, 1e-18);
  EXPECT_DOUBLE_EQ(p.valve_power_w, 2.5);
  EXPECT_DOUBLE_EQ(p.supply_voltage_v, 36.0);  // default kept

  // The engine's actual motion uses the interpolated rate at the tick's pressure.
  BuoyancyEngineState s = initial_buoyancy_engine(kRange, -kRange);
  command(p, kRange, s, 0.0, kRange, 175.0);
  EXPECT_NEAR(volume_at(s, 10.0), -kRange + 10.0 * 7.5e-6, 1e-15);
  command(p, kRange, s, 10.0, -kRange, 50.0);  // reverse at 5 bar: return at 10 cc/s
  EXPECT_NEAR(volume_at(s, 12.0), -kRange + 75e-6 - 20e-6, 1e-15);
}

/// The pump's energy over a full stroke out (-kRange to +kRange), commanded again every 1 s
/// tick (zero-order hold) at a constant pressure; the valve must draw nothing meanwhile.
double full_stroke_pump_energy(const BuoyancyEngineParams& p, double pressure) {
  BuoyancyEngineState s = initial_buoyancy_engine(kRange, -kRange);
  double energy = 0.0;
  double t = 0.0;
  for (int k = 0; k < 200; ++k, t += 1.0) {
    command(p, kRange, s, t, kRange, pressure);
    energy += pump_energy_between(s, t, t + 1.0);
    EXPECT_EQ(return_energy_between(s, t, t + 1.0), 0.0);
  }
  EXPECT_DOUBLE_EQ(volume_at(s, t), kRange) << "at " << pressure << " dbar";
  return energy;
}

TEST(BuoyancyEngine, PumpEnergyAtConstantPressureIsTablePowerTimesTime) {
  const BuoyancyEngineParams p = default_buoyancy_engine(kRange);
  for (double pressure : {0.0, 37.0, 150.0, 200.0, 250.0}) {
    const double energy = full_stroke_pump_energy(p, pressure);
    const double time = 2 * kRange / p.pump_rate_m3_s(pressure);
    const double expected = p.pump_power_w(pressure) * time;
    EXPECT_NEAR(energy, expected, 1e-12 * expected) << "at " << pressure << " dbar";
  }
}

// Below the table's last pressure (250 dbar, [Seed]'s 25 bar test range) the energy of a
// stroke keeps rising as the mechanical work p dV over the efficiency: with the rate held at
// the table's end, E(p) = P0 T + p dV / eta, so the hydraulic part p dV / eta doubles from 250
// to 500 dbar and quadruples to 1000 dbar. Before the fix the table's end value was held and
// E was the same at 250, 500 and 1000 dbar (ratio 1), which this test fails.
TEST(BuoyancyEngine, PumpEnergyKeepsRisingPastTheTableAsHydraulicWork) {
  const BuoyancyEngineParams p = default_buoyancy_engine(kRange);
  EXPECT_NEAR(deep_pump_efficiency(p), 0.65, 1e-12);  // the built-in table's eta
  const double dv = 2 * kRange;
  const auto stroke_energy = [&](double pressure) { return full_stroke_pump_energy(p, pressure); };
  const double t_stroke = dv / p.pump_rate_m3_s(250.0);  // rate held past the table
  const double no_load_j = 5.0 * t_stroke;
  const auto hydraulic_j = [&](double pressure) { return stroke_energy(pressure) - no_load_j; };
  const double h250 = hydraulic_j(250.0);
  EXPECT_NEAR(h250, 2.5e6 * dv / 0.65, 1e-9 * h250);
  EXPECT_NEAR(hydraulic_j(500.0) / h250, 2.0, 1e-9);
  EXPECT_NEAR(hydraulic_j(1000.0) / h250, 4.0, 1e-9);
  // Never less than the mechanical work p dV (glider-facts.md: 600 cc at 20 bar ~ 1.2 kJ).
  for (double pressure : {500.0, 1000.0, 5000.0})
    EXPECT_GT(stroke_energy(pressure), pressure * 1e4 * dv) << "at " << pressure << " dbar";
}

TEST(BuoyancyEngine, DeepEfficiencyFallsBackToTheMeanOrTheMechanicalWork) {
  // One point: no last segment, so the mean efficiency p Q / P at it: 1e6 * 1e-5 / 20 = 0.5,
  // and 20 W + 2e6 Pa * 1e-5 m3/s / 0.5 = 60 W at 300 dbar.
  cfg::Node n = map();
  n.set("pump_pressure_dbar", list({100}));
  n.set("pump_rate_m3_s", list({1e-5}));
  n.set("pump_power_w", list({20}));
  cfg::Reader r(n, "vehicle.buoyancy_engine");
  BuoyancyEngineParams p = read_buoyancy_engine(r, kRange);
  EXPECT_NEAR(deep_pump_efficiency(p), 0.5, 1e-12);
  EXPECT_NEAR(pump_power(p, 300.0), 60.0, 1e-9);
  EXPECT_NEAR(pump_power(p, 50.0), 20.0, 1e-12);
  // A table that draws less than the hydraulic power: no efficiency above 1, so the mechanical
  // work alone (eta = 1): 5 W + 2e6 * 1e-5 = 25 W at 300 dbar.
  p.pump_power_w = Table1D({100}, {5});
  EXPECT_DOUBLE_EQ(deep_pump_efficiency(p), 1.0);
  EXPECT_NEAR(pump_power(p, 300.0), 25.0, 1e-9);
}

TEST(BuoyancyEngine, ReturnUsesValvePowerAndStopsAtTheLimit) {
  const BuoyancyEngineParams p = default_buoyancy_engine(kRange);
  BuoyancyEngineState s = initial_buoyancy_engine(kRange, kRange, 5.0);
  command(p, kRange, s, 5.0, -10 * kRange, 10.0);  // target beyond the range: clamped
  EXPECT_EQ(s.direction, EngineDirection::ret);
  EXPECT_DOUBLE_EQ(s.motion.target, -kRange);
  const double rate = p.return_rate_m3_s(10.0);
  const double t_full = 2 * kRange / rate;
  EXPECT_NEAR(volume_at(s, 5.0 + 0.5 * t_full), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(volume_at(s, 5.0 + 2 * t_full), -kRange);
  EXPECT_DOUBLE_EQ(return_power_at(s, 6.0), p.valve_power_w);
  EXPECT_DOUBLE_EQ(pump_power_at(s, 6.0), 0.0);
  EXPECT_NEAR(return_energy_between(s, 0.0, 1e4), p.valve_power_w * t_full, 1e-9);
  EXPECT_DOUBLE_EQ(pump_energy_between(s, 0.0, 1e4), 0.0);
  // Deeper, the valve returns faster.
  EXPECT_GT(p.return_rate_m3_s(200.0), rate);
}

TEST(BuoyancyEngine, CommandToCurrentVolumeIsIdle) {
  const BuoyancyEngineParams p = default_buoyancy_engine(kRange);
  BuoyancyEngineState s = initial_buoyancy_engine(kRange, 0.0);
  command(p, kRange, s, 1.0, 0.0, 100.0);
  EXPECT_EQ(s.direction, EngineDirection::idle);
  EXPECT_DOUBLE_EQ(pump_energy_between(s, 0.0, 10.0) + return_energy_between(s, 0.0, 10.0), 0.0);
}

TEST(BuoyancyEngine, ConfigErrorsNameTheKey) {
  cfg::Node n = map();
  n.set("pump_pressure_dbar", list({0, 100}));
  n.set("pump_rate_m3_s", list({1e-5, 1e-5, 1e-5}));
  n.set("pump_power_w", list({5, 10}));
  cfg::Reader r(n, "vehicle.buoyancy_engine");
  try {
    read_buoyancy_engine(r, kRange);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle.buoyancy_engine.pump_rate_m3_s"),
              std::string::npos)
        << e.what();
  }
  cfg::Node m = map();
  m.set("pump_rate_m3_s", list({1e-5}));
  cfg::Reader r2(m, "vehicle.buoyancy_engine");
  EXPECT_THROW(read_buoyancy_engine(r2, kRange), InputError);
}

TEST(BuoyancyEngine, AbsentKeysGiveDefaultsForAnyRange) {
  cfg::Node n = map();
  cfg::Reader r(n, "vehicle.buoyancy_engine");
  const BuoyancyEngineParams p = read_buoyancy_engine(r, 280e-6);
  // Same full-stroke time (100 s at 0 bar) for a smaller engine.
  EXPECT_NEAR(2 * 280e-6 / p.pump_rate_m3_s(0.0), 100.0, 1e-9);
}

}  // namespace
}  // namespace glidekit::actuators
