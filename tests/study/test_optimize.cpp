// glidekit optimize (study/optimize.hpp) on east-sea-60kg over a short band (10-60 m), with
// small budgets: the optimum against an independent steady-glide optimum, the constraints it
// reports, determinism across thread counts, an infeasible problem named, the Pareto front's
// dominance, and the 6-DOF verification.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/study/optimize.hpp"
#include "glidekit/vehicle/hull_volume.hpp"
#include "support/optimize_run.hpp"

namespace glidekit::study {
namespace {

[[maybe_unused]] const char* kRun = testing::kOptimizeShortBandRun;

OptimizeSpec spec_from(const std::string& yaml) {
  const io::RunTree t = io::load_run_text(yaml, "optimize-test.yaml");
  cfg::Reader r = t.section("optimize");
  return read_optimize_section(r);
}

[[maybe_unused]] io::RunTree base() {
  return io::load_run_text(kRun, "base.yaml");
}

[[maybe_unused]] const char* kPitchOnly = R"(
optimize:
  variables: [{key: mission.yoyo.pitch_deg, min: 15, max: 55}]
  objective: {maximize: horizontal_speed_m_s}
  search: {seed: 3, samples: 5, local_starts: 1, local_evaluations: 14, xtol_rel: 1.0e-4}
  verify: {enabled: false}
)";

// The searches evaluate tens of candidates (~0.15 s of CPU each in release): skipped under
// the sanitizers, where CI's time is short (the section checks below still run).
#if !defined(__SANITIZE_ADDRESS__)
TEST(Optimize, PitchOfTheFastestGlideMatchesTheSteadySolver) {
  const OptimizeSpec spec = spec_from(kPitchOnly);
  const OptimizeResult r = optimize(base(), spec, {2, false});
  ASSERT_TRUE(r.feasible) << r.infeasible_reason;
  // Independently: the glide angle that maximises V cos(xi) for the dive's net mass, in the
  // water of the band's middle (analysis::SteadyGlide::max_horizontal_speed), and its pitch.
  const io::SimRun run = io::read_sim_run(base());
  const sim::Model& m = run.model;
  const vehicle::Vehicle v = analysis::trimmed_vehicle(*m.vehicle, r.best.trim);
  const auto w = m.ocean->water_at(35.0);
  const double rho = w.density_kg_m3;
  const analysis::SteadyGlide g(v, m.hydro, rho,
                                ocean::kinematic_viscosity(w.salinity_psu, w.temperature_c, rho));
  const double mn = rho * vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
  const auto best =
      g.max_horizontal_speed(v.mass_kg() - mn + rho * m.control.yoyo.engine_volume_m3);
  ASSERT_TRUE(best.feasible) << best.reason;
  // Dive and climb are nearly symmetric (net masses +-rho E about a mid-band trim): the cycle's
  // fastest pitch is the dive's within a degree.
  EXPECT_NEAR(r.best.x[0], -best.pitch_rad * kRadToDeg, 1.0);
  // A real glider's speed (0.2-0.6 m/s; the seed's 1.195 kn = 0.61 m/s at +/-600 cc).
  const double U = r.best.metrics["horizontal_speed_m_s"].get<double>();
  EXPECT_GT(U, 0.3);
  EXPECT_LT(U, 0.8);
  // No sample beats the optimum.
  for (const auto& e : r.history)
    if (e.feasible) {
      EXPECT_LE(e.objective, r.best.objective + 1e-12);
    }
}

TEST(Optimize, DeterministicAndIndependentOfJobs) {
  const OptimizeSpec spec = spec_from(R"(
optimize:
  variables:
    - {key: mission.yoyo.pitch_deg, min: 15, max: 50}
    - {key: vehicle.buoyancy_engine.range_m3, min: 0.0003, max: 0.0009}
  objective: {maximize: range_km}
  current_speed_kn: 0.3
  constraints: {min_speed_made_good_kn: 0.5}
  search: {seed: 7, samples: 4, local_starts: 2, local_evaluations: 5}
  verify: {enabled: false}
)");
  const OptimizeResult a = optimize(base(), spec, {1, false});
  const OptimizeResult b = optimize(base(), spec, {2, false});
  EXPECT_EQ(history_csv(spec, a), history_csv(spec, b));
  ASSERT_TRUE(a.feasible) << a.infeasible_reason;
  // The reported constraints hold at the optimum, and are what they say.
  for (const auto& [n, g] : a.best.g) EXPECT_LE(g, 0.0) << n;
  EXPECT_GE(a.best.metrics["speed_made_good_kn"].get<double>(), 0.5 - 1e-9);
}

TEST(Optimize, AnInfeasibleProblemNamesTheConstraint) {
  const OptimizeSpec spec = spec_from(R"(
optimize:
  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 45}]
  objective: {maximize: endurance_days}
  constraints: {max_mass_kg: 40}
  search: {samples: 3, local_starts: 1, local_evaluations: 4}
)");
  const OptimizeResult r = optimize(base(), spec, {2, false});
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.infeasible_reason.find("max_mass"), std::string::npos) << r.infeasible_reason;
  EXPECT_EQ(r.infeasible_reason.find("engine_reverses"), std::string::npos) << r.infeasible_reason;
  EXPECT_FALSE(r.verified.ran);
}

