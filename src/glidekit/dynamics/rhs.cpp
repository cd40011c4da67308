// Acceleration stage and the whole right-hand side.
#include <Eigen/LU>

#include "glidekit/dynamics/dynamics.hpp"

namespace glidekit::dynamics {

namespace {
// M nu_r_dot = b solved from d.M itself (the moving mass moved since the last evaluation).
void solve_fresh(Data& d, const Vector6& b) noexcept {
  // M = [A B; B^T D] is symmetric positive definite (M_RB, eq. 3.44, plus M_A), so A and the
  // Schur complement S = D - B^T A^-1 B are too; block elimination (Golub & Van Loan 2013,
  // "Matrix Computations", sec. 3.2.11 / 4.2) with Eigen's closed-form 3x3 inverses costs a
  // third of a 6x6 Cholesky. Model::finalize checks M positive definite (mass_matrix.cpp).
  const Matrix3 A = d.M.topLeftCorner<3, 3>(), B = d.M.topRightCorner<3, 3>();
  const Matrix3 A_inv = A.inverse();
  const Matrix3 A_inv_B = A_inv * B;
  const Matrix3 S = d.M.bottomRightCorner<3, 3>() - B.transpose() * A_inv_B;
  const Vector3 y = A_inv * b.head<3>();
  const Vector3 omega_dot = S.inverse() * (b.tail<3>() - B.transpose() * y);
  d.nu_r_dot.head<3>() = y - A_inv_B * omega_dot;
  d.nu_r_dot.tail<3>() = omega_dot;
}
}  // namespace

void acceleration(const Model& /*m*/, Data& d) noexcept {
  // M nu_r_dot = tau - C_RB(nu_r) nu_r - C_A(nu_r) nu_r - g(eta)   (Fossen 2021, eq. 10.12
  // form; D(nu_r) nu_r is inside tau_hydro).
  const Vector6 b = d.tau - d.C_RB_nu_r - d.C_A_nu_r - d.g_eta;
  if (d.mass_factored) {
    // The moving mass has not moved: M(rho)^-1 = W diag(1 / (1 + rho lambda)) W^T, factorised
    // once for its position (mass_matrix.cpp), exact at the local density.
    const Data::MassCache& c = d.mass_cache;
    Vector6 y = c.W.transpose() * b;
    y.array() /= 1.0 + d.water.density_kg_m3 * c.lambda.array();
    d.nu_r_dot = c.W * y;
  } else {
    solve_fresh(d, b);
  }
  // nu_c_dot for a current constant in NED: d/dt (R^T v_c^n) = -omega x (R^T v_c^n) (eq. 10.5).
  d.nu_c_dot.head<3>() = -d.nu.tail<3>().cross(d.nu_c.head<3>());
  d.nu_c_dot.tail<3>().setZero();
  d.nu_dot = d.nu_r_dot + d.nu_c_dot;
}

void rhs(const Model& m, Data& d, double t_s, const StateVector& x, const Inputs& u,
         StateVector& x_dot) noexcept {
  environment(m, d, t_s, x);
  kinematics(m, d, x);
  mass_matrix(m, d, u);
  coriolis(m, d);
  hydrostatics(m, d, u);
  forces(m, d, u);
  acceleration(m, d);
  x_dot.segment<3>(kPos) = d.p_dot;
  x_dot.segment<4>(kQuat) = d.q_dot;
  x_dot.segment<6>(kNu) = d.nu_dot;
}

}  // namespace glidekit::dynamics
