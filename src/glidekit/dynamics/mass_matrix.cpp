// Mass stage: rigid-body mass matrix with the moving mass where it is, and the added mass.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <atomic>

#include "glidekit/core/error.hpp"
#include "glidekit/dynamics/dynamics.hpp"

namespace glidekit::dynamics {

namespace {
Matrix3 skew(const Vector3& a) noexcept {  // S(a), S(a) b = a x b (Fossen 2021, eq. 2.10)
  Matrix3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// Evaluations at one key before the factorisation is built: three controller ticks of four RK4
// steps (16 evaluations a tick at the default step).
constexpr int kFactoriseAfter = 48;

// The factorisation of M(rho) = M_RB + rho M_A' for every density at once (data.hpp): the
// Cholesky factor L of M_RB (positive definite, Fossen 2021 eq. 3.44 with a positive inertia
// about the CG), then the symmetric eigendecomposition of L^-1 M_A' L^-T = V Lambda V^T (the
// generalized symmetric-definite eigenproblem M_A' w = lambda M_RB w, Golub & Van Loan 2013,
// sec. 8.7.2), W = L^-T V. Fixed-size Eigen: no heap. Left unfactored (the block solve) if
// M_RB is not positive definite.
void factorise(const Model& m, const Matrix6& M_RB, Data::MassCache& c) noexcept {
  const Eigen::LLT<Matrix6> llt(M_RB);
  if (llt.info() != Eigen::Success) return;
  const Matrix6 LiQ = llt.matrixL().solve(m.M_A_per_rho);     // L^-1 M_A'
  Matrix6 C = llt.matrixL().solve(Matrix6(LiQ.transpose()));  // L^-1 M_A' L^-T
  C = (0.5 * (C + C.transpose())).eval();                     // symmetric to rounding
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(C);
  if (es.info() != Eigen::Success) return;
  c.lambda = es.eigenvalues();
  c.W = llt.matrixU().solve(es.eigenvectors());  // L^T W = V
  c.factored = true;
  ++c.factorisations;
}
}  // namespace

void Model::finalize() {
  if (vehicle == nullptr || hydro == nullptr)
    throw InputError("dynamics model: a vehicle and a hydrodynamic model are required.");
  static std::atomic<std::uint64_t> next_id{1};
  id = next_id.fetch_add(1);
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
  Data::MassCache& c = d.mass_cache;
  const bool same = c.model == &m && c.model_id == m.id && c.x_m == u.moving_mass_x_m &&
                    c.roll_rad == u.moving_mass_roll_rad;
  if (!same) {
    const vehicle::Vehicle& v = *m.vehicle;
    d.m = v.mass_kg();
    // The moving mass at its current travel and roll sets the CG and the inertia (its motion
    // relative to the hull is slow; that momentum is neglected).
    d.r_mm =
        vehicle::moving_mass_position(v.moving_mass, u.moving_mass_x_m, u.moving_mass_roll_rad);
    d.r_g = vehicle::center_of_gravity(v, d.r_mm);
    d.I_b = vehicle::inertia_about_origin(v, d.r_mm);
    // M_RB = [m I3, -m S(r_g); m S(r_g), I_b] about CO (Fossen 2021, eq. 3.44).
    const Matrix3 mS = d.m * skew(d.r_g);
    d.M_RB.topLeftCorner<3, 3>() = d.m * Matrix3::Identity();
    d.M_RB.topRightCorner<3, 3>() = -mS;
    d.M_RB.bottomLeftCorner<3, 3>() = mS;
    d.M_RB.bottomRightCorner<3, 3>() = d.I_b;
    c.model = &m;
    c.model_id = m.id;
    c.x_m = u.moving_mass_x_m;
    c.roll_rad = u.moving_mass_roll_rad;
    c.factored = false;
    c.evaluations = 0;
  } else if (!c.factored) {
    // The moving mass stands still: factorise once for this key, but only after
    // kFactoriseAfter evaluations at it. A factorisation costs about as much as the cache saves
    // in 50 evaluations, and the pitch controller moves the mass at most ticks (a day of
    // east-sea-60kg built 51,000 factorisations for 86,400 ticks when every second evaluation
    // at a key factorised).
    if (++c.evaluations >= kFactoriseAfter) factorise(m, d.M_RB, c);
  }
  d.mass_factored = c.factored;
  // M_A(rho) (eq. 6.53), proportional to the local density.
  d.M_A = d.water.density_kg_m3 * m.M_A_per_rho;
  d.M = d.M_RB + d.M_A;
}

}  // namespace glidekit::dynamics