#endif

TEST(Optimize, BadSectionsNameTheKey) {
  const auto message = [](const std::string& yaml) {
    try {
      spec_from(yaml);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string swapped = message(R"(
optimize:
  variables: [{key: mission.yoyo.pitch_deg, min: 40, max: 20}]
  objective: {maximize: range_km}
)");
  EXPECT_NE(swapped.find("optimize-test.yaml:3"), std::string::npos) << swapped;
  EXPECT_NE(swapped.find("optimize.variables[0].max"), std::string::npos) << swapped;
  const std::string objective = message(R"(
optimize:
  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 40}]
  objective: {maximize: speed}
)");
  EXPECT_NE(objective.find("optimize.objective.maximize"), std::string::npos) << objective;
  const std::string sense = message(R"(
optimize:
  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 40}]
  objective: {maximize: energy_per_km_j}
)");
  EXPECT_NE(sense.find("minimized"), std::string::npos) << sense;
  const std::string section = message(R"(
optimize:
  variables: [{key: yoyo.pitch_deg, min: 20, max: 40}]
  objective: {maximize: range_km}
)");
  EXPECT_NE(section.find("optimize.variables[0].key"), std::string::npos) << section;
}

// The moving mass must turn the glider at each inflection against the engine's old volume,
// which sits in the nose: the seed's 35 deg, +/-600 cc does with half its authority to spare,
// the old optimum's +/-1583 cc (whose 6-DOF verification left the envelope 20 s after the deep
// inflection) does not. Checked against the moment balance worked by hand: the trimmed glider is
// level at mid-travel, so at zero pitch g = -1 + rho g E x_e / (m_mm g travel / 2) at both.
TEST(Optimize, MovingMassTurnsTheSeedsStrokeButNotTheOldOptimums) {
  const OptimizeSpec spec = spec_from(R"(
optimize:
  variables:
    - {key: mission.yoyo.pitch_deg, min: 15, max: 55}
    - {key: vehicle.buoyancy_engine.range_m3, min: 0.0002, max: 0.0024}
  objective: {maximize: range_km}
)");
  const io::SimRun run = io::read_sim_run(base());
  const sim::Model& m = run.model;
  const vehicle::Vehicle& v = *m.vehicle;
  const double x_e = v.buoyancy_engine.r_m.x();
  ASSERT_GT(x_e, 0.5);  // the engine in the nose, ~0.6 m ahead of the CB
  const double authority = v.moving_mass.mass_kg * kGravity * 0.5 * (0.15);
  const auto expected = [&](double E, double z) {
    return -1.0 + m.ocean->water_at(z).density_kg_m3 * kGravity * E * x_e / authority;
  };
  const Evaluation seed = evaluate_candidate(base(), spec, {35.0, 0.0006});
  ASSERT_TRUE(seed.evaluated) << seed.reason;
  const double seed_deep = seed.metrics["moving_mass_turns_deep_g"].get<double>();
  const double seed_shallow = seed.metrics["moving_mass_turns_shallow_g"].get<double>();
  EXPECT_NEAR(seed_deep, expected(0.0006, 60.0), 0.01);
  EXPECT_NEAR(seed_shallow, expected(0.0006, 10.0), 0.01);
  EXPECT_LT(seed_deep, -0.4);
  EXPECT_LT(seed_shallow, -0.4);
  for (const auto& [n, g] : seed.g)
    if (n == "moving_mass_trims") {
      EXPECT_LT(g, 0.0);
    }
  const Evaluation old = evaluate_candidate(base(), spec, {27.6757, 0.00158319});
  ASSERT_TRUE(old.evaluated) << old.reason;
  const double old_deep = old.metrics["moving_mass_turns_deep_g"].get<double>();
  const double old_shallow = old.metrics["moving_mass_turns_shallow_g"].get<double>();
  EXPECT_NEAR(old_deep, expected(0.00158319, 60.0), 0.01);
  EXPECT_NEAR(old_shallow, expected(0.00158319, 10.0), 0.01);
  EXPECT_GT(old_deep, 0.2);
  EXPECT_GT(old_shallow, 0.2);
  EXPECT_FALSE(old.feasible);
  bool named = false;
  for (const auto& [n, g] : old.g)
    if (n == "moving_mass_trims") {
      named = true;
      EXPECT_GT(g, 0.2);
    }
  EXPECT_TRUE(named);
}

