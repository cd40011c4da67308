// The flight models and the fit (calibration/): the steady glide balances its forces, the
// dynamic model settles on the steady glide, and the fit recovers the parameters of a record
// the model itself generated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "glidekit/calibration/calibration.hpp"
#include "glidekit/core/error.hpp"

namespace glidekit::calibration {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SteadySample, BalancesLiftDragAndNetBuoyancy) {
  const FlightParams p;  // Merckelbach's defaults
  for (double pitch : {-0.45, -0.3, 0.3, 0.45}) {
    const double rho = 1004.0, pressure = 2e5;
    const double bd = pitch < 0 ? -150e-6 : 150e-6;
    const SampleFlight f = steady_sample(p, pitch, bd, rho, pressure);
    ASSERT_GT(f.speed_m_s, 0.1);
    // Glide angle from the depth rate; attack angle = glide - |pitch|.
    const double gamma = std::asin(std::abs(f.depth_rate_m_s) / f.speed_m_s);
    const double a = gamma - std::abs(pitch);
    ASSERT_GT(a, 0.0);
    const double q = 0.5 * rho * p.area_m2 * f.speed_m_s * f.speed_m_s;
    const double L = q * p.lift_slope * a, D = q * (p.Cd0 + p.Cd1 * a * a);
    const double Fn =
        kGravity * (rho * (p.volume_m3 * (1 - p.eps_per_pa * pressure) + bd) - p.mass_kg);
    // Along the path D = |F_n| sin(gamma), across it L = |F_n| cos(gamma).
    EXPECT_NEAR(D, std::abs(Fn) * std::sin(gamma), 1e-9 * std::abs(Fn));
    EXPECT_NEAR(L, std::abs(Fn) * std::cos(gamma), 1e-9 * std::abs(Fn));
    EXPECT_EQ(f.depth_rate_m_s > 0, pitch < 0);  // positive down while diving
  }
  // Pump and pitch of opposite signs: no steady glide.
  EXPECT_EQ(steady_sample(p, -0.4, 150e-6, 1010, 0).speed_m_s, 0.0);
}

TEST(SteadySample, SlocumDivesAtPlausibleSpeeds) {
  const FlightParams p;
  const double rho = 1005.0;
  const SampleFlight f = steady_sample(p, -0.38, -200e-6, rho, 2e5);
  const double horizontal =
      std::sqrt(f.speed_m_s * f.speed_m_s - f.depth_rate_m_s * f.depth_rate_m_s);
  EXPECT_GT(horizontal, 0.2);
  EXPECT_LT(horizontal, 0.45);
}

// A yo-yo record from the model itself: pitch +/-0.38 rad and pump +/-200 cc, turning at 40 m
// and 5 m (a schedule made with the steady model), then the depth integrated from the tested
// model's depth rate (a fixed point over the pressure).
FlightRecord synthetic(Model m, const FlightParams& truth, double noise_m) {
  FlightRecord r;
  r.source = "synthetic";
  const int n = 3000;
  const double rho = 1005.0;
  std::vector<double> z(n, 5.0);
  bool dive = true;
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      const SampleFlight f = steady_sample(truth, r.pitch_rad.back(), r.buoyancy_drive_m3.back(),
                                           rho, rho * kGravity * z[i - 1]);
      z[i] = z[i - 1] + f.depth_rate_m_s;
      if (dive && z[i] > 40.0) dive = false;
      if (!dive && z[i] < 5.0) dive = true;
    }
    r.time_s.push_back(i * 1.0);
    r.pitch_rad.push_back(dive ? -0.38 : 0.38);
    r.buoyancy_drive_m3.push_back(dive ? -200e-6 : 200e-6);
    r.density_kg_m3.push_back(rho);
    r.pressure_pa.push_back(0.0);
    r.speed_m_s.push_back(0.0);
    r.has_speed.push_back(0);
    r.line.push_back(i + 2);
  }
  for (int iter = 0; iter < 4; ++iter) {
    for (int i = 0; i < n; ++i) r.pressure_pa[i] = rho * kGravity * z[i];
    const ModelSeries s = simulate(m, truth, r);
    // Central differences of z reproduce the trapezoid average of the rate.
    for (int i = 1; i < n; ++i)
      z[i] = z[i - 1] + 0.5 * (s.depth_rate_m_s[i - 1] + s.depth_rate_m_s[i]);
  }
  std::uint32_t seed = 12345;
  for (int i = 0; i < n; ++i) {
    seed = seed * 1664525u + 1013904223u;
    const double u = (seed >> 8) / 16777216.0 - 0.5;  // uniform in [-0.5, 0.5)
    r.pressure_pa[i] = rho * kGravity * (z[i] + noise_m * u);
  }
  return r;
}

