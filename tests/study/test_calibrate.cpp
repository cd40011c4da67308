// glidekit calibrate on the real Slocum flight record (tests/data/glider, Merckelbach et al.
// 2019): the published drag coefficient, the depth-rate and ADCP-speed figures
// (docs/calibration.md), and the steady model against glidekit's own steady-glide solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "glidekit/calibration/calibration.hpp"
#include "glidekit/calibration/replay.hpp"
#include "glidekit/hydro/hydro_schema.hpp"
#include "glidekit/io/flight_record_csv.hpp"
#include "glidekit/study/calibrate.hpp"
#include "glidekit/study/reports.hpp"
#include "glidekit/vehicle/vehicle_schema.hpp"

namespace glidekit::study {
namespace {

namespace fs = std::filesystem;
const fs::path kSlocum = fs::path(GLIDEKIT_TEST_DATA_DIR) / "glider" / "gliderflight_data.csv";

CalibrateOutput run(const std::string& model, bool replay = false) {
  const io::RunTree tree = vehicle_tree(nullptr, "slocum-g2", {}, "calibrate");
  CalibrateRequest q;
  q.model = model;
  q.replay = replay;
  q.pressure_range_dbar = std::vector<double>{10, 35};
  return calibrate(tree, io::read_flight_record(kSlocum), q);
}

void expect_slocum_figures(const calibration::FitResult& r) {
  // Merckelbach et al. 2019: C_d0 ~ 0.15 on S = 0.1 m2; V_g ~ 70 kg / 1004 kg/m3.
  EXPECT_NEAR(r.params.Cd0, 0.153, 0.005);
  EXPECT_NEAR(r.params.volume_m3, 0.06963, 0.00002);
  EXPECT_GT(r.params.eps_per_pa, 3e-10);
  EXPECT_LT(r.params.eps_per_pa, 2e-9);
  // Raw depth rate: the pressure sensor's noise (~4 cm/s) dominates.
  EXPECT_GT(r.depth_rate_rms_m_s, 0.035);
  EXPECT_LT(r.depth_rate_rms_m_s, 0.042);
  EXPECT_LT(std::abs(r.depth_rate_bias_m_s), 0.0005);
  // Against the 15-sample running mean (measured: 0.60 cm/s steady, 0.57 cm/s dynamic).
  EXPECT_LT(r.depth_rate_rms_smoothed_m_s, 0.0062);
  // Against the ADCP (independent; measured: RMS 2.8 cm/s, bias +0.85 cm/s).
  EXPECT_EQ(r.speed_samples, 3049);
  EXPECT_LT(r.speed_rms_m_s, 0.029);
  EXPECT_LT(std::abs(r.speed_bias_m_s), 0.0095);
  EXPECT_GE(r.dives.size(), 17u);
}

TEST(CalibrateSlocum, SteadyModelOnTheRealRecord) {
  const CalibrateOutput c = run("steady");
  expect_slocum_figures(c.result);
  EXPECT_LT(c.result.depth_rate_rms_smoothed_m_s, 0.0061);
}

TEST(CalibrateSlocum, DynamicModelOnTheRealRecord) {
  const CalibrateOutput c = run("dynamic");
  expect_slocum_figures(c.result);
  // The dynamic model explains more of the depth rate than the steady one.
  EXPECT_LT(c.result.depth_rate_rms_smoothed_m_s, run("steady").result.depth_rate_rms_smoothed_m_s);
}

// The ADCP against the model per dive, leaving out the dives whose ADCP contradicts the
// measured depth rate and pitch: the median glide angle asin(|w| / U_adcp) more than 15 deg
// steeper than the pitch (a Slocum flies at 2-5 deg attack angle). The criterion uses the
// measurements only, not the model.
void expect_adcp_figures(const calibration::FitResult& f, const calibration::FlightRecord& r) {
  const std::vector<int> dive = calibration::dive_index(r);
  std::vector<int> rejected;
  double ss = 0, sb = 0;
  int n = 0;
  for (const auto& d : f.dives) {
    if (d.speed_samples == 0) continue;
    std::vector<double> excess;
    for (std::size_t i = 0; i < r.size(); ++i)
      if (dive[i] == d.dive && f.used[i] && r.has_speed[i])
        excess.push_back(
            std::asin(std::min(1.0, std::abs(f.smoothed_depth_rate_m_s[i]) / r.speed_m_s[i])) -
            std::abs(r.pitch_rad[i]));
    std::nth_element(excess.begin(), excess.begin() + excess.size() / 2, excess.end());
    if (excess[excess.size() / 2] > 15.0 * 3.14159265358979 / 180.0) {
      rejected.push_back(d.dive);
      continue;
    }
    ss += d.speed_samples * d.speed_rms_m_s * d.speed_rms_m_s;
    sb += d.speed_samples * d.speed_bias_m_s;
    n += d.speed_samples;
  }
  // One dive, the last (its ADCP reads ~0.2 m/s at a 0.15 m/s depth rate and 22 deg pitch).
  EXPECT_EQ(rejected, std::vector<int>{18});
  EXPECT_GT(n, 2800);
  // The report's own screen (calibration::score) finds the same dive and the same figures.
  std::vector<int> reported;
  for (const auto& d : f.dives)
    if (!d.adcp_consistent) reported.push_back(d.dive);
  EXPECT_EQ(reported, rejected);
  EXPECT_EQ(f.speed_samples_consistent, n);
  EXPECT_NEAR(f.speed_rms_consistent_m_s, std::sqrt(ss / n), 1e-12);
  EXPECT_NEAR(f.speed_bias_consistent_m_s, sb / n, 1e-12);
  // The figures against the ADCP: RMS under 2.5 cm/s, bias within +/-0.5 cm/s
  // (measured: 1.22 / +0.27 cm/s steady, 1.26 / +0.31 cm/s dynamic).
  EXPECT_LT(std::sqrt(ss / n), 0.025);
  EXPECT_LT(std::abs(sb / n), 0.005);
  EXPECT_LT(std::sqrt(ss / n), 0.0135);
}

TEST(CalibrateSlocum, AdcpSpeedPerDive) {
  const calibration::FlightRecord rec = io::read_flight_record(kSlocum);
  expect_adcp_figures(run("steady").result, rec);
  expect_adcp_figures(run("dynamic").result, rec);
}

TEST(CalibrateSlocum, FromTheLaboratoryDragItFindsTheSameFit) {
  // Starting at slocum-like's K_D0 = 2.15 kg/m (C_d0 = 0.042) and 300 cc off in volume.
  const io::RunTree tree = vehicle_tree(
      nullptr, "slocum-g2", {"vehicle.hydro.K_D0=2.15", "vehicle.hull.displaced_volume_m3=0.06993"},
      "calibrate");
  CalibrateRequest q;
  q.pressure_range_dbar = std::vector<double>{10, 35};
  const CalibrateOutput far = calibrate(tree, io::read_flight_record(kSlocum), q);
  const CalibrateOutput near = run("steady");
  EXPECT_NEAR(far.result.params.Cd0, near.result.params.Cd0, 1e-4);
  EXPECT_NEAR(far.result.params.volume_m3, near.result.params.volume_m3, 1e-8);
}

TEST(CalibrateSlocum, FittedVehicleYamlReadsBackWithTheFittedValues) {
  const CalibrateOutput c = run("steady");
  const fs::path dir = fs::temp_directory_path() / "glidekit-calibrate-test";
  fs::create_directories(dir);
  const fs::path yaml = dir / "vehicle.yaml";
  { std::ofstream(yaml) << c.vehicle_yaml; }
  const io::RunTree tree = vehicle_tree(nullptr, yaml.string(), {}, "calibrate");
  CalibrateRequest q;
  q.pressure_range_dbar = std::vector<double>{10, 35};
  const CalibrateOutput again = calibrate(tree, io::read_flight_record(kSlocum), q);
  for (std::size_t k = 0; k < c.result.parameters.size(); ++k)
    EXPECT_NEAR(again.result.parameters[k].initial, c.result.parameters[k].value,
                1e-8 * std::abs(c.result.parameters[k].value))
        << c.result.parameters[k].key;
  fs::remove_all(dir);
}

TEST(CalibrateSlocum, FittedMassWritesABallastOrLightensAComponent) {
  for (const char* volume : {"0.06993", "0.06933"}) {  // 300 cc more (heavier) or less
    const io::RunTree tree =
        vehicle_tree(nullptr, "slocum-g2",
                     {std::string("vehicle.hull.displaced_volume_m3=") + volume}, "calibrate");
    CalibrateRequest q;
    q.pressure_range_dbar = std::vector<double>{10, 35};
    q.fit = {"mg"};
    const calibration::FlightRecord rec = io::read_flight_record(kSlocum);
    const CalibrateOutput c = calibrate(tree, rec, q);
    const double fitted = c.result.parameters.at(0).value;
    EXPECT_NEAR(fitted, 70.0 * std::stod(volume) / 0.0696323, 0.01) << volume;
    const fs::path yaml = fs::temp_directory_path() / "glidekit-calibrate-mass.yaml";
    std::ofstream(yaml) << c.vehicle_yaml;
    const io::RunTree back = vehicle_tree(nullptr, yaml.string(), {}, "calibrate");
    const CalibrateOutput again = calibrate(back, rec, q);
    EXPECT_NEAR(again.result.parameters.at(0).initial, fitted, 1e-6) << c.vehicle_yaml;
    fs::remove(yaml);
  }
}

TEST(CalibrateSlocum, SteadySampleAgreesWithTheSteadyGlideSolver) {
  // glidekit steady for slocum-g2 at pitch -22 deg and net mass 0.2 kg, rho 1025, against
  // calibration::steady_sample with the vehicle's parameters (K = 1/2 rho S C).
  const io::RunTree tree = vehicle_tree(nullptr, "slocum-g2", {}, "steady");
  SteadyRequest q;
  q.net_mass_kg = {0.2};
  q.pitch_deg = {-22};
  q.density_kg_m3 = 1025.0;
  const nlohmann::json row = steady_doc(tree, true, q).at("rows").at(0);
  ASSERT_TRUE(row.at("feasible").get<bool>()) << row.dump();
  calibration::FlightParams p;
  p.mass_kg = 70.0;
  p.volume_m3 = 0.0696323;
  p.eps_per_pa = 0.0;  // at the surface (pressure 0) eps does not enter
  p.Cd0 = 7.703 / (0.5 * 1025 * 0.1);
  p.Cd1 = 537.6 / (0.5 * 1025 * 0.1);
  p.lift_slope = 385.9 / (0.5 * 1025 * 0.1);
  const double bd = (p.mass_kg - 0.2) / 1025.0 - p.volume_m3;  // m - rho V = 0.2 kg
  const calibration::SampleFlight f =
      calibration::steady_sample(p, -22.0 * 3.14159265358979 / 180.0, bd, 1025.0, 0.0);
  EXPECT_NEAR(f.speed_m_s, row.at("speed_m_s").get<double>(), 2e-3);
  EXPECT_NEAR(-f.depth_rate_m_s, row.at("vertical_speed_m_s").get<double>(), 1e-3);
  EXPECT_GT(f.speed_m_s, 0.2);
}

// The replay through the 6-DOF (calibration/replay.hpp) of the vehicle fitted with the
// dynamic model (the time-marching fit is the one whose inertia the 6-DOF shares). Measured
// (docs/calibration.md): depth rate 0.56 cm/s against the 15-sample mean (dynamic model 0.57,
// steady 0.60), bias -0.007 cm/s; ADCP 2.85 cm/s RMS, +0.87 cm/s bias on all 3049 samples
// (dynamic 2.85 / +0.89); without dive 18 1.26 cm/s, +0.30 cm/s; pitch followed to 0.083 deg.
TEST(CalibrateSlocum, ReplayThroughTheSixDofFliesLikeTheRecord) {
  const CalibrateOutput c = run("dynamic", true);
  ASSERT_TRUE(c.replay);
  const calibration::ReplayResult& p = *c.replay;
  const calibration::Scores& s = p.scores;
  const calibration::FitResult& f = c.result;
  EXPECT_EQ(p.dives_replayed, 18);
  EXPECT_EQ(s.samples_used, f.samples_used);  // every used sample replayed
  EXPECT_EQ(s.speed_samples, 3049);
  // Within 0.02 cm/s of the dynamic model's figures, and below the steady model's 0.60 cm/s
  // (the 0.5 cm/s is below this record's noise floor, docs/calibration.md).
  EXPECT_LT(s.depth_rate_rms_smoothed_m_s, f.depth_rate_rms_smoothed_m_s + 0.0002);
  EXPECT_LT(s.depth_rate_rms_smoothed_m_s, 0.0060);
  EXPECT_LT(std::abs(s.depth_rate_bias_m_s), 0.0005);
  EXPECT_GT(s.depth_rate_rms_m_s, 0.035);  // the pressure sensor's noise
  EXPECT_LT(s.depth_rate_rms_m_s, 0.042);
  // Against the ADCP, all samples: within 0.1 cm/s of the dynamic model's RMS and bias.
  EXPECT_LT(s.speed_rms_m_s, f.speed_rms_m_s + 0.001);
  EXPECT_LT(std::abs(s.speed_bias_m_s - f.speed_bias_m_s), 0.001);
  // The pitch follows the record (moving-mass feed-forward and feedback).
  EXPECT_LT(p.pitch_rms_rad * 180 / 3.14159265358979, 0.15);
  for (double d : p.dive_pitch_rms_rad) EXPECT_LT(d * 180 / 3.14159265358979, 0.2);
  // Per dive against the ADCP without the dive that contradicts its own depth rate (18): the
  // issue's figures, RMS under 2.5 cm/s and bias within +/-0.5 cm/s.
  calibration::FitResult g = f;
  static_cast<calibration::Scores&>(g) = s;
  expect_adcp_figures(g, io::read_flight_record(kSlocum));
  // replay.csv: one row per sample, a replayed row has every cell.
  EXPECT_EQ(c.replay_csv.find("nan"), std::string::npos);
  EXPECT_EQ(std::count(c.replay_csv.begin(), c.replay_csv.end(), '\n'), 13141);
}

// Constant inputs: the 6-DOF settles on the steady glide of the calibration's steady model
// (a dive at -22 deg with -200 cc, a climb at +24 deg with +200 cc, at a constant 20 dbar:
// with the pressure of a real descent the hull's compression speeds the glide up by ~0.1 mm/s
// each second, and the glider's inertia lags that by ~1.5 mm/s).
TEST(CalibrateSlocum, ReplayOfConstantInputsSettlesOnTheSteadyGlide) {
  const io::RunTree tree = vehicle_tree(nullptr, "slocum-g2", {}, "calibrate");
  cfg::Reader vr = tree.section("vehicle");
  const vehicle::Vehicle v = vehicle::read_vehicle(vr);
  cfg::Reader hr = vr.section("hydro");
  const std::shared_ptr<const hydro::HydroModel> h = hydro::read_hydro_model(hr, v, 1025.0);
  calibration::FlightRecord r;
  r.source = "constant";
  const double deg = 3.14159265358979 / 180.0;
  for (int k = 0; k < 4; ++k) {  // dive, climb, dive, climb: 400 s each
    const bool down = k % 2 == 0;
    for (int j = 0; j < 400; ++j) {
      r.time_s.push_back(400.0 * k + j);
      r.pressure_pa.push_back(20e4);
      r.pitch_rad.push_back(down ? -22 * deg : 24 * deg);
      r.buoyancy_drive_m3.push_back(down ? -200e-6 : 200e-6);
      r.density_kg_m3.push_back(1005.0);
      r.speed_m_s.push_back(0.0);
      r.has_speed.push_back(0);
      r.line.push_back(static_cast<int>(r.time_s.size()));
    }
  }
  const std::vector<char> used = calibration::mask(r, calibration::MaskOptions{});
  const calibration::ReplayResult p = calibration::replay(v, h, r, used);
  const calibration::FlightParams fp =
      calibration::flight_params(v, dynamic_cast<const hydro::LiftDragModel&>(*h).params());
  EXPECT_EQ(p.dives_replayed, 2);
  for (int k = 0; k < 4; ++k) {
    const std::size_t i = 400 * k + 399;  // the end of each leg
    const calibration::SampleFlight sf = calibration::steady_sample(
        fp, r.pitch_rad[i], r.buoyancy_drive_m3[i], r.density_kg_m3[i], r.pressure_pa[i]);
    EXPECT_NEAR(p.model.speed_m_s[i], sf.speed_m_s, 2e-4) << k;
    EXPECT_NEAR(p.model.depth_rate_m_s[i], sf.depth_rate_m_s, 1e-4) << k;
    EXPECT_NEAR(p.pitch_rad[i], r.pitch_rad[i], 0.01 * deg) << k;
    EXPECT_GT(sf.speed_m_s, 0.2);
  }
}

}  // namespace
}  // namespace glidekit::study