#if !defined(__SANITIZE_ADDRESS__)
TEST(Optimize, ParetoFrontIsTheNonDominatedSet) {
  const OptimizeSpec spec = spec_from(R"(
optimize:
  variables:
    - {key: mission.yoyo.pitch_deg, min: 15, max: 50}
    - {key: vehicle.buoyancy_engine.range_m3, min: 0.0002, max: 0.0010}
  objective: {maximize: endurance_days}
  search: {samples: 2, local_starts: 0}
  verify: {enabled: false}
  pareto:
    samples: 16
    fronts: [{name: e-u, x: horizontal_speed_m_s, y: endurance_days}]
)");
  const OptimizeResult r = optimize(base(), spec, {2, false});
  ASSERT_EQ(r.fronts.size(), 1u);
  std::istringstream in(r.fronts[0].csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("mission.yoyo.pitch_deg,vehicle.buoyancy_engine.range_m3,"
                       "horizontal_speed_m_s,endurance_days,on_front",
                       0),
            0u)
      << line;
  struct P {
    double x, y;
    bool front;
  };
  std::vector<P> pts;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    pts.push_back({std::stod(c[2]), std::stod(c[3]), c[4] == "1"});
  }
  ASSERT_GE(pts.size(), 8u);
  std::size_t on = 0;
  for (const auto& p : pts) {
    bool dominated = false;
    for (const auto& q : pts)
      dominated = dominated || (q.x >= p.x && q.y >= p.y && (q.x > p.x || q.y > p.y));
    EXPECT_EQ(p.front, !dominated) << p.x << " " << p.y;
    on += p.front;
  }
  // Faster costs endurance: more than one point on the front.
  EXPECT_GE(on, 2u);
}

TEST(Optimize, TheSixDofVerifiesTheSteadyOptimum) {
  OptimizeSpec spec = spec_from(kPitchOnly);
  spec.verify = true;
  spec.samples = 2;
  spec.local_starts = 0;
  const OptimizeResult r = optimize(base(), spec, {2, false});
  ASSERT_TRUE(r.feasible);
  ASSERT_TRUE(r.verified.ran);
  ASSERT_TRUE(r.verified.ok) << r.verified.reason;
  // The trimmed design flies in the 6-DOF near its steady prediction; in this short 10-60 m
  // band the inflections take a large share of the cycle (measured: 24 % slower), so the
  // bound is loose; a mistrimmed or wrongly set design fails it or does not fly at all.
  EXPECT_LT(std::abs(r.verified.relative_difference["horizontal_speed_m_s"].get<double>()), 0.35);
  EXPECT_NEAR(r.verified.metrics["mass_kg"].get<double>(), r.best.trim.mass_kg, 1e-9);
}
#endif

}  // namespace
}  // namespace glidekit::study
