// Buoyancy budget (analysis/buoyancy_budget.hpp): the neutral mass over a stratified band and
// its three parts, the control margin and the maximum worth carrying, each checked against
// what it is defined as, computed here independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "glidekit/analysis/buoyancy_budget.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/hydro/lift_drag_model.hpp"
#include "glidekit/ocean/viscosity.hpp"

namespace glidekit::analysis {
namespace {

constexpr double kRhoKgM3 = 1025.0;

// A Slocum-like vehicle (Leonard & Graver 2001's, as in test_steady_glide.cpp) with a hull
// that compresses and expands like a Seaglider's (glider-facts.md: 4.1e-6 /dbar, 7.05e-5 /degC).
vehicle::Vehicle test_vehicle() {
  vehicle::Vehicle v;
  v.name = "budget-test";
  v.fixed_mass_kg = 41.0;
  v.moving_mass.mass_kg = 9.0;
  v.moving_mass.x_min_m = -0.2;
  v.moving_mass.x_max_m = 0.2;
  v.moving_mass.z_m = 0.05;
  v.displaced_volume_m3 = 50.0 / kRhoKgM3;
  v.buoyancy_engine.range_m3 = 1e-3;
  v.hull_compressibility_per_dbar = 4.1e-6;
  v.thermal_expansion_per_c = 7.05e-5;
  v.reference_temperature_c = 20.0;
  return v;
}

std::shared_ptr<const hydro::HydroModel> test_hydro() {
  hydro::LiftDragParams p;
  p.K_L0 = 0, p.K_L = 132.5, p.K_D0 = 2.15, p.K_D = 25, p.K_M0 = 0, p.K_M = -100;
  p.K_Omega = Vector3(-50, -50, -50);
  p.added_mass_kg = Vector3(5, 60, 70);
  p.added_inertia_kg_m2 = Vector3(4, 12, 11);
  p.rho_ref_kg_m3 = kRhoKgM3;
  return std::make_shared<hydro::LiftDragModel>(p);
}

// A summer thermocline: 24 degC at the surface, 4 degC below 150 m, salinity nearly uniform.
ocean::Ocean summer_sea() {
  ocean::ProfileLevels l;
  l.source = "test thermocline";
  l.z = {0.0, 20.0, 50.0, 100.0, 150.0, 300.0};
  l.temperature_c = {24.0, 22.0, 12.0, 6.0, 4.0, 3.5};
  l.salinity_psu = {33.8, 33.9, 34.1, 34.1, 34.05, 34.05};
  return ocean::Ocean(ocean::Profile(l, ocean::ProfileOptions{}), ocean::LocalOrigin{37.5, 131.0});
}

BudgetResult budget(const vehicle::Vehicle& v, const BudgetRequest& q = {}) {
  const ocean::Ocean sea = summer_sea();
  return buoyancy_budget(v, test_hydro(), sea,
                         actuators::default_buoyancy_engine(v.buoyancy_engine.range_m3), q);
}

TEST(BuoyancyBudget, NeutralMassAndItsPartsAreWhatTheyAreDefinedAs) {
  const vehicle::Vehicle v = test_vehicle();
  const BudgetResult b = budget(v);
  ASSERT_GT(b.levels.size(), 100u);
  const BudgetLevel& L1 = b.levels.front();
  const double V0 = v.displaced_volume_m3;
  double max_thermal = 0;
  for (const BudgetLevel& L : b.levels) {
    // m_n = rho V0 exp(-kappa p + alpha_T (T - T_ref)) [Eriksen2001].
    const double V = V0 * std::exp(-4.1e-6 * L.pressure_dbar + 7.05e-5 * (L.temperature_c - 20.0));
    EXPECT_NEAR(L.neutral_mass_kg, L.density_kg_m3 * V, 1e-12) << L.depth_m;
    // The parts: seawater V0 (rho - rho1), compression -rho V0 kappa (p - p1), thermal
    // rho V0 alpha_T (T - T1); together the first-order change of m_n from the shallow end.
    EXPECT_NEAR(L.seawater_part_kg, V0 * (L.density_kg_m3 - L1.density_kg_m3), 1e-12);
    EXPECT_NEAR(L.compression_part_kg,
                -L.density_kg_m3 * V0 * 4.1e-6 * (L.pressure_dbar - L1.pressure_dbar), 1e-12);
    EXPECT_NEAR(L.thermal_part_kg,
                L.density_kg_m3 * V0 * 7.05e-5 * (L.temperature_c - L1.temperature_c), 1e-12);
    const double change = L.neutral_mass_kg - L1.neutral_mass_kg;
    const double parts = L.seawater_part_kg + L.compression_part_kg + L.thermal_part_kg;
    EXPECT_NEAR(parts, change, 2e-3 * std::abs(change) + 1e-4) << "depth " << L.depth_m;
    max_thermal = std::max(max_thermal, std::abs(L.thermal_part_kg));
  }
  // The hull shrinks in the cold deep water: it loses buoyancy (negative part), and by more
  // than 50 g over this 24 -> 4 degC thermocline (V0 alpha_T dT rho ~ 70 g).
  EXPECT_LT(b.thermal_part_kg, -0.05);
  EXPECT_NEAR(std::abs(b.thermal_part_kg), max_thermal, 1e-15);
  EXPECT_LT(b.compression_part_kg, 0.0);
  EXPECT_GT(b.seawater_part_kg, 0.0);  // the water is denser below
}

TEST(BuoyancyBudget, HalfRangesFollowFromTheNeutralMassAndTheMargin) {
  const vehicle::Vehicle v = test_vehicle();
  const BudgetRequest q;
  const BudgetResult b = budget(v, q);
  double mn_min = 1e9, mn_max = -1e9, dev = 0;
  for (const BudgetLevel& L : b.levels) {
    mn_min = std::min(mn_min, L.neutral_mass_kg);
    mn_max = std::max(mn_max, L.neutral_mass_kg);
    dev = std::max(dev, std::abs(L.neutral_mass_kg - b.levels.front().neutral_mass_kg));
  }
  EXPECT_NEAR(b.neutral_mass_range_kg, mn_max - mn_min, 1e-12);
  EXPECT_NEAR(b.min_half_range_kg, 0.5 * (mn_max - mn_min) + b.margin_kg, 1e-12);
  EXPECT_NEAR(b.min_half_range_surface_trim_kg, dev + b.margin_kg, 1e-12);

  // The margin is the net mass whose steady glide at the mission pitch makes the minimum
  // useful horizontal speed (at the surface's density).
  const ocean::Ocean sea = summer_sea();
  const auto w0 = sea.water_at(0.0);
  const SteadyGlide glide(
      v, test_hydro(), w0.density_kg_m3,
      ocean::kinematic_viscosity(w0.salinity_psu, w0.temperature_c, w0.density_kg_m3));
  ASSERT_GT(b.margin_kg, 0.0);
  const GlideSolution at = glide.from_net_mass_and_pitch(b.margin_kg, -q.pitch_rad);
  ASSERT_TRUE(at.feasible) << at.reason;
  EXPECT_NEAR(at.horizontal_speed_m_s, q.min_horizontal_speed_m_s, 1e-6);

  // The maximum worth carrying: its best glide beats the current by the margin, just.
  ASSERT_TRUE(b.max_found);
  const double h = b.max_worth_half_range_kg;
  const GlideSolution best = glide.max_horizontal_speed(h - 0.5 * b.neutral_mass_range_kg);
  ASSERT_TRUE(best.feasible) << best.reason;
  EXPECT_NEAR(best.horizontal_speed_m_s, b.target_speed_m_s, 1e-4);
  EXPECT_NEAR(b.target_speed_m_s, q.current_speed_m_s + q.speed_margin_m_s, 1e-15);
}

TEST(BuoyancyBudget, ARigidHullNeedsOnlyTheSeawaterPart) {
  vehicle::Vehicle v = test_vehicle();
  v.hull_compressibility_per_dbar = 0;
  v.thermal_expansion_per_c = 0;
  const BudgetResult b = budget(v);
  EXPECT_EQ(b.compression_part_kg, 0.0);
  EXPECT_EQ(b.thermal_part_kg, 0.0);
  const double V0 = v.displaced_volume_m3;
  EXPECT_NEAR(b.neutral_mass_range_kg, V0 * b.density_range_kg_m3, 1e-12);
  // The Seaglider-like hull, which shrinks with depth and cold, narrows the range it needs.
  EXPECT_LT(budget(test_vehicle()).neutral_mass_range_kg, b.neutral_mass_range_kg);
}

TEST(BuoyancyBudget, AnEmptyBandIsARunError) {
  BudgetRequest q;
  q.deep_depth_m = 5;  // above the 10 m shallow end
  EXPECT_THROW(budget(test_vehicle(), q), RunError);
}

}  // namespace
}  // namespace glidekit::analysis
