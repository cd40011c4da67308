// glidekit calibrate, run as the real binary: the JSON keys, fit.csv and the fitted vehicle,
// and the exit codes of bad records (2) and a fit that does not converge (1).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace glidekit {
namespace {

namespace fs = std::filesystem;
using testing::run_glidekit;
const std::string kSlocum =
    (fs::path(GLIDEKIT_TEST_DATA_DIR) / "glider" / "gliderflight_data.csv").string();

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("glidekit-calib-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(CliCalibrate, JsonKeysFitCsvAndVehicle) {
  const fs::path out = temp_dir("out");
  const testing::CliResult r = run_glidekit(
      "calibrate --record '" + kSlocum + "' --pressure-range-dbar 10,35 --model dynamic --out '" +
      out.string() + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json d = nlohmann::json::parse(r.out);
  for (const char* k :
       {"parameters", "depth_rate_rms_m_s", "depth_rate_bias_m_s", "depth_rate_rms_smoothed_m_s",
        "speed_rms_m_s", "speed_bias_m_s", "samples_used", "dives"})
    EXPECT_TRUE(d.contains(k)) << k;
  for (const char* k :
       {"hull.displaced_volume_m3", "hydro.K_D0", "hull.compressibility_per_dbar"}) {
    ASSERT_TRUE(d["parameters"].contains(k)) << k;
    EXPECT_GT(d["parameters"][k]["standard_error"].get<double>(), 0.0);
    EXPECT_TRUE(d["parameters"][k]["value"].is_number());
    EXPECT_FALSE(d["parameters"][k]["at_lower_bound"].get<bool>()) << k;
  }
  EXPECT_NEAR(d["merckelbach"]["Cd0"].get<double>(), 0.155, 0.005);
  EXPECT_GE(d["dives"].size(), 17u);
  EXPECT_GT(d["samples_used"].get<int>(), 6000);

  std::ifstream csv(out / "fit.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "time_s,pressure_dbar,used,measured_depth_rate_m_s,smoothed_depth_rate_m_s,"
            "model_depth_rate_m_s,model_speed_m_s,measured_speed_m_s");
  int rows = 0, used = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    std::stringstream ss(line);
    std::string f;
    for (int i = 0; i < 3; ++i) std::getline(ss, f, ',');
    used += f == "1";
  }
  EXPECT_EQ(rows, 13140);
  EXPECT_EQ(used, d["samples_used"].get<int>());

  // The fitted vehicle is a vehicle glidekit reads, and it flies.
  const testing::CliResult s = run_glidekit("steady --vehicle '" + (out / "vehicle.yaml").string() +
                                            "' --net-volume-cc 150 --pitch-deg -22 --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const nlohmann::json row = nlohmann::json::parse(s.out)["rows"][0];
  EXPECT_GT(row["horizontal_speed_m_s"].get<double>(), 0.2);
  EXPECT_LT(row["horizontal_speed_m_s"].get<double>(), 0.45);
  fs::remove_all(out);
}

// Started from the laboratory model (slocum-like: a rigid hull, a third of the drag), the
// record pushes the hull compressibility below 0, its bound: the fit says so, in the table and
// in the JSON (an at-bound test of the wrong sign, or none, fails it).
TEST(CliCalibrate, AKeyEndingOnItsBoundIsFlagged) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "a whole steady fit more; the release build's job";
#endif
  const testing::CliResult r = run_glidekit("calibrate --record '" + kSlocum +
                                            "' --pressure-range-dbar 10,35 --vehicle slocum-like");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("note: hull.compressibility_per_dbar ended on its lower bound"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("note: hull.displaced_volume_m3"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("note: hydro.K_D0"), std::string::npos) << r.out;
}

TEST(CliCalibrate, TableNamesTheFigures) {
  const testing::CliResult r =
      run_glidekit("calibrate --record '" + kSlocum + "' --pressure-range-dbar 10,35 --fit Cd0,Vg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("hydro.K_D0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("speed through water"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("compressibility"), std::string::npos) << r.out;
}

TEST(CliCalibrate, BadRecordsExit2WithTheLocation) {
  const fs::path d = temp_dir("bad");
  const std::string header =
      "time_s,pressure_dbar,pitch_deg,buoyancy_drive_cm3,in_situ_density_kg_m3\n";
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(d / name) << text;
    return (d / name).string();
  };
  const std::string back =
      write("back.csv", header + "0,1,-20,-200,1020\n2,2,-20,-200,1020\n1,3,-20,-200,1020\n");
  testing::CliResult r = run_glidekit("calibrate --record '" + back + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("back.csv:4: column 'time_s': time goes backwards"), std::string::npos)
      << r.err;
  const std::string nan =
      write("nan.csv", header + "0,1,-20,-200,1020\n1,1,-20,NaN,1020\n2,3,-20,-200,1020\n");
  r = run_glidekit("calibrate --record '" + nan + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nan.csv:3: column 'buoyancy_drive_cm3' is NaN"), std::string::npos)
      << r.err;
  const std::string unit =
      write("unit.csv", "time_s,pressure_psi,pitch_deg,buoyancy_drive_cm3,in_situ_density_kg_m3\n");
  r = run_glidekit("calibrate --record '" + unit + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unit.csv:1: column 'pressure_psi': unknown unit"), std::string::npos)
      << r.err;
  // One dive only (the first 700 s of the real record hold one dive and its climb).
  std::ifstream in(kSlocum);
  std::string text, line;
  for (int i = 0; i < 700 && std::getline(in, line); ++i) text += line + "\n";
  const std::string one = write("one.csv", text);
  r = run_glidekit("calibrate --record '" + one + "' --pressure-range-dbar 10,35");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("too few dives"), std::string::npos) << r.err;
  r = run_glidekit("calibrate --record '" + kSlocum + "' --fit hydro.K_M");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown key 'hydro.K_M'"), std::string::npos) << r.err;
  r = run_glidekit("calibrate --record '" + kSlocum + "' --vehicle east-sea-60kg");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lift-drag"), std::string::npos) << r.err;
  fs::remove_all(d);
}

TEST(CliCalibrate, NoConvergenceExits1SayingWhy) {
  const testing::CliResult r =
      run_glidekit("calibrate --record '" + kSlocum +
                   "' --pressure-range-dbar 10,35 --set vehicle.hydro.K_D0=1 --max-iterations 1");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("did not converge after 1 iterations"), std::string::npos) << r.err;
}

TEST(CliCalibrate, ReplayJsonTextAndCsv) {
  // --fit none: slocum-g2 as it is, replayed through the 6-DOF.
  const fs::path out = temp_dir("replay");
  const std::string args = "calibrate --record '" + kSlocum +
                           "' --pressure-range-dbar 10,35 --fit none --replay --out '" +
                           out.string() + "'";
  const testing::CliResult r = run_glidekit(args + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json d = nlohmann::json::parse(r.out);
  EXPECT_TRUE(d["parameters"].empty());
  ASSERT_TRUE(d.contains("replay"));
  const nlohmann::json& p = d["replay"];
  for (const char* k :
       {"depth_rate_rms_m_s", "depth_rate_rms_smoothed_m_s", "depth_rate_bias_m_s", "speed_rms_m_s",
        "speed_bias_m_s", "pitch_rms_deg", "samples_used", "dives"})
    EXPECT_TRUE(p.contains(k)) << k;
  EXPECT_EQ(p["samples_used"].get<int>(), d["samples_used"].get<int>());
  EXPECT_EQ(p["dives"].size(), 18u);
  EXPECT_TRUE(p["dives"][0].contains("pitch_rms_deg"));
  EXPECT_LT(p["depth_rate_rms_smoothed_m_s"].get<double>(), 0.0065);
  EXPECT_LT(p["pitch_rms_deg"].get<double>(), 0.2);
  // The ADCP screen, in the fit's report and the replay's: dive 18's speed log contradicts
  // its own depth rate and pitch. On the others the built-in (the steady fit) replayed through
  // the 6-DOF is within 2.5 cm/s RMS (measured 1.56 cm/s; its bias, +0.92 cm/s, is the
  // steady fit's, docs/calibration.md "Replay").
  for (const nlohmann::json* j : {&d, &p}) {
    EXPECT_EQ((*j)["adcp_inconsistent_dives"], nlohmann::json::array({18})) << j->dump();
    EXPECT_EQ((*j)["speed_samples_consistent"].get<int>(), 2881);
    EXPECT_EQ((*j)["adcp_screen_deg"].get<double>(), 15.0);
  }
  EXPECT_LT(p["speed_rms_consistent_m_s"].get<double>(), 0.025);
  EXPECT_GT(p["speed_rms_consistent_m_s"].get<double>(), 0.005);
  const nlohmann::json& last = p["dives"].back();
  EXPECT_EQ(last["dive"].get<int>(), 18);
  EXPECT_FALSE(last["adcp_consistent"].get<bool>());
  EXPECT_GT(last["adcp_excess_glide_angle_deg"].get<double>(), 15.0);
  EXPECT_TRUE(p["dives"][0]["adcp_consistent"].get<bool>());

  std::ifstream csv(out / "replay.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "time_s,depth_m,used,replayed,model_depth_m,model_depth_rate_m_s,"
            "smoothed_depth_rate_m_s,model_speed_m_s,measured_speed_m_s,model_pitch_deg,"
            "recorded_pitch_deg,moving_mass_x_m");
  int rows = 0, replayed = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 11) << line;
    std::stringstream ss(line);
    std::string f;
    for (int i = 0; i < 4; ++i) std::getline(ss, f, ',');
    replayed += f == "1";
  }
  EXPECT_EQ(rows, 13140);
  EXPECT_GT(replayed, p["samples_used"].get<int>());  // the bottom inflections too

  const testing::CliResult t = run_glidekit(args);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("replay through the 6-DOF"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("pitch (achieved - recorded): RMS"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("left out: dive 18): RMS"), std::string::npos) << t.out;
  const testing::CliResult bad = run_glidekit("calibrate --record '" + kSlocum + "' --fit none,Vg");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'none'"), std::string::npos) << bad.err;
  fs::remove_all(out);
}

TEST(CliCalibrate, SlocumG2FliesLikeOneInTheSixDof) {
  // The calibrated vehicle, re-ballasted for ocean water as its YAML says, on a 10-80 m yo-yo
  // at 22 deg in the East Sea: a Slocum's 0.2-0.4 m/s horizontally.
  const fs::path d = temp_dir("g2");
  std::ofstream(d / "run.yaml")
      << "vehicle: {builtin: slocum-g2}\nocean: {builtin: east-sea-summer}\n"
         "mission: {builtin: default, yoyo: {dive_depth_m: 80, climb_depth_m: 10, pitch_deg: "
         "22}}\nsimulation: {builtin: default}\noutput: {builtin: default}\n";
  const testing::CliResult r = run_glidekit("simulate '" + (d / "run.yaml").string() +
                                            "' --set vehicle.hull.displaced_volume_m3=0.06830 "
                                            "--cycles 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(r.out);
  EXPECT_FALSE(s["failed"].get<bool>()) << r.out;
  EXPECT_GT(s["mean_horizontal_speed_m_s"].get<double>(), 0.2);
  EXPECT_LT(s["mean_horizontal_speed_m_s"].get<double>(), 0.4);
  fs::remove_all(d);
}

}  // namespace
}  // namespace glidekit
