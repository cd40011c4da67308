// Small hand-built models for the dynamics and simulation tests (no config files).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/hydro/hydro_model.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::testing {

/// A glider-sized rigid body: 50 kg fixed + 10 kg moving mass, CG below CB by 5 mm.
inline vehicle::Vehicle test_vehicle(double rho = 1025.0) {
  vehicle::Vehicle v;
  v.name = "test";
  v.fixed_mass_kg = 50.0;
  v.r_g_fixed_m = Vector3(0.0, 0.0, 0.006);
  v.inertia_fixed_kg_m2 = Eigen::Vector3d(0.35, 9.5, 9.6).asDiagonal();
  v.inertia_fixed_kg_m2(0, 2) = v.inertia_fixed_kg_m2(2, 0) = 0.04;
  v.moving_mass.mass_kg = 10.0;
  v.moving_mass.x_min_m = -0.075;
  v.moving_mass.x_max_m = 0.075;
  v.moving_mass.z_m = 0.0;
  v.displaced_volume_m3 = v.mass_kg() / rho;  // neutral at the surface with the engine at 0
  v.buoyancy_engine.range_m3 = 600e-6;
  v.buoyancy_engine.r_m = Vector3(0.6, 0.0, 0.0);
  return v;
}

/// Added mass only (no forces): an ideal-fluid body. M_A with cross-coupling so the test
/// exercises every block of C_A.
class AddedMassOnly : public hydro::HydroModel {
 public:
  std::string_view name() const override { return "added-mass-only"; }
  Matrix6 added_mass(double rho) const override {
    Matrix6 M = Matrix6::Zero();
    M.diagonal() << 1.5, 40.0, 42.0, 0.05, 6.0, 6.5;
    M(1, 5) = M(5, 1) = 2.0;
    M(2, 4) = M(4, 2) = -2.2;
    return (rho / 1025.0) * M;
  }
  Vector6 forces(const Vector6&, double, double, const hydro::Surfaces&) const noexcept override {
    return Vector6::Zero();
  }
  std::vector<std::pair<std::string, double>> report(double) const override { return {}; }
};

/// Added mass plus quadratic and linear damping, and a Munk-like lift: a plausible glider.
class SimpleGliderHydro : public AddedMassOnly {
 public:
  std::string_view name() const override { return "simple-glider"; }
  Vector6 forces(const Vector6& nu_r, double rho, double /*nu*/,
                 const hydro::Surfaces& s) const noexcept override {
    const double k = rho / 1025.0;
    Vector6 tau;
    const double u = nu_r[0], v = nu_r[1], w = nu_r[2];
    tau[0] = -k * 3.0 * u * std::abs(u);
    tau[1] = -k * (120.0 * v * std::abs(v) + 30.0 * u * v) + k * 8.0 * u * u * s.rudder_rad;
    tau[2] = -k * (130.0 * w * std::abs(w) + 35.0 * u * w);
    tau[3] = -k * 2.0 * nu_r[3];
    tau[4] = -k * (15.0 * nu_r[4] + 60.0 * u * w);  // fin lift beats the Munk moment
    tau[5] = -k * (15.0 * nu_r[5] - 60.0 * u * v) - k * 5.0 * u * u * s.rudder_rad;
    return tau;
  }
};

}  // namespace glidekit::testing
