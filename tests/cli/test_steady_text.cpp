// What `glidekit steady` prints about its water, the engine range and turns (the table; the
// numbers are tests/study/test_steady_water.cpp's).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace glidekit::testing {
namespace {

TEST(SteadyText, DepthOptionNamesTheWaterAndTheHull) {
  const CliResult r =
      run_glidekit("steady --net-mass-kg 0.42643 --pitch-deg -34.684 --depth-m 105");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rho = 1027.268 kg/m3 (the run's ocean at 105 m)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("from the run's ocean at 105 m (7.96 degC, 34.37 psu)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(compressed to 105.81 dbar, 7.96 degC)"), std::string::npos) << r.out;
  // A density alone: the viscosity's water is named (the surface's).
  const CliResult d =
      run_glidekit("steady --net-mass-kg 0.42643 --pitch-deg -34.684 --density-kg-m3 1027.3");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("from the run's ocean at the surface (25.20 degC, 32.60 psu)"),
            std::string::npos)
      << d.out;
  const CliResult bad = run_glidekit("steady --net-mass-kg 0.4 --pitch-deg -35 --depth-m -1");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
}

TEST(SteadyText, EngineBeyondItsRangeIsFlaggedInTheTableAndJson) {
  const std::string args = "steady --vehicle slocum-g2 --net-volume-cc 233 --pitch-deg -26 --both";
  const CliResult r = run_glidekit(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("engine range +-233.0 cc"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("! dV beyond the engine's +-233.0 cc by "), std::string::npos) << r.out;
  const CliResult j = run_glidekit(args + " --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  for (const auto& row : doc.at("rows"))
    EXPECT_FALSE(row.at("within_engine_range").get<bool>()) << row.dump();
  // Within the range: no flag.
  const CliResult ok = run_glidekit("steady --net-buoyancy-pct 1 --pitch-deg -35");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out.find("! dV beyond"), std::string::npos) << ok.out;
}

TEST(SteadyText, TurnTableSaysWhatThePitchSets) {
  const CliResult r = run_glidekit("steady --net-buoyancy-pct 1 --pitch-deg -35 --rudder-deg 25");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("--pitch-deg / --glide-angle-deg set that straight glide's trim, not the "
                       "spiral's pitch"),
            std::string::npos)
      << r.out;
  // The straight glide alone has no such line.
  const CliResult s = run_glidekit("steady --net-buoyancy-pct 1 --pitch-deg -35");
  EXPECT_EQ(s.out.find("spiral's pitch"), std::string::npos) << s.out;
}

TEST(SteadyText, VehicleFlagAndDefaultRunPrintTheSameWater) {
  const CliResult a = run_glidekit(
      "steady --vehicle east-sea-60kg --net-buoyancy-pct 1 "
      "--pitch-deg -35 --json");
  const CliResult b = run_glidekit("steady --net-buoyancy-pct 1 --pitch-deg -35 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja.at("density_kg_m3"), jb.at("density_kg_m3"));
  EXPECT_EQ(ja.at("kinematic_viscosity_m2_s"), jb.at("kinematic_viscosity_m2_s"));
  EXPECT_EQ(ja.at("shallowest_dive_deg"), jb.at("shallowest_dive_deg"));
  EXPECT_EQ(ja.at("rows"), jb.at("rows"));
}

}  // namespace
}  // namespace glidekit::testing