void expect_recovers(Model m) {
  FlightParams truth;
  truth.Cd0 = 0.16;
  truth.volume_m3 = 70.0 / 1005.0 + 10e-6;
  truth.eps_per_pa = 8e-10;
  const FlightRecord r = synthetic(m, truth, 0.01);
  FlightParams start = truth;
  start.Cd0 = 0.10;
  start.volume_m3 = truth.volume_m3 - 150e-6;
  start.eps_per_pa = 2e-10;
  FitOptions o;
  o.model = m;
  o.mask.min_depth_m = 10.0;
  o.mask.max_depth_m = 35.0;
  const FitResult f = fit(r, start, 1025.0, o);
  ASSERT_EQ(f.parameters.size(), 3u);
  EXPECT_NEAR(f.params.Cd0, truth.Cd0, 0.002);
  EXPECT_NEAR(f.params.volume_m3, truth.volume_m3, 2e-6);
  EXPECT_NEAR(f.params.eps_per_pa, truth.eps_per_pa, 1e-10);
  EXPECT_LT(f.depth_rate_rms_smoothed_m_s, 0.002);
  EXPECT_GE(f.dives.size(), 4u);
  // K_D0 = 1/2 rho_ref S C_d0 in the reported parameters.
  EXPECT_EQ(f.parameters[1].key, "hydro.K_D0");
  EXPECT_NEAR(f.parameters[1].value, 0.5 * 1025.0 * 0.1 * f.params.Cd0, 1e-12);
  for (const auto& p : f.parameters) {
    EXPECT_GT(p.standard_error, 0.0) << p.key;
    EXPECT_TRUE(std::isfinite(p.standard_error));
  }
}

TEST(Fit, SteadyRecoversTheParametersOfItsOwnRecord) {
  expect_recovers(Model::steady);
}
TEST(Fit, DynamicRecoversTheParametersOfItsOwnRecord) {
  expect_recovers(Model::dynamic);
}

TEST(Fit, StandardErrorsGrowWithTheNoise) {
  FlightParams truth;
  FitOptions o;
  o.mask.min_depth_m = 10.0;
  o.mask.max_depth_m = 35.0;
  const FitResult quiet = fit(synthetic(Model::steady, truth, 0.02), truth, 1025.0, o);
  const FitResult noisy = fit(synthetic(Model::steady, truth, 0.08), truth, 1025.0, o);
  for (std::size_t k = 0; k < quiet.parameters.size(); ++k) {
    const double ratio = noisy.parameters[k].standard_error / quiet.parameters[k].standard_error;
    EXPECT_GT(ratio, 3.0) << quiet.parameters[k].key;
    EXPECT_LT(ratio, 5.0) << quiet.parameters[k].key;
    // and the fit lands within a few standard errors of the truth
    EXPECT_NEAR(noisy.parameters[k].value, noisy.parameters[k].initial,
                5.0 * noisy.parameters[k].standard_error)
        << noisy.parameters[k].key;
  }
}

