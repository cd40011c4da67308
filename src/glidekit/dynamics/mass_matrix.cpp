// Mass stage: rigid-body mass matrix with the moving mass where it is, and the added mass.
#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "glidekit/core/error.hpp"
#include "glidekit/dynamics/dynamics.hpp"

namespace glidekit::dynamics {

namespace {
Matrix3 skew(const Vector3& a) noexcept {  // S(a), S(a) b = a x b (Fossen 2021, eq. 2.10)
  Matrix3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}
}  // namespace

void Model::finalize() {
  if (vehicle == nullptr || hydro == nullptr)
    throw InputError("dynamics model: a vehicle and a hydrodynamic model are required.");
  // M_A is rho times geometric integrals (Fossen 2021, sec. 6.3); take it at 1000 kg/m^3.
  constexpr double kRhoRef = 1000.0;
  M_A_per_rho = hydro->added_mass(kRhoRef) / kRhoRef;
  if (!M_A_per_rho.allFinite() ||
      (M_A_per_rho - M_A_per_rho.transpose()).norm() > 1e-9 * (1.0 + M_A_per_rho.norm()))
    throw InputError("dynamics model: the added-mass matrix M_A of hydrodynamic model '" +
                     std::string(hydro->name()) + "' is not finite and symmetric.");
  if (vehicle->thruster) {
    thruster_axis = vehicle->thruster->axis.normalized();
    thruster_r_m = vehicle->thruster->r_m;
  }
  // acceleration() solves with M by block elimination, which needs M positive definite: check
  // it once here at both ends of the moving mass's travel, in fresh and in dense water.
  const vehicle::MovingMass& mm = vehicle->moving_mass;
  for (const double x : {mm.x_min_m, mm.x_max_m}) {
    for (const double rho : {1000.0, 1060.0}) {
      Data d;
      d.water.density_kg_m3 = rho;
      Inputs u;
      u.moving_mass_x_m = x;
      mass_matrix(*this, d, u);
      if (Eigen::LLT<Matrix6>(d.M).info() != Eigen::Success)
        throw InputError("dynamics model: the mass matrix M_RB + M_A of vehicle '" + vehicle->name +
                         "' with hydrodynamic model '" + std::string(hydro->name()) +
                         "' is not positive definite (check the masses, inertias and added "
                         "masses).");
    }
  }
}

void mass_matrix(const Model& m, Data& d, const Inputs& u) noexcept {
  const vehicle::Vehicle& v = *m.vehicle;
  d.m = v.mass_kg();
  // The moving mass at its current travel and roll sets the CG and the inertia (its motion
  // relative to the hull is slow; that momentum is neglected).
  d.r_mm = vehicle::moving_mass_position(v.moving_mass, u.moving_mass_x_m, u.moving_mass_roll_rad);
  d.r_g = vehicle::center_of_gravity(v, d.r_mm);
  d.I_b = vehicle::inertia_about_origin(v, d.r_mm);
  // M_RB = [m I3, -m S(r_g); m S(r_g), I_b] about CO (Fossen 2021, eq. 3.44).
  const Matrix3 mS = d.m * skew(d.r_g);
  d.M_RB.topLeftCorner<3, 3>() = d.m * Matrix3::Identity();
  d.M_RB.topRightCorner<3, 3>() = -mS;
  d.M_RB.bottomLeftCorner<3, 3>() = mS;
  d.M_RB.bottomRightCorner<3, 3>() = d.I_b;
  // M_A(rho) (eq. 6.53), proportional to the local density.
  d.M_A = d.water.density_kg_m3 * m.M_A_per_rho;
  d.M = d.M_RB + d.M_A;
}

}  // namespace glidekit::dynamics
