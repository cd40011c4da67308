#include <gtest/gtest.h>

#include <random>

#include "glidekit/actuators/actuators.hpp"
#include "glidekit/core/error.hpp"
#include "support/config_helpers.hpp"

namespace glidekit::actuators {
namespace {

using glidekit::testing::map;
using glidekit::testing::num;

TEST(Battery, ThePapersPackIs17MJ) {
  const BatteryParams b = battery_from_cells(400, 3.7, 3.2);
  EXPECT_NEAR(b.capacity_j / 3600.0, 4736.0, 1e-9);
  EXPECT_NEAR(b.capacity_j, 17.0496e6, 1.0);
  cfg::Node n = map();
  cfg::Reader r(n, "vehicle.battery");
  EXPECT_DOUBLE_EQ(read_battery(r).capacity_j, b.capacity_j);  // the default
}

TEST(Battery, FromWhWithUsableFractionAndEmpty) {
  cfg::Node n = map();
  n.set("capacity_wh", num(3381));
  n.set("usable_fraction", num(0.9));
  cfg::Reader r(n, "vehicle.battery");
  const BatteryParams b = read_battery(r);
  EXPECT_NEAR(b.usable_j(), 3381 * 3600 * 0.9, 1e-6);
  BatteryState s;
  EXPECT_FALSE(empty(b, s));
  s.used_j = b.usable_j() - 1.0;
  EXPECT_FALSE(empty(b, s));
  EXPECT_NEAR(remaining_j(b, s), 1.0, 1e-6);
  s.used_j = b.usable_j();
  EXPECT_TRUE(empty(b, s));

  cfg::Node both = map();
  both.set("capacity_wh", num(100));
  both.set("cells", num(10));
  cfg::Reader rb(both, "vehicle.battery");
  EXPECT_THROW(read_battery(rb), InputError);
}

TEST(Hotel, PerPhaseOrOnePower) {
  cfg::Node n = map();
  n.set("power_w", num(0.8));
  n.set("climb_w", num(1.0));
  cfg::Reader r(n, "vehicle.hotel");
  const HotelParams h = read_hotel(r);
  EXPECT_DOUBLE_EQ(hotel_power_w(h, Phase::dive), 0.8);
  EXPECT_DOUBLE_EQ(hotel_power_w(h, Phase::climb), 1.0);
  EXPECT_DOUBLE_EQ(hotel_power_w(h, Phase::surface), 0.8);
  EXPECT_EQ(phase_name(Phase::climb), "climb");
}

TEST(Energy, ColumnNames) {
  EXPECT_EQ(power_column(Consumer::engine_pump), "power_engine_pump_w");
  EXPECT_EQ(energy_column(Consumer::hotel), "energy_hotel_j");
  EXPECT_EQ(consumer_name(Consumer::moving_mass), "moving_mass");
  for (Consumer c : kConsumers) {
    EXPECT_EQ(power_column(c), "power_" + std::string(consumer_name(c)) + "_w");
    EXPECT_EQ(energy_column(c), "energy_" + std::string(consumer_name(c)) + "_j");
  }
}

// A random mission of ticks: each consumer's cumulative energy sums to the battery drain,
// and each consumer's energy is its closed-form power x moving time.
TEST(Energy, BatteryDrainEqualsSumOfConsumers) {
  ActuatorParams p;
  const double range = 600e-6;
  p.engine = default_buoyancy_engine(range);
  cfg::Node e = map();
  cfg::Reader rm(e, "mm");
  p.moving_mass = read_moving_mass(rm, -0.075, 0.075);
  cfg::Reader rr(e, "rudder");
  p.rudder = read_rudder(rr);
  p.thruster = default_thruster();
  p.hotel = HotelParams{0.5, 0.6, 2.0, false};
  p.battery = battery_from_cells(400, 3.7, 3.2);

  ActuatorState s;
  s.engine = initial_buoyancy_engine(range, 0.0);
  s.moving_mass = initial_moving_mass(p.moving_mass, 0.0);
  s.rudder = initial_rudder(*p.rudder);
  EnergyAccount acc;
  BatteryState bat;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double t = 0.0;
  double pump_time_check = 0.0;
  const double dt = 1.0;
  for (int k = 0; k < 5000; ++k, t += dt) {
    if (k % 97 == 0) {
      command(p.engine, range, s.engine, t, u01(rng) < 0.5 ? -range : range, 250.0 * u01(rng));
    }
    command(p.moving_mass, s.moving_mass, t, -0.075 + 0.15 * u01(rng));
    command(*p.rudder, s.rudder, t, u01(rng) - 0.5);
    command(*p.thruster, s.thruster, k % 300 < 30 ? 1.0 : 0.0);
    s.phase = static_cast<Phase>(k / 700 % 3);
    ConsumerArray dE{};
    energy_between(p, s, t, t + dt, dE);
    // Pump energy is exactly the held power x moving time.
    pump_time_check +=
        s.engine.direction == EngineDirection::pump
            ? moving_time_between(s.engine.motion, t, t + dt) * s.engine.motion.power_w
            : 0.0;
    ConsumerArray pw{};
    power_at(p, s, t + 0.5 * dt, pw);
    EXPECT_DOUBLE_EQ(at(pw, Consumer::hotel), hotel_power_w(p.hotel, s.phase));
    EXPECT_DOUBLE_EQ(at(pw, Consumer::thruster), power_w(*p.thruster, s.thruster));
    EXPECT_DOUBLE_EQ(at(pw, Consumer::moving_mass),
                     moving_at(s.moving_mass.x, t + 0.5 * dt) ? p.moving_mass.power_w : 0.0);
    acc.power_w = pw;
    charge(acc, bat, dE);
  }
  EXPECT_NEAR(bat.used_j, acc.total_j(), 1e-12 * bat.used_j);
  EXPECT_GT(at(acc.energy_j, Consumer::engine_pump), 0.0);
  EXPECT_GT(at(acc.energy_j, Consumer::engine_return), 0.0);
  EXPECT_GT(at(acc.energy_j, Consumer::moving_mass), 0.0);
  EXPECT_GT(at(acc.energy_j, Consumer::rudder), 0.0);
  EXPECT_NEAR(at(acc.energy_j, Consumer::thruster), 39.36 * 17 * 30, 1e-6);
  EXPECT_NEAR(at(acc.energy_j, Consumer::engine_pump), pump_time_check, 1e-9);
  // Hotel: 5000 s split by phase (dive 0-699, climb 700-1399, surface 1400-2099, ...).
  double hotel = 0.0;
  for (int k = 0; k < 5000; ++k) hotel += hotel_power_w(p.hotel, static_cast<Phase>(k / 700 % 3));
  EXPECT_NEAR(at(acc.energy_j, Consumer::hotel), hotel, 1e-9);
  EXPECT_FALSE(empty(p.battery, bat));
}

}  // namespace
}  // namespace glidekit::actuators