TEST(Dynamic, SettlesOnTheSteadyGlide) {
  FlightParams p;
  for (double pitch : {-0.4, 0.4}) {
    FlightRecord r;
    for (int i = 0; i < 2000; ++i) {
      r.time_s.push_back(i == 0 ? 0.0 : i - 0.9);  // a first step of 0.1 s
      r.pitch_rad.push_back(pitch);
      r.buoyancy_drive_m3.push_back(pitch < 0 ? -180e-6 : 180e-6);
      r.density_kg_m3.push_back(1004.0);
      r.pressure_pa.push_back(1.5e5);
    }
    // Start from rest: overwrite the first sample with a stalled glider (no steady glide).
    r.buoyancy_drive_m3[0] = pitch < 0 ? 180e-6 : -180e-6;
    const ModelSeries s = simulate(Model::dynamic, p, r);
    const SampleFlight f = steady_sample(p, pitch, r.buoyancy_drive_m3[5], 1004.0, 1.5e5);
    EXPECT_NEAR(s.depth_rate_m_s.back(), f.depth_rate_m_s, 1e-6);
    EXPECT_NEAR(s.speed_m_s.back(), f.speed_m_s, 1e-6);
    // From rest (the stalled first sample: u = w = 0) the glider first accelerates with the
    // added masses alone: depth rate after t = 0.1 s ~ -F_n t (sin^2 / m_1 + cos^2 / m_3),
    // m_1 = 1.20 m_g, m_3 = 1.92 m_g (lift and drag are still negligible).
    const double Fn =
        kGravity *
        (1004.0 * (p.volume_m3 * (1 - p.eps_per_pa * 1.5e5) + r.buoyancy_drive_m3[0]) - p.mass_kg);
    const double st = std::sin(pitch), ct = std::cos(pitch);
    const double expected =
        -Fn * 0.1 * (st * st / (1.2 * p.mass_kg) + ct * ct / (1.92 * p.mass_kg));
    EXPECT_NEAR(s.depth_rate_m_s[1], expected, 0.01 * std::abs(expected));
  }
}

TEST(Mask, BandPitchAndInflections) {
  FlightRecord r;
  const double rho = 1000.0;
  auto add = [&](double z, double pitch, double bd) {
    r.time_s.push_back(static_cast<double>(r.time_s.size()));
    r.pressure_pa.push_back(rho * kGravity * z);
    r.pitch_rad.push_back(pitch);
    r.buoyancy_drive_m3.push_back(bd);
    r.density_kg_m3.push_back(rho);
  };
  add(5, -0.4, -1e-4);    // too shallow
  add(20, -0.4, -1e-4);   // used
  add(20, -0.05, -1e-4);  // too flat
  add(20, 0.4, -1e-4);    // inflection: pumped heavy, still nose up
  add(50, 0.4, 1e-4);     // too deep
  add(30, 0.4, 1e-4);     // used; a new dive starts below
  add(30, -0.4, -1e-4);   // used
  MaskOptions o;
  o.max_depth_m = 40;
  const std::vector<char> m = mask(r, o);
  EXPECT_EQ(std::vector<char>(m.begin(), m.end()), (std::vector<char>{0, 1, 0, 0, 0, 1, 1}));
  EXPECT_EQ(dive_index(r), (std::vector<int>{0, 0, 0, 0, 0, 0, 1}));
}

TEST(Series, RunningMeanAndDepthRate) {
  EXPECT_EQ(running_mean({1, 2, 3, 4, 5}, 3), (std::vector<double>{1.5, 2, 3, 4, 4.5}));
  FlightRecord r;
  for (int i = 0; i < 5; ++i) {
    r.time_s.push_back(2.0 * i);
    r.density_kg_m3.push_back(1000.0);
    r.pressure_pa.push_back(1000.0 * kGravity * 0.1 * 2.0 * i);  // 0.1 m/s down
  }
  for (double w : measured_depth_rate(r)) EXPECT_NEAR(w, 0.1, 1e-12);
}

TEST(Fit, KeysAndDegenerateSets) {
  EXPECT_EQ(fit_key_index("Cd0"), fit_key_index("hydro.K_D0"));
  EXPECT_EQ(fit_keys()[fit_key_index("Vg")].key, "hull.displaced_volume_m3");
  EXPECT_THROW(fit_key_index("hydro.K_M"), InputError);
  const FlightRecord r = synthetic(Model::steady, FlightParams{}, 0.0);
  FitOptions o;
  o.keys = {fit_key_index("Vg"), fit_key_index("mg")};
  EXPECT_THROW(fit(r, FlightParams{}, 1025, o), InputError);
  o.keys = {};
  o.mask.min_depth_m = 1e6;  // nothing left
  EXPECT_THROW(fit(r, FlightParams{}, 1025, o), InputError);
  o.mask.min_depth_m = 3.0;
  o.max_iterations = 1;
  FlightParams far;
  far.Cd0 = 0.05;
  EXPECT_THROW(fit(r, far, 1025, o), RunError);
}

}  // namespace
}  // namespace glidekit::calibration
