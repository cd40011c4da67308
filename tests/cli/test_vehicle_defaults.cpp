// A vehicle file without a battery or hotel section used to get east-sea-60kg's pack (17 MJ,
// 100 % usable) and the 0.5 W hotel load in silence (slocum-g2 flew 93.2 days on it). The
// built-in gliders now give their own; a file that does not is told, on stderr and in the
// summary's defaults_used, which defaults it took and whose they are.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace glidekit {
namespace {

namespace fs = std::filesystem;

std::string slurp_vehicle(const std::string& name) {
  std::ifstream in(fs::path(GLIDEKIT_SOURCE_DATA_DIR) / "vehicles" / (name + ".yaml"));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(VehicleDefaults, AFileWithoutBatteryOrHotelIsToldWhoseDefaultsItGot) {
  // slocum-like without its battery and hotel sections (they sit together before hydro:).
  std::string y = slurp_vehicle("slocum-like");
  const std::size_t a = y.find("\nbattery:"), b = y.find("\nhydro:");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  ASSERT_LT(a, b);
  y.erase(a, b - a);
  ASSERT_EQ(y.find("hotel:"), std::string::npos);
  const fs::path file = fs::temp_directory_path() / "glidekit-test-no-battery.yaml";
  std::ofstream(file) << y;
  const testing::CliResult r =
      testing::run_glidekit("simulate --vehicle '" + file.string() + "' --cycles 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("glidekit simulate: note: vehicle.battery gives no capacity: the built-in "
                       "default is east-sea-60kg's pack"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("17.05 MJ), 100 % usable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("note: vehicle.hotel gives no power"), std::string::npos) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc.at("defaults_used").size(), 2U) << doc.at("defaults_used").dump();
  // The built-in file, with its own sections: no note, nothing in defaults_used.
  const testing::CliResult own =
      testing::run_glidekit("simulate --vehicle slocum-like --cycles 1 --json");
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_EQ(own.err.find("note:"), std::string::npos) << own.err;
  EXPECT_FALSE(nlohmann::json::parse(own.out).contains("defaults_used"));
  // Nor for the default run's vehicle, east-sea-60kg, whose pack the default is.
  const testing::CliResult def = testing::run_glidekit("simulate --cycles 1 --json");
  ASSERT_EQ(def.exit_code, 0) << def.err;
  EXPECT_EQ(def.err.find("note:"), std::string::npos) << def.err;
  fs::remove(file);
}

}  // namespace
}  // namespace glidekit
