// A gridded current that varies in time, followed along the run's clock (issue 15 item 4):
// the run's UTC start is mission.start_utc, the one owner of the start time; the glider's
// drift follows a current that reverses; beyond the time axis, error or hold as configured.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "glidekit/core/error.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/io/sim_output.hpp"
#include "glidekit/io/utc_time.hpp"
#include "glidekit/sim/simulator.hpp"
#include "support/run_errors.hpp"

namespace glidekit::io {
namespace {

namespace fs = std::filesystem;

// tests/data/currents/reversing.cdl as a classic NetCDF file.
fs::path reversing_grid() {
  const fs::path out =
      fs::temp_directory_path() /
      ("glidekit-test-reversing-" + std::to_string(static_cast<long>(::getpid())) + ".nc");
  if (fs::exists(out)) return out;
  const std::string cmd =
      "ncgen -k classic -o '" + out.string() + "' '" +
      (fs::path(GLIDEKIT_TEST_DATA_DIR) / "currents" / "reversing.cdl").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "failed: " << cmd;
  return out;
}

std::string run_yaml(const std::string& current, const std::string& start_utc,
                     int duration_s = 1800) {
  return "vehicle: {builtin: east-sea-60kg}\n"
         "ocean: {latitude_deg: 37.5, longitude_deg: 130.5, profile: {builtin: east-sea-summer}" +
         (current.empty() ? std::string() : ", current: " + current) +
         "}\n"
         "mission: {builtin: default, " +
         (start_utc.empty() ? std::string() : "start_utc: '" + start_utc + "', ") +
         "yoyo: {dive_depth_m: 100, cycles: 0}}\n"
         "simulation: {duration_s: " +
         std::to_string(duration_s) +
         "}\n"
         "output: {builtin: default}\n";
}

std::string gridded(const std::string& outside) {
  return "{type: gridded, file: '" + reversing_grid().string() + "', outside: " + outside + "}";
}

struct Flown {
  SimRun run;
  sim::Data data;
};

Flown fly(const std::string& yaml) {
  Flown f{read_sim_run(load_run_text(yaml, "run.yaml")), sim::Data{}};
  sim::run(f.run.model, f.data);
  return f;
}

// The east position (m) in the recorded time series at time t (rows every second).
double east_at(const sim::Data& d, double t) {
  const std::size_t n = d.columns.size();
  const std::size_t kt = static_cast<std::size_t>(
      std::find(d.columns.begin(), d.columns.end(), "time_s") - d.columns.begin());
  const std::size_t ke = static_cast<std::size_t>(
      std::find(d.columns.begin(), d.columns.end(), "east_m") - d.columns.begin());
  for (std::size_t i = 0; i + n <= d.rows.size(); i += n)
    if (d.rows[i + kt] >= t - 1e-9) return d.rows[i + ke];
  ADD_FAILURE() << "no row at t = " << t;
  return 0;
}

TEST(TimeVaryingCurrent, DriftFollowsACurrentThatReverses) {
  const Flown moving = fly(run_yaml(gridded("error"), "2026-01-01T00:00:00Z"));
  const Flown still = fly(run_yaml("", "2026-01-01T00:00:00Z"));
  ASSERT_FALSE(moving.data.failed()) << sim::end_code_name(moving.data.end.code);
  ASSERT_FALSE(still.data.failed()) << sim::end_code_name(still.data.end.code);
  // u(t) = 0.2 (1 - t / 900) m/s for t in [0, 1800] s: the drift east is the integral,
  // 0.2 t - t^2 / 9000 m: 67.5 m at 450 s, 90 m at 900 s (the turn), 67.5 m at 1350 s and
  // back to 0 at 1800 s.
  for (double t : {450.0, 900.0, 1350.0, 1800.0}) {
    const double expected = 0.2 * t - t * t / 9000.0;
    const double drift = east_at(moving.data, t) - east_at(still.data, t);
    EXPECT_NEAR(drift, expected, 3.0) << "t = " << t;
  }
}

TEST(TimeVaryingCurrent, MissionStartUtcIsTheRunsClock) {
  // Half an hour later the current starts westward: the drift is the mirror image.
  const Flown late = fly(run_yaml(gridded("error"), "2026-01-01T00:30:00Z"));
  const Flown still = fly(run_yaml("", "2026-01-01T00:30:00Z"));
  ASSERT_FALSE(late.data.failed()) << sim::end_code_name(late.data.end.code);
  EXPECT_NEAR(east_at(late.data, 900.0) - east_at(still.data, 900.0), -90.0, 3.0);
  // The start is the run's, with or without a gridded current.
  ASSERT_TRUE(run_start_utc(still.run.model));
  EXPECT_EQ(format_utc_time(*run_start_utc(still.run.model)), "2026-01-01T00:30:00Z");
  EXPECT_EQ(
      summary_json(late.run.model, sim::summarize(late.run.model, late.data), {})["start_time_utc"],
      "2026-01-01T00:30:00Z");
}

TEST(TimeVaryingCurrent, OutsideTheTimeAxisErrorEndsTheRunHoldFliesOn) {
  // Starting at 00:30, the file's last time (01:00) is run time 1800 s.
  const Flown error = fly(run_yaml(gridded("error"), "2026-01-01T00:30:00Z", 2400));
  EXPECT_TRUE(error.data.failed());
  EXPECT_NEAR(error.data.t_s, 1801.0, 1.0);
  EXPECT_NE(error.data.end.detail.find("time out of range"), std::string::npos)
      << error.data.end.detail;
  const Flown hold = fly(run_yaml(gridded("hold"), "2026-01-01T00:30:00Z", 2400));
  EXPECT_FALSE(hold.data.failed()) << sim::end_code_name(hold.data.end.code);
  EXPECT_NEAR(hold.data.t_s, 2400.0, 1.0);
}

TEST(TimeVaryingCurrent, OneOwnerOfTheStartTime) {
  const std::string both = run_yaml("{type: gridded, file: '" + reversing_grid().string() +
                                        "', start_time: '2026-01-01T00:00:00Z'}",
                                    "2026-01-01T00:00:00Z");
  std::string e = testing::run_config_error(both);
  EXPECT_NE(e.find("ocean.current.start_time"), std::string::npos) << e;
  EXPECT_NE(e.find("mission.start_utc"), std::string::npos) << e;
  e = testing::run_config_error(run_yaml(gridded("error"), "2026-01-02T00:00:00Z"));
  EXPECT_NE(e.find("mission.start_utc: 2026-01-02T00:00:00Z is outside the time axis"),
            std::string::npos)
      << e;
  e = testing::run_config_error(run_yaml("", "noon"));
  EXPECT_NE(e.find("mission.start_utc"), std::string::npos) << e;
  EXPECT_NE(e.find("expected an ISO-8601 UTC time"), std::string::npos) << e;
}

}  // namespace
}  // namespace glidekit::io
