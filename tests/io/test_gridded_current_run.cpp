// A gridded current's `outside` policy enforced in flight (issue 13 item 4): a run built from
// config (io::read_sim_run) with the launch point far from the grid. `error` ends the run as
// failed, naming the position and the grid's extent; `hold` flies on with the edge values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "glidekit/core/types.hpp"
#include "glidekit/io/current_reader.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/ocean/current_fields.hpp"
#include "glidekit/sim/simulator.hpp"

namespace glidekit::io {
namespace {

namespace fs = std::filesystem;

// tests/data/currents/cmems_linear.cdl (latitude 37-38 N) as a classic NetCDF file.
fs::path linear_grid() {
  const fs::path out =
      fs::temp_directory_path() /
      ("glidekit-test-gridded-run-" + std::to_string(static_cast<long>(::getpid())) + ".nc");
  if (fs::exists(out)) return out;
  const std::string cmd =
      "ncgen -k classic -o '" + out.string() + "' '" +
      (fs::path(GLIDEKIT_TEST_DATA_DIR) / "currents" / "cmems_linear.cdl").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "failed: " << cmd;
  return out;
}

// The default run launched at `latitude_deg`, 130.6 E, in the linear grid (0.5 to 200 m), for
// 600 s, diving to 150 m.
std::string run_yaml(double latitude_deg, const std::string& current, int dive_depth_m = 150,
                     int duration_s = 600) {
  return "vehicle: {builtin: east-sea-60kg}\n"
         "ocean:\n"
         "  latitude_deg: " +
         std::to_string(latitude_deg) +
         "\n"
         "  longitude_deg: 130.6\n"
         "  profile: {builtin: east-sea-summer}\n"
         "  current: " +
         current +
         "\n"
         "mission: {builtin: default, yoyo: {dive_depth_m: " +
         std::to_string(dive_depth_m) +
         "}}\n"
         "simulation: {duration_s: " +
         std::to_string(duration_s) +
         "}\n"
         "output: {builtin: default}\n";
}

struct Flown {
  sim::Data data;
  SimRun run;
};

Flown fly(const std::string& yaml) {
  Flown f{sim::Data{}, read_sim_run(load_run_text(yaml, "run.yaml"))};
  sim::run(f.run.model, f.data);
  return f;
}

std::string gridded(const std::string& outside) {
  return "{type: gridded, file: '" + linear_grid().string() + "', outside: " + outside + "}";
}

TEST(GriddedCurrentRun, OutsideErrorEndsTheRunNamingPositionAndExtent) {
  const Flown f = fly(run_yaml(10.0, gridded("error")));
  EXPECT_TRUE(f.data.failed());
  const std::string& why = f.data.end.detail;
  EXPECT_NE(why.find("position 10.0000 N 130.6000 E"), std::string::npos) << why;
  EXPECT_NE(why.find("outside the current grid of"), std::string::npos) << why;
  EXPECT_NE(why.find("latitude out of range"), std::string::npos) << why;
  EXPECT_NE(why.find("latitude 37 to 38 deg N"), std::string::npos) << why;
  EXPECT_LE(f.data.t_s, 1.0) << "the run must end at its first tick, not fly on held values";
}

TEST(GriddedCurrentRun, OutsideErrorInsideTheGridFliesTheWholeRun) {
  const Flown f = fly(run_yaml(37.5, gridded("error")));
  EXPECT_FALSE(f.data.failed()) << f.data.end.detail;
  EXPECT_NEAR(f.data.t_s, 600.0, 1.0);
  // Diving below the grid's deepest level (200 m) leaves it too. (east-sea-60kg is rated to
  // 200 m, its file's depth_rating_m: raised here so that the glider can go below the grid.)
  std::string deep_yaml = run_yaml(37.5, gridded("error"), 250, 1200);
  const std::string builtin = "vehicle: {builtin: east-sea-60kg}";
  deep_yaml.replace(deep_yaml.find(builtin), builtin.size(),
                    "vehicle: {builtin: east-sea-60kg, depth_rating_m: 300}");
  const Flown deep = fly(deep_yaml);
  EXPECT_TRUE(deep.data.failed());
  EXPECT_NE(deep.data.end.detail.find("depth out of range"), std::string::npos)
      << deep.data.end.detail;
  EXPECT_NE(deep.data.end.detail.find("depth 0.5 to 200 m"), std::string::npos)
      << deep.data.end.detail;
}

TEST(GriddedCurrentRun, OutsideHoldFliesOnTheEdgeValues) {
  const Flown held = fly(run_yaml(10.0, gridded("hold")));
  const Flown still = fly(run_yaml(10.0, "{type: none}"));
  ASSERT_FALSE(held.data.failed()) << held.data.end.detail;
  ASSERT_FALSE(still.data.failed()) << still.data.end.detail;
  // The drift the current adds, over the run, is a mean of the held east velocity over the
  // depths and times flown: between its extremes over the water column and the run.
  const double drift_east_m_s =
      (held.data.x[1] - still.data.x[1]) / held.data.t_s;  // state (north, east, down, ...)
  const auto field =
      std::dynamic_pointer_cast<const ocean::GriddedCurrent>(held.run.model.ocean->current());
  ASSERT_NE(field, nullptr);
  double lo = 1e9, hi = -1e9;
  for (double z = 0; z <= 220.0; z += 10.0)
    for (double t = 0; t <= 600.0; t += 60.0) {
      const double u = field->velocity_ned(Vector3(0, 0, z), t).y();
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
  EXPECT_GT(lo, 0.5) << "the edge of the linear grid flows east at about 1 m/s";
  EXPECT_GE(drift_east_m_s, lo - 0.01);
  EXPECT_LE(drift_east_m_s, hi + 0.01);
}

// Issue 13 item 16: an altitude above the bottom at or above the climb depth flew 9 s "cycles".
std::string sim_error(const std::string& yaml) {
  try {
    read_sim_run(load_run_text(yaml, "run.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(AltitudeAndBottom, AltitudeAboveTheClimbDepthIsAnErrorNamingBothKeys) {
  const std::string base =
      "vehicle: {builtin: east-sea-60kg}\n"
      "ocean: {builtin: east-sea-summer, bottom_depth_m: 300}\n"
      "simulation: {builtin: default}\n"
      "output: {builtin: default}\n";
  std::string e = sim_error(base + "mission: {builtin: default, yoyo: {altitude_m: 400}}\n");
  EXPECT_NE(e.find("mission.yoyo.altitude_m"), std::string::npos) << e;
  EXPECT_NE(e.find("ocean.bottom_depth_m = 300 m"), std::string::npos) << e;
  EXPECT_NE(e.find("inflection at -100 m"), std::string::npos) << e;
  EXPECT_NE(e.find("below 290 m"), std::string::npos) << e;
  // Exactly at the climb depth (300 - 290 = 10 m) is no cycle either; just below it flies.
  e = sim_error(base + "mission: {builtin: default, yoyo: {altitude_m: 290}}\n");
  EXPECT_NE(e.find("mission.yoyo.altitude_m"), std::string::npos) << e;
  EXPECT_EQ(sim_error(base + "mission: {builtin: default, yoyo: {altitude_m: 25}}\n"),
            "(no InputError)");
  // The mission's own bottom depth, without one in the ocean.
  e = sim_error(
      "vehicle: {builtin: east-sea-60kg}\nocean: {builtin: east-sea-summer}\n"
      "simulation: {builtin: default}\noutput: {builtin: default}\n"
      "mission: {builtin: default, yoyo: {altitude_m: 400, bottom_depth_m: 300}}\n");
  EXPECT_NE(e.find("mission.yoyo.bottom_depth_m = 300 m"), std::string::npos) << e;
}

}  // namespace
}  // namespace glidekit::io
