// The time series: every column holds the quantity its name says. The columns are one table
// of {name, unit, value} (sim/simulator.cpp), so a column cannot drift from its name by
// position; these checks catch a value wired to the wrong name (temperature and salinity
// swapped, a consumer's power under another's name, degrees for radians).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "glidekit/sim/simulator.hpp"
#include "glidekit/sim/time_series.hpp"
#include "sim_fixtures.hpp"

namespace glidekit::sim {
namespace {

struct Recorded {
  Model m;
  Data d;
  std::map<std::string, std::size_t> index;
  std::size_t rows = 0;
  double at(std::size_t row, const std::string& name) const {
    const auto it = index.find(name);
    EXPECT_NE(it, index.end()) << "no column " << name;
    return it == index.end() ? std::nan("") : d.rows[row * d.columns.size() + it->second];
  }
};

Recorded record_run() {
  Recorded r;
  r.m = glidekit::testing::simple_run();
  r.m.settings.record = true;
  r.m.settings.duration_s = 900;
  r.m.settings.output_interval_s = 5;
  r.m.finalize();
  run(r.m, r.d);
  for (std::size_t k = 0; k < r.d.columns.size(); ++k) r.index[r.d.columns[k]] = k;
  r.rows = r.d.rows.size() / r.d.columns.size();
  return r;
}

TEST(TimeSeries, NamesAndUnitsComeFromOneTable) {
  const auto names = time_series_columns();
  const auto units = time_series_units();
  ASSERT_EQ(names.size(), units.size());
  std::map<std::string, int> seen;
  for (const auto& n : names) EXPECT_EQ(++seen[n], 1) << "column " << n << " twice";
  // The unit agrees with the name's suffix.
  const std::map<std::string, std::string> by_suffix = {{"_deg_s", "degree s-1"},
                                                        {"_kg_m3", "kg m-3"},
                                                        {"_m_s", "m s-1"},
                                                        {"_m3", "m3"},
                                                        {"_deg", "degree"},
                                                        {"_kg", "kg"},
                                                        {"_psu", "1"},
                                                        {"_c", "degree_C"},
                                                        {"_m", "m"},
                                                        {"_s", "s"},
                                                        {"_n", "N"},
                                                        {"_v", "V"},
                                                        {"_w", "W"},
                                                        {"_j", "J"}};
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string& n = names[k];
    if (n == "latitude_deg" || n == "longitude_deg" || n == "phase" || n == "cycles_completed")
      continue;
    std::string expected;
    // "_deg_s" before "_s", "_kg_m3" before "_m3": take the longest matching suffix.
    std::size_t best = 0;
    for (const auto& [suffix, unit] : by_suffix)
      if (n.size() > suffix.size() &&
          n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0 && suffix.size() > best) {
        best = suffix.size();
        expected = unit;
      }
    EXPECT_EQ(units[k], expected) << n;
  }
}

TEST(TimeSeries, EveryRowCarriesTheWaterItWasIn) {
  // The test water is 10 degC, 35 psu, 1025 kg/m3 at every depth: a temperature column
  // holding the salinity (or the density) fails at the first row.
  const Recorded r = record_run();
  ASSERT_FALSE(r.d.failed()) << sim::end_code_name(r.d.end.code);
  ASSERT_GT(r.rows, 100u);
  for (std::size_t i = 0; i < r.rows; ++i) {
    ASSERT_NEAR(r.at(i, "temperature_c"), 10.0, 1e-9) << "row " << i;
    ASSERT_NEAR(r.at(i, "salinity_psu"), 35.0, 1e-9) << "row " << i;
    ASSERT_NEAR(r.at(i, "density_kg_m3"), 1025.0, 1e-9) << "row " << i;
    ASSERT_NEAR(r.at(i, "current_north_m_s"), 0.0, 1e-12);
    ASSERT_NEAR(r.at(i, "current_east_m_s"), 0.0, 1e-12);
  }
}

TEST(TimeSeries, ColumnsAgreeWithTheStateAndWithEachOther) {
  const Recorded r = record_run();
  ASSERT_FALSE(r.d.failed()) << sim::end_code_name(r.d.end.code);
  const Data& d = r.d;
  const std::size_t last = r.rows - 1;
  // The final row is the final state (sim::finish).
  EXPECT_DOUBLE_EQ(r.at(last, "time_s"), d.t_s);
  EXPECT_DOUBLE_EQ(r.at(last, "north_m"), d.x[dynamics::kPos + 0]);
  EXPECT_DOUBLE_EQ(r.at(last, "east_m"), d.x[dynamics::kPos + 1]);
  EXPECT_DOUBLE_EQ(r.at(last, "depth_m"), d.x[dynamics::kPos + 2]);
  const Vector3 e = dynamics::euler_from_quaternion(dynamics::attitude(d.x));
  EXPECT_NEAR(r.at(last, "pitch_deg"), e[1] * kRadToDeg, 1e-9);
  EXPECT_NEAR(r.at(last, "yaw_deg"), e[2] * kRadToDeg, 1e-9);
  EXPECT_NEAR(r.at(last, "engine_volume_m3"), actuators::volume_at(d.act.engine, d.t_s), 1e-15);
  EXPECT_DOUBLE_EQ(r.at(last, "cycles_completed"), static_cast<double>(d.cycles.size()));
  EXPECT_NEAR(r.at(last, "battery_remaining_j"),
              actuators::remaining_j(r.m.actuators.battery, d.battery), 1e-6);
  for (auto c : actuators::kConsumers)
    EXPECT_DOUBLE_EQ(r.at(last, std::string(actuators::energy_column(c))),
                     d.energy.energy_j[static_cast<std::size_t>(c)])
        << actuators::energy_column(c);
  // The pump and the hotel both drew energy, and differently: their columns are not swapped.
  EXPECT_GT(r.at(last, "energy_engine_pump_j"), 0.0);
  EXPECT_NE(r.at(last, "energy_engine_pump_j"), r.at(last, "energy_hotel_j"));

  bool dived = false, climbed = false;
  for (std::size_t i = 1; i < r.rows; ++i) {
    const double U = r.at(i, "speed_through_water_m_s");
    const double uh = r.at(i, "horizontal_speed_through_water_m_s");
    const double w = r.at(i, "vertical_speed_m_s");  // up positive; no current: through water
    // |U| = |(u, v, w)| in the body frame; U^2 = uh^2 + w^2 in NED.
    EXPECT_NEAR(U, std::hypot(std::hypot(r.at(i, "u_m_s"), r.at(i, "v_m_s")), r.at(i, "w_m_s")),
                1e-9);
    EXPECT_NEAR(U * U, uh * uh + w * w, 1e-9);
    EXPECT_NEAR(r.at(i, "speed_over_ground_m_s"), uh, 1e-9);
    if (U > 0.1 && std::abs(r.at(i, "angle_of_attack_deg")) < 15.0) {
      // Gliding (not turning over at an inflection), in the vertical plane (no roll, no
      // sideslip): glide angle = pitch - angle of attack, and tan(glide) = w / uh.
      EXPECT_NEAR(r.at(i, "glide_angle_deg"), r.at(i, "pitch_deg") - r.at(i, "angle_of_attack_deg"),
                  0.05)
          << "row " << i;
      EXPECT_NEAR(std::tan(r.at(i, "glide_angle_deg") * kDegToRad) * uh, w, 1e-6);
    }
    // Descending heavy, ascending light: net mass and vertical speed have opposite signs in
    // steady flight.
    if (w < -0.05 && r.at(i, "net_mass_kg") > 0) dived = true;
    if (w > 0.05 && r.at(i, "net_mass_kg") < 0) climbed = true;
    EXPECT_GE(r.at(i, "time_s"), r.at(i - 1, "time_s"));
    EXPECT_GE(r.at(i, "cycles_completed"), r.at(i - 1, "cycles_completed"));
    EXPECT_GE(r.at(i, "energy_hotel_j"), r.at(i - 1, "energy_hotel_j"));
    EXPECT_NEAR(r.at(i, "power_hotel_w"), 0.5, 1e-12);  // the fixture's hotel load
  }
  EXPECT_TRUE(dived);
  EXPECT_TRUE(climbed);
}

}  // namespace
}  // namespace glidekit::sim
