// `glidekit ocean`: the water column table and the buoyancy change of a surface-neutral vehicle.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace glidekit::testing {
namespace {

namespace fs = std::filesystem;

nlohmann::json json_of(const std::string& args) {
  const CliResult r = run_glidekit(args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  EXPECT_EQ(r.err, "") << args;
  return nlohmann::json::parse(r.out);  // throws (test error) unless exactly one document
}

const nlohmann::json& row_at(const nlohmann::json& doc, double depth_m) {
  for (const auto& row : doc["rows"])
    if (std::abs(row["depth_m"].get<double>() - depth_m) < 1e-9) return row;
  ADD_FAILURE() << "no row at " << depth_m << " m";
  return doc["rows"][0];
}

TEST(CliOcean, DefaultSummerSixtyKgGliderIsHeavierAt30m) {
  // The seed paper (Fig. 4): 9.7 degC over 0-30 m; a 60 kg glider weighs 150 g more at 30 m.
  const nlohmann::json doc = json_of("ocean --json --rigid-hull --vehicle-mass-kg 60");
  EXPECT_EQ(doc["ocean"]["eos"], "teos10");
  EXPECT_DOUBLE_EQ(doc["ocean"]["latitude_deg"].get<double>(), 37.5533);
  EXPECT_DOUBLE_EQ(doc["vehicle"]["mass_kg"].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(doc["vehicle"]["hull_compressibility_per_dbar"].get<double>(), 0.0);
  const auto& rows = doc["rows"];
  ASSERT_EQ(rows.size(), 25u);  // the surface level and the 24 deeper levels, to 1000 m
  EXPECT_DOUBLE_EQ(rows.front()["depth_m"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(rows.front()["buoyancy_change_g"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(rows.back()["depth_m"].get<double>(), 1000.0);
  const auto& r30 = row_at(doc, 30);
  EXPECT_NEAR(rows.front()["temperature_c"].get<double>() - r30["temperature_c"].get<double>(), 9.7,
              1e-9);
  const double g30 = r30["buoyancy_change_g"].get<double>();
  EXPECT_GT(g30, 30.0);
  EXPECT_LT(g30, 400.0);
  // Internal consistency: V = 60 kg / rho(0), dm = V (rho(30) - rho(0)).
  const double rho0 = rows.front()["density_kg_m3"].get<double>();
  const double rho30 = r30["density_kg_m3"].get<double>();
  EXPECT_NEAR(g30, 1000.0 * 60.0 / rho0 * (rho30 - rho0), 1e-6);
  for (const auto& row : rows) {
    for (const char* key : {"depth_m", "pressure_dbar", "temperature_c", "salinity_psu",
                            "density_kg_m3", "buoyancy_change_g"})
      EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_GE(row["buoyancy_change_g"].get<double>(), 0.0);  // denser everywhere below
  }
}

TEST(CliOcean, VolumeOptionAndHullCompressibilityOfTheRunsVehicle) {
  // A volume V gives the same table as the mass rho(0) V.
  const nlohmann::json byv = json_of("ocean --json --rigid-hull --vehicle-volume-m3 0.05");
  const double rho0 = byv["rows"][0]["density_kg_m3"].get<double>();
  const double g30 = row_at(byv, 30)["buoyancy_change_g"].get<double>();
  EXPECT_NEAR(g30, 1000.0 * 0.05 * (row_at(byv, 30)["density_kg_m3"].get<double>() - rho0), 1e-6);
  // The default run's vehicle gives a hull compressibility: the hull shrinks, so the gain is
  // smaller than with a rigid hull of the same mass.
  const nlohmann::json veh = json_of("ocean --json");
  const double kappa = veh["vehicle"]["hull_compressibility_per_dbar"].get<double>();
  EXPECT_GT(kappa, 0.0);
  const nlohmann::json rigid = json_of("ocean --json --rigid-hull --vehicle-mass-kg " +
                                       std::to_string(veh["vehicle"]["mass_kg"].get<double>()));
  EXPECT_LT(row_at(veh, 200)["buoyancy_change_g"].get<double>(),
            row_at(rigid, 200)["buoyancy_change_g"].get<double>());
  EXPECT_GT(row_at(veh, 30)["buoyancy_change_g"].get<double>(), 30.0);
}

TEST(CliOcean, HumanTableAndSteps) {
  const CliResult r = run_glidekit("ocean --vehicle-mass-kg 60 --step-m 100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("buoyancy_change_g"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("density_kg_m3"), std::string::npos);
  EXPECT_NE(r.out.find("   1000.0 "), std::string::npos) << r.out;
  const nlohmann::json doc = json_of("ocean --json --step-m 100");
  EXPECT_EQ(doc["rows"].size(), 11u);  // 0, 100, ..., 1000
}

TEST(CliOcean, RunFileAndBadInput) {
  const fs::path dir =
      fs::temp_directory_path() / ("glidekit-cli-ocean-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "winter.yaml") << "ocean: {builtin: east-sea-winter}\n";
  const nlohmann::json w = json_of("ocean '" + (dir / "winter.yaml").string() + "' --json");
  // Mixed to 100 m: the change there is compression only, much smaller than in summer.
  EXPECT_LT(std::abs(row_at(w, 100)["buoyancy_change_g"].get<double>()), 40.0);
  EXPECT_DOUBLE_EQ(row_at(w, 100)["temperature_c"].get<double>(), 12.0);
  // A run file without a vehicle section has the default run's vehicle (README, "A run"):
  // its mass and hull, as with no run file at all.
  const nlohmann::json def = json_of("ocean --json");
  EXPECT_EQ(w["vehicle"]["mass_kg"].get<double>(), def["vehicle"]["mass_kg"].get<double>());
  EXPECT_EQ(w["vehicle"]["hull_compressibility_per_dbar"].get<double>(),
            def["vehicle"]["hull_compressibility_per_dbar"].get<double>());
  EXPECT_GT(w["vehicle"]["hull_compressibility_per_dbar"].get<double>(), 0.0);

  std::ofstream(dir / "bad.yaml") << "ocean: {builtin: east-sea-summer, eos: teos11}\n";
  CliResult r = run_glidekit("ocean '" + (dir / "bad.yaml").string() + "' --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("ocean.eos"), std::string::npos) << r.err;
  r = run_glidekit("ocean --set ocean.profile.builtin=nowhere");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere"), std::string::npos) << r.err;
  r = run_glidekit("ocean --vehicle-mass-kg 60 --vehicle-volume-m3 0.05");
  EXPECT_EQ(r.exit_code, 2);
  r = run_glidekit("ocean --vehicle-mass-kg -1");
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace glidekit::testing
