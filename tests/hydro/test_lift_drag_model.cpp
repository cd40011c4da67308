// LiftDragModel (Leonard & Graver 2001; Graver 2005, ch. 2): wind-frame forces rotated to the
// body, checked against hand-written components.
#include <gtest/gtest.h>

#include <cmath>

#include "glidekit/hydro/lift_drag_model.hpp"

namespace glidekit::hydro {
namespace {

// validation.md sec. 3 (Leonard & Graver 2001 Slocum-like set), plus lateral terms for tests.
LiftDragParams slocum_like() {
  LiftDragParams p;
  p.K_L0 = 0, p.K_L = 132.5, p.K_D0 = 2.15, p.K_D = 25, p.K_M0 = 0, p.K_M = -100;
  p.K_beta = -20, p.K_MR = -6, p.K_MY = 15;
  p.K_Omega = Vector3(-50, -50, -50);
  p.added_mass_kg = Vector3(5, 60, 70);
  p.added_inertia_kg_m2 = Vector3(4, 12, 11);
  p.rho_ref_kg_m3 = 1025;
  return p;
}

TEST(LiftDragModel, VerticalPlaneComponents) {
  const LiftDragModel m(slocum_like());
  for (const double alpha_deg : {-8.0, -2.0, 0.0, 2.0, 5.0}) {
    const double a = alpha_deg * kDegToRad, V = 0.3;
    Vector6 nu = Vector6::Zero();
    nu(0) = V * std::cos(a);
    nu(2) = V * std::sin(a);
    const Vector6 f = m.forces(nu, 1025, 1.35e-6, {});
    const double L = 132.5 * a * V * V, D = (2.15 + 25 * a * a) * V * V;
    const double M = -100 * a * V * V;
    EXPECT_NEAR(f(0), -D * std::cos(a) + L * std::sin(a), 1e-14);
    EXPECT_NEAR(f(1), 0.0, 1e-14);
    EXPECT_NEAR(f(2), -D * std::sin(a) - L * std::cos(a), 1e-14);
    EXPECT_NEAR(f(3), 0.0, 1e-14);
    EXPECT_NEAR(f(4), M, 1e-14);
    EXPECT_NEAR(f(5), 0.0, 1e-14);
  }
}

TEST(LiftDragModel, DragOpposesVelocityAndForcesAreOrthogonal) {
  const LiftDragModel m(slocum_like());
  Vector6 nu = Vector6::Zero();
  nu.head<3>() = Vector3(0.5, 0.08, 0.04);
  const Vector3 v = nu.head<3>();
  const double V = v.norm();
  const double a = std::atan2(v(2), v(0)), b = std::asin(v(1) / V);
  const double D = (2.15 + 25 * a * a) * V * V, L = 132.5 * a * V * V, SF = -20 * b * V * V;
  const Vector3 F = m.forces(nu, 1025, 1.35e-6, {}).head<3>();
  EXPECT_NEAR(F.dot(v) / V, -D, 1e-13);  // drag along -v
  EXPECT_NEAR(F.norm(), std::sqrt(D * D + L * L + SF * SF), 1e-13);
  // Lift is perpendicular to v and to the body y axis' projection: it lies along e3.
  const Vector3 e3(-std::sin(a), 0, std::cos(a));
  EXPECT_NEAR(F.dot(e3), -L, 1e-13);
}

TEST(LiftDragModel, SideslipMomentsAndDamping) {
  const LiftDragModel m(slocum_like());
  Vector6 nu = Vector6::Zero();
  nu(0) = 0.4;
  nu(1) = 0.4 * std::tan(3 * kDegToRad);  // beta = atan(v/u) at alpha = 0 -> asin(v/V)
  nu.tail<3>() = Vector3(0.02, -0.01, 0.03);
  const double V2 = nu.head<3>().squaredNorm(), V = std::sqrt(V2);
  const double b = std::asin(nu(1) / V);
  const Vector6 f = m.forces(nu, 1025, 1.35e-6, {});
  // At alpha = 0: e1 = (cb, sb, 0), e2 = (-sb, cb, 0), e3 = (0, 0, 1).
  const double T1 = -6 * b * V2, T3 = 15 * b * V2;
  EXPECT_NEAR(f(3), T1 * std::cos(b) - 50 * 0.02 * V2, 1e-14);
  EXPECT_NEAR(f(4), T1 * std::sin(b) - 50 * -0.01 * V2, 1e-14);
  EXPECT_NEAR(f(5), T3 - 50 * 0.03 * V2, 1e-14);
}

TEST(LiftDragModel, AddedMassAndDensity) {
  const LiftDragModel m(slocum_like());
  const Matrix6 M = m.added_mass(1025);
  Vector6 d;
  d << 5, 60, 70, 4, 12, 11;
  EXPECT_TRUE(M.isApprox(Matrix6(d.asDiagonal()), 0.0));
  Vector6 nu = Vector6::Zero();
  nu(0) = 0.3, nu(2) = 0.01;
  EXPECT_TRUE(
      m.forces(nu, 2050, 1.35e-6, {}).isApprox(2.0 * m.forces(nu, 1025, 1.35e-6, {}), 1e-14));
  EXPECT_TRUE(m.forces(Vector6::Zero(), 1025, 1.35e-6, {}).isZero(0.0));
  // The Munk moment of the steady glide comes from C_A: (m_f3 - m_f1) u w (L&G 2001, sec. IV).
  const Vector6 munk = -coriolis_added_mass(M, nu);
  EXPECT_NEAR(munk(4), (70 - 5) * 0.3 * 0.01, 1e-15);
}

}  // namespace
}  // namespace glidekit::hydro
