// A battery made of cells (vehicle.battery.packs) and the trim (analysis/trim.hpp) on the
// shipped east-sea-60kg: its masses and CG unchanged by the migration to cells, cells that
// weigh, and a trimmed vehicle neutral and level, checked by what neutral and level mean
// (net mass m - rho V, the gravity-buoyancy moment at zero pitch) computed here from the
// vehicle module's own functions.
#include <gtest/gtest.h>

#include <cmath>

#include "glidekit/analysis/trim.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/study/optimize.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit {
namespace {

io::SimRun east_sea(const std::vector<std::string>& sets = {}) {
  return io::read_sim_run(io::load_run(std::nullopt, sets));
}

analysis::TrimRequest band_of(const sim::Model& m) {
  analysis::TrimRequest q;
  q.shallow_depth_m = m.control.yoyo.climb_depth_m;
  q.deep_depth_m = m.control.yoyo.dive_depth_m;
  q.pitch_rad = m.control.yoyo.pitch_rad;
  return q;
}

TEST(BatteryCells, EastSeaMigrationKeepsMassCgAndEnergy) {
  const io::SimRun r = east_sea();
  const vehicle::Vehicle& v = *r.model.vehicle;
  ASSERT_TRUE(v.battery.has_value());
  EXPECT_EQ(v.battery->cells, 400);
  EXPECT_EQ(v.battery->moving_cells, 200);
  EXPECT_DOUBLE_EQ(v.battery->mass_kg(), 20.0);  // the seed's "up to 20 kg of battery"
  EXPECT_DOUBLE_EQ(v.moving_mass.mass_kg, 10.0);
  EXPECT_NEAR(v.mass_kg(), 60.0, 1e-12);
  // 400 x 3.7 V x 3.2 Ah = 4736 Wh (the seed's 17 MJ).
  EXPECT_NEAR(r.model.actuators.battery.capacity_j, 4736.0 * 3600.0, 1e-6);
  // The CG with the moving pack at mid-travel, as before the migration (`glidekit hydro
  // --json` of the previous east-sea-60kg.yaml: x -0.32728 mm, z 10.25 mm).
  const double mid = 0.5 * (v.moving_mass.x_min_m + v.moving_mass.x_max_m);
  const Vector3 cg =
      vehicle::center_of_gravity(v, vehicle::moving_mass_position(v.moving_mass, mid, 0.0));
  EXPECT_NEAR(cg.x(), -0.0003272820475540154, 1e-12);
  EXPECT_NEAR(cg.z(), 0.010250000000000002, 1e-12);
}

TEST(BatteryCells, CellsWeighAndMoveTheCg) {
  const io::SimRun a = east_sea();
  const io::SimRun b = east_sea({"vehicle.battery.cells=440"});
  const vehicle::Vehicle &va = *a.model.vehicle, &vb = *b.model.vehicle;
  // 40 more cells in the fixed pack (the one without `cells`): 2 kg at its station, and the
  // energy of 40 more cells.
  EXPECT_NEAR(vb.mass_kg() - va.mass_kg(), 40 * 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(vb.moving_mass.mass_kg, va.moving_mass.mass_kg);
  EXPECT_NEAR(b.model.actuators.battery.capacity_j - a.model.actuators.battery.capacity_j,
              40 * 3.7 * 3.2 * 3600.0, 1e-6);
  const double x_pack = vb.x_of_station(0.50);
  EXPECT_NEAR(vb.fixed_mass_kg * vb.r_g_fixed_m.x() - va.fixed_mass_kg * va.r_g_fixed_m.x(),
              2.0 * x_pack, 1e-12);
}

TEST(BatteryCells, MovingPackIsTheMovingMass) {
  const io::SimRun b = east_sea({"vehicle.battery.packs[1].cells=180"});
  EXPECT_NEAR(b.model.vehicle->moving_mass.mass_kg, 9.0, 1e-12);
  EXPECT_NEAR(b.model.vehicle->mass_kg(), 60.0, 1e-12);  // the fixed pack takes the 20 cells
}

TEST(Trim, NeutralAndLevelAtTheLaunchDensity) {
  const io::SimRun r = east_sea();
  const sim::Model& m = r.model;
  analysis::TrimRequest q = band_of(m);
  q.point = analysis::TrimPoint::launch;
  q.launch_density_kg_m3 = 1024.2;
  const analysis::TrimResult t = analysis::trim(*m.vehicle, m.hydro, *m.ocean, q);
  ASSERT_TRUE(t.feasible) << t.reason;
  const vehicle::Vehicle tv = analysis::trimmed_vehicle(*m.vehicle, t);
  // Neutral: net mass m - rho V(surface) = 0.
  const double T0 = m.ocean->water_at(0.0).temperature_c;
  EXPECT_NEAR(tv.mass_kg() - 1024.2 * vehicle::hull_volume_m3(tv, 0.0, T0), 0.0, 1e-9);
  // Level: with the moving mass at mid-travel, zero pitch moment from gravity and buoyancy
  // (-m g x_g + rho g V x_B = 0, steady_glide.hpp's M_gb at theta = 0).
  const vehicle::MovingMass& mm = tv.moving_mass;
  const Vector3 cg = vehicle::center_of_gravity(
      tv, vehicle::moving_mass_position(mm, 0.5 * (mm.x_min_m + mm.x_max_m), 0.0));
  const double M = -tv.mass_kg() * cg.x() + tv.mass_kg() * tv.r_b_m.x();
  EXPECT_NEAR(M, 0.0, 1e-9);
  EXPECT_GT(cg.z(), tv.r_b_m.z());  // below the CB
  EXPECT_GT(t.ballast_mass_kg, 0.0);
}

TEST(Trim, TheShippedBallastIsTheSurfaceTrim) {
  // east-sea-60kg's 2.5 kg at station 0.869 m was placed for neutral at 1023 kg/m3 (with V
  // at the surface temperature) and level at mid-travel: the trim finds nearly that.
  const io::SimRun r = east_sea();
  const sim::Model& m = r.model;
  analysis::TrimRequest q = band_of(m);
  q.point = analysis::TrimPoint::launch;
  const double T0 = m.ocean->water_at(0.0).temperature_c;
  q.launch_density_kg_m3 = 60.0 / vehicle::hull_volume_m3(*m.vehicle, 0.0, T0);
  const analysis::TrimResult t = analysis::trim(*m.vehicle, m.hydro, *m.ocean, q);
  ASSERT_TRUE(t.feasible) << t.reason;
  EXPECT_NEAR(t.ballast_mass_kg, 2.5, 1e-9);
  // The file's 0.869 m leaves the CG 0.327 mm aft of the CB (docs/vehicles.md: CG - CB =
  // (-0.3, 0, 10.3) mm): level needs the 2.5 kg moved forward by 60 kg x 0.327 mm / 2.5 kg.
  EXPECT_NEAR(t.ballast_station_m, 0.869 - 60.0 * 0.0003272820475540154 / 2.5, 1e-6);
}

TEST(Trim, TheBallastSetsReadBackAsTheTrimmedVehicle) {
  // The optimiser writes the trim into the run (vehicle.ballast); reading it back must give
  // the vehicle analysis::trimmed_vehicle built (station <-> body x, the same totals).
  const io::SimRun r = east_sea();
  const sim::Model& m = r.model;
  const analysis::TrimResult t = analysis::trim(*m.vehicle, m.hydro, *m.ocean, band_of(m));
  ASSERT_TRUE(t.feasible) << t.reason;
  const vehicle::Vehicle tv = analysis::trimmed_vehicle(*m.vehicle, t);
  study::OptimizeSpec none;
  const io::SimRun back = east_sea(study::candidate_sets(none, {}, t));
  EXPECT_NEAR(back.model.vehicle->mass_kg(), tv.mass_kg(), 1e-9);
  EXPECT_NEAR(back.model.vehicle->r_g_fixed_m.x(), tv.r_g_fixed_m.x(), 1e-9);
  EXPECT_NEAR(back.model.vehicle->r_g_fixed_m.z(), tv.r_g_fixed_m.z(), 1e-9);
  // Mid-band trim: the mass is the middle of the band's neutral masses.
  EXPECT_NEAR(t.mass_kg, t.neutral_mass_kg, 1e-9);
  EXPECT_TRUE(t.engine_covers_band);  // +/-600 cc covers the summer East Sea's 10-200 m
  EXPECT_GT(t.required_half_range_kg, 0.5 * t.neutral_mass_span_kg);
}

TEST(Trim, TooHeavyCannotBeTrimmed) {
  // 6 kg more hull (near the CB, so the moving mass can still level it): heavier than the
  // water it displaces before any ballast.
  const io::SimRun r = east_sea({"vehicle.components[0].mass_kg=25"});
  const sim::Model& m = r.model;
  const analysis::TrimResult t = analysis::trim(*m.vehicle, m.hydro, *m.ocean, band_of(m));
  EXPECT_FALSE(t.feasible);
  EXPECT_NE(t.reason.find("heavier than neutral"), std::string::npos) << t.reason;
}

TEST(Trim, AnEngineTooSmallForTheBandIsReported) {
  const io::SimRun r = east_sea({"vehicle.buoyancy_engine.range_m3=0.00005"});
  const sim::Model& m = r.model;
  const analysis::TrimResult t = analysis::trim(*m.vehicle, m.hydro, *m.ocean, band_of(m));
  ASSERT_TRUE(t.feasible) << t.reason;
  EXPECT_FALSE(t.engine_covers_band);
  EXPECT_LT(t.available_half_range_kg, t.required_half_range_kg);
}

}  // namespace
}  // namespace glidekit
