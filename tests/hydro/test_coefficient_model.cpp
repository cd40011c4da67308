// CoefficientModel: forces() excludes exactly what C_A(nu_r) nu_r adds (Fossen 2021, eq. 6.43),
// so forces - C_A nu_r equals Prestero's (2001, sec. 3.8) force sums with the total coefficients.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "glidekit/hydro/coefficient_model.hpp"

namespace glidekit::hydro {
namespace {

constexpr double kNu = 1.35e-6;  // kinematic viscosity, m^2/s (no drag build-up here: unused)

// Prestero 2001, sec. 3.8: the hydrodynamic sums with the *total* coefficients, written out
// independently of the model (no added-mass inertia: nu_dot = 0). Fin terms with u|u|.
Vector6 prestero_sum(const Coefficients& c, const Vector6& nu, const Surfaces& s) {
  const double u = nu(0), v = nu(1), w = nu(2), p = nu(3), q = nu(4), r = nu(5);
  const double uu = u * std::fabs(u);
  Vector6 f;
  f(0) =
      c.X_uu * u * std::fabs(u) + c.X_wq * w * q + c.X_qq * q * q + c.X_vr * v * r + c.X_rr * r * r;
  f(1) = c.Y_vv * v * std::fabs(v) + c.Y_rr * r * std::fabs(r) + c.Y_uv * u * v + c.Y_wp * w * p +
         c.Y_ur * u * r + c.Y_pq * p * q + c.Y_uudr * uu * s.rudder_rad;
  f(2) = c.Z_ww * w * std::fabs(w) + c.Z_qq * q * std::fabs(q) + c.Z_uw * u * w + c.Z_uq * u * q +
         c.Z_vp * v * p + c.Z_rp * r * p + c.Z_uuds * uu * s.elevator_rad;
  f(3) = c.K_pp * p * std::fabs(p);
  f(4) = c.M_ww * w * std::fabs(w) + c.M_qq * q * std::fabs(q) + c.M_uw * u * w + c.M_uq * u * q +
         c.M_vp * v * p + c.M_rp * r * p + c.M_uuds * uu * s.elevator_rad;
  f(5) = c.N_vv * v * std::fabs(v) + c.N_rr * r * std::fabs(r) + c.N_uv * u * v + c.N_ur * u * r +
         c.N_wp * w * p + c.N_pq * p * q + c.N_uudr * uu * s.rudder_rad;
  return f;
}

Coefficients random_set(std::mt19937& gen, bool axisymmetric) {
  std::uniform_real_distribution<double> any(-40.0, 40.0), mass(0.5, 60.0);
  Coefficients c;
  for (const auto& f : kCoefficientFields) c.*f.member = any(gen);
  c.X_udot = -mass(gen);
  c.Y_vdot = -mass(gen) - 20.0;
  c.Z_wdot = axisymmetric ? c.Y_vdot : -mass(gen) - 20.0;
  c.K_pdot = -0.1 * mass(gen);
  c.M_qdot = -mass(gen) - 20.0;
  c.N_rdot = axisymmetric ? c.M_qdot : -mass(gen) - 20.0;
  c.Y_rdot = c.N_vdot = 0.1 * any(gen);
  c.Z_qdot = c.M_wdot = axisymmetric ? -c.Y_rdot : 0.1 * any(gen);
  return c;
}

Vector6 random_nu(std::mt19937& gen) {
  std::uniform_real_distribution<double> lin(-2.0, 2.0), ang(-0.7, 0.7);
  Vector6 nu;
  nu << lin(gen), lin(gen), lin(gen), ang(gen), ang(gen), ang(gen);
  return nu;
}

TEST(CoefficientModel, ForcesMinusCoriolisIsPresteroSumForBodyOfRevolution) {
  std::mt19937 gen(20010601);
  for (int trial = 0; trial < 50; ++trial) {
    const Coefficients c = random_set(gen, true);
    const CoefficientModel model("coefficients", c, 1030.0);
    const Matrix6 M_A = model.added_mass(1030.0);
    const Surfaces s{0.1 * (trial % 5 - 2), -0.05 * (trial % 3 - 1)};
    for (int k = 0; k < 20; ++k) {
      const Vector6 nu = random_nu(gen);
      const Vector6 lhs = model.forces(nu, 1030.0, kNu, s) - coriolis_added_mass(M_A, nu);
      const Vector6 rhs = prestero_sum(c, nu, s);
      for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(lhs(i), rhs(i), 1e-10 * (1.0 + std::fabs(rhs(i)))) << "component " << i;
    }
  }
}

TEST(CoefficientModel, GeneralAddedMassKeepsMunkRollingMoment) {
  // For m22 != m33 (a winged body), C_A adds the rolling moment K_A of the header, which
  // Prestero's sums (for a body of revolution) do not have.
  std::mt19937 gen(42);
  for (int trial = 0; trial < 30; ++trial) {
    const Coefficients c = random_set(gen, false);
    const CoefficientModel model("coefficients", c, 1025.0);
    const Matrix6 M_A = model.added_mass(1025.0);
    const double m22 = -c.Y_vdot, m33 = -c.Z_wdot, m55 = -c.M_qdot, m66 = -c.N_rdot;
    const double m26 = -c.Y_rdot, m35 = -c.Z_qdot;
    const Vector6 nu = random_nu(gen);
    const double v = nu(1), w = nu(2), q = nu(4), r = nu(5);
    Vector6 rhs = prestero_sum(c, nu, {});
    rhs(3) += (m22 - m33) * v * w + (m26 + m35) * (w * r - v * q) + (m55 - m66) * q * r;
    const Vector6 lhs = model.forces(nu, 1025.0, kNu, {}) - coriolis_added_mass(M_A, nu);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(lhs(i), rhs(i), 1e-10 * (1.0 + std::fabs(rhs(i)))) << "component " << i;
  }
}

TEST(CoefficientModel, AddedMassMatrixFromCoefficients) {
  Coefficients c;
  c.X_udot = -0.93, c.Y_vdot = -35.5, c.Z_wdot = -35.5, c.K_pdot = -0.0141;
  c.M_qdot = -4.88, c.N_rdot = -4.88, c.Y_rdot = 1.93, c.N_vdot = 1.93, c.Z_qdot = -1.93,
  c.M_wdot = -1.93;
  const CoefficientModel model("coefficients", c, 1030.0);
  const Matrix6 M = model.added_mass(1030.0);
  EXPECT_DOUBLE_EQ(M(0, 0), 0.93);
  EXPECT_DOUBLE_EQ(M(2, 2), 35.5);
  EXPECT_DOUBLE_EQ(M(5, 5), 4.88);
  EXPECT_DOUBLE_EQ(M(1, 5), -1.93);
  EXPECT_DOUBLE_EQ(M(2, 4), 1.93);
  EXPECT_TRUE(M.isApprox(M.transpose(), 0.0));
  // Positive definite.
  Eigen::LLT<Matrix6> llt(M);
  EXPECT_EQ(llt.info(), Eigen::Success);
  // Density scaling.
  EXPECT_TRUE(model.added_mass(2060.0).isApprox(2.0 * M, 1e-15));
}

TEST(CoefficientModel, RemusKirchhoffCrossTermsLeaveNoResidual) {
  // validation.md sec. 2 (Prestero 2001, Table 4.x): X_wq = Z_wdot, X_qq = Z_qdot,
  // X_vr = -Y_vdot, X_rr = -Y_rdot are pure added mass; M_uw = 24.0 holds the Munk moment
  // -(Z_wdot - X_udot) = 34.57 and the body-lift moment, which is what remains.
  Coefficients c;
  c.X_udot = -0.930, c.Y_vdot = c.Z_wdot = -35.5, c.K_pdot = -0.0141;
  c.M_qdot = c.N_rdot = -4.88, c.Y_rdot = c.N_vdot = 1.93, c.Z_qdot = c.M_wdot = -1.93;
  c.X_wq = -35.5, c.X_qq = -1.93, c.X_vr = 35.5, c.X_rr = -1.93;
  c.M_uw = 24.0;
  const CoefficientModel model("prestero", c, 1030.0);
  const Coefficients& res = model.residual();
  EXPECT_NEAR(res.X_wq, 0.0, 1e-12);
  EXPECT_NEAR(res.X_qq, 0.0, 1e-12);
  EXPECT_NEAR(res.X_vr, 0.0, 1e-12);
  EXPECT_NEAR(res.X_rr, 0.0, 1e-12);
  EXPECT_NEAR(res.M_uw, 24.0 - (35.5 - 0.93), 1e-12);
  // Report gives the totals, scaled with density.
  for (const auto& [name, value] : model.report(2060.0)) {
    if (name == "M_uw") {
      EXPECT_DOUBLE_EQ(value, 48.0);
    }
  }
}

TEST(CoefficientModel, ForcesScaleWithDensity) {
  std::mt19937 gen(7);
  const Coefficients c = random_set(gen, false);
  const CoefficientModel model("coefficients", c, 1000.0);
  const Vector6 nu = random_nu(gen);
  EXPECT_TRUE(
      model.forces(nu, 1025.0, kNu, {}).isApprox(1.025 * model.forces(nu, 1000.0, kNu, {}), 1e-14));
}

}  // namespace
}  // namespace glidekit::hydro
