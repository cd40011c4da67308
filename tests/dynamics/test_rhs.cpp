// Tests of the dynamics stages (mirrors src/glidekit/dynamics/*.cpp).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "glidekit/core/error.hpp"
#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "support/allocation_counter.hpp"
#include "test_models.hpp"

namespace glidekit::dynamics {
namespace {

using testing::AddedMassOnly;
using testing::SimpleGliderHydro;

constexpr double kRho = 1025.0;

ocean::WaterProperties water(double rho = kRho) {
  ocean::WaterProperties w;
  w.temperature_c = 10.0;
  w.salinity_psu = 34.0;
  w.pressure_dbar = 0.0;
  w.density_kg_m3 = rho;
  return w;
}

struct Fixture {
  vehicle::Vehicle v = testing::test_vehicle(kRho);
  SimpleGliderHydro hydro;
  Model m;
  Data d;
  Fixture() {
    m.vehicle = &v;
    m.hydro = &hydro;
    m.water = WaterTable::uniform(water());
    m.finalize();
  }
};

StateVector random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  StateVector x;
  set_position(x, Vector3(10 * U(rng), 10 * U(rng), 50 + 10 * U(rng)));
  set_attitude(x, Quaternion(U(rng), U(rng), U(rng), U(rng)).normalized());
  Vector6 nu;
  nu << 0.5 * U(rng), 0.2 * U(rng), 0.2 * U(rng), 0.3 * U(rng), 0.3 * U(rng), 0.3 * U(rng);
  set_velocity(x, nu);
  return x;
}

class UniformCurrent : public ocean::CurrentField {
 public:
  explicit UniformCurrent(Vector3 v) : v_(std::move(v)) {}
  Vector3 velocity_ned(const Vector3&, double) const noexcept override { return v_; }

 private:
  Vector3 v_;
};

/// Reports the density and viscosity it is given as its surge force and sway force.
class WaterProbe : public AddedMassOnly {
 public:
  Vector6 forces(const Vector6&, double rho, double nu,
                 const hydro::Surfaces&) const noexcept override {
    Vector6 tau = Vector6::Zero();
    tau(0) = rho;
    tau(1) = nu;
    return tau;
  }
};

TEST(Forces, HydroModelGetsTheLocalDensityAndViscosity) {
  // The drag build-up's Reynolds numbers need the viscosity of the water at the body: the
  // forces stage passes nu = mu_sw(S, T) / rho (Sharqawy et al. 2010) of d.water.
  vehicle::Vehicle v = testing::test_vehicle(kRho);
  WaterProbe probe;
  Model m;
  m.vehicle = &v;
  m.hydro = &probe;
  m.water = WaterTable::uniform(water());
  m.finalize();
  Data d;
  d.water = water(1027.0);
  d.water.temperature_c = 2.0;
  d.water.salinity_psu = 34.1;
  forces(m, d, Inputs{});
  EXPECT_EQ(d.tau_hydro(0), 1027.0);
  EXPECT_DOUBLE_EQ(d.tau_hydro(1), ocean::kinematic_viscosity(34.1, 2.0, 1027.0));
  EXPECT_GT(d.tau_hydro(1), 1.6e-6);  // cold water: ~1.7e-6 m^2/s
}

TEST(Kinematics, QuaternionRateMatchesFiniteDifferenceOfExactRotation) {
  Fixture f;
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    StateVector x = random_state(rng);
    StateVector xdot;
    rhs(f.m, f.d, 0.0, x, Inputs{}, xdot);
    // Constant body rate w: q(t + h) = q(t) (x) exp(w h / 2) exactly.
    const Vector3 w = velocity(x).tail<3>();
    const double h = 1e-5;
    auto rotated = [&](double dt) {
      const double a = w.norm() * dt;
      const Quaternion dq(Eigen::AngleAxisd(a, w.normalized()));
      return Quaternion(attitude(x) * dq);
    };
    const Quaternion qp = rotated(h), qm = rotated(-h);
    Eigen::Vector4d fd((qp.w() - qm.w()) / (2 * h), (qp.x() - qm.x()) / (2 * h),
                       (qp.y() - qm.y()) / (2 * h), (qp.z() - qm.z()) / (2 * h));
    EXPECT_LT((fd - xdot.segment<4>(kQuat)).norm(), 1e-9);
    // p_dot = R v.
    EXPECT_LT(
        (xdot.segment<3>(kPos) - attitude(x).toRotationMatrix() * velocity(x).head<3>()).norm(),
        1e-12);
  }
}

TEST(Kinematics, EulerRoundTrip) {
  for (double roll : {-1.0, 0.0, 0.4})
    for (double pitch : {-1.2, -0.6, 0.0, 0.61, 1.5})
      for (double yaw : {-3.0, -0.5, 0.0, 2.0}) {
        const Vector3 e = euler_from_quaternion(quaternion_from_euler(roll, pitch, yaw));
        EXPECT_NEAR(e[0], roll, 1e-12);
        EXPECT_NEAR(e[1], pitch, 1e-12);
        EXPECT_NEAR(e[2], yaw, 1e-12);
      }
}

TEST(Hydrostatics, RestoringForcesMatchFossenComponentForm) {
  // Fossen 2021 eq. 4.6 written out for W, B, r_g = (xg, yg, zg), r_b = (xb, yb, zb).
  Fixture f;
  f.v.r_b_m = Vector3(0.01, -0.002, -0.003);
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    StateVector x = random_state(rng);
    Inputs u;
    u.moving_mass_x_m = 0.03;
    StateVector xdot;
    rhs(f.m, f.d, 0.0, x, u, xdot);
    const Vector3 e = euler_from_quaternion(attitude(x));
    const double ph = e[0], th = e[1];
    const double W = f.d.W_n, B = f.d.B_n;
    const Vector3 rg = f.d.r_g, rb = f.v.r_b_m;
    Vector6 g;
    g << (W - B) * std::sin(th), -(W - B) * std::cos(th) * std::sin(ph),
        -(W - B) * std::cos(th) * std::cos(ph),
        -(rg.y() * W - rb.y() * B) * std::cos(th) * std::cos(ph) +
            (rg.z() * W - rb.z() * B) * std::cos(th) * std::sin(ph),
        (rg.z() * W - rb.z() * B) * std::sin(th) +
            (rg.x() * W - rb.x() * B) * std::cos(th) * std::cos(ph),
        -(rg.x() * W - rb.x() * B) * std::cos(th) * std::sin(ph) -
            (rg.y() * W - rb.y() * B) * std::sin(th);
    // Engine volume zero here, so all buoyancy acts at r_b.
    EXPECT_LT((g - f.d.g_eta).norm(), 1e-9 * W) << trial;
  }
}

TEST(Hydrostatics, EngineVolumeAndCompressibility) {
  Fixture f;
  f.v.hull_compressibility_per_dbar = 4e-6;
  f.v.thermal_expansion_per_c = 7e-5;
  f.v.reference_temperature_c = 10.0;
  ocean::WaterProperties w = water();
  w.pressure_dbar = 100.0;
  w.temperature_c = 5.0;
  f.m.water = WaterTable::uniform(w);
  StateVector x = StateVector::Zero();
  set_attitude(x, Quaternion::Identity());
  Inputs u;
  u.engine_volume_m3 = 300e-6;
  StateVector xdot;
  rhs(f.m, f.d, 0.0, x, u, xdot);
  // V_hull = V0 exp(-kappa p + alpha_T (T - T_ref)) [E01] (vehicle/hull_volume.hpp; until issue
  // 14 the dynamics used its linearization, 2.8e-7 of V0 less here), plus the engine's volume.
  const double V = f.v.displaced_volume_m3 * std::exp(-4e-6 * 100 + 7e-5 * (5 - 10)) + 300e-6;
  EXPECT_NEAR(f.d.B_n, kRho * kGravity * V, 1e-9);
  // Net vertical force (down positive) is W - B and enters with the sign of g(eta).
  EXPECT_NEAR(-f.d.g_eta[2], f.d.W_n - f.d.B_n, 1e-9);
}

TEST(MassMatrix, SymmetricPositiveDefiniteAndCoriolisDoesNoWork) {
  Fixture f;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    StateVector x = random_state(rng);
    Inputs u;
    u.moving_mass_x_m = 0.07 * (trial % 3 - 1);
    StateVector xdot;
    rhs(f.m, f.d, 0.0, x, u, xdot);
    EXPECT_LT((f.d.M - f.d.M.transpose()).norm(), 1e-12);
    EXPECT_EQ(Eigen::LLT<Matrix6>(f.d.M).info(), Eigen::Success);
    // nu^T C(nu) nu = 0 for both Coriolis terms (Fossen 2021, Property 3.2 / 6.2): no work.
    const double scale = f.d.nu_r.squaredNorm() * f.d.M.norm();
    EXPECT_NEAR(f.d.nu_r.dot(f.d.C_RB_nu_r), 0.0, 1e-12 * scale);
    EXPECT_NEAR(f.d.nu_r.dot(f.d.C_A_nu_r), 0.0, 1e-12 * scale);
    // The solve: M nu_r_dot = tau - C nu_r - g.
    EXPECT_LT((f.d.M * f.d.nu_r_dot - (f.d.tau - f.d.C_RB_nu_r - f.d.C_A_nu_r - f.d.g_eta)).norm(),
              1e-9);
  }
}

TEST(MassMatrix, MovingMassShiftsCenterOfGravity) {
  Fixture f;
  StateVector x = StateVector::Zero();
  set_attitude(x, Quaternion::Identity());
  StateVector xdot;
  Inputs u;
  u.moving_mass_x_m = 0.05;
  rhs(f.m, f.d, 0.0, x, u, xdot);
  const double xg = f.d.r_g.x();
  EXPECT_NEAR(xg, 10.0 * 0.05 / 60.0, 1e-12);
  // Nose-heavy at level attitude: the pitching moment -g_eta[4] is nose down (negative M).
  EXPECT_LT(-f.d.g_eta[4], 0.0);
  EXPECT_NEAR(f.d.g_eta[4], xg * f.d.W_n, 1e-9);
}

TEST(Current, RelativeDynamicsIndependentOfUniformCurrent) {
  // Galilean invariance at the level of the right-hand side: with a uniform current the
  // relative acceleration nu_r_dot is the same function of nu_r as in still water.
  Fixture still, moving;
  UniformCurrent c(Vector3(0.3, -0.2, 0.0));
  moving.m.current = &c;
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    StateVector x = random_state(rng);
    StateVector xc = x;  // same nu_r in the current: nu = nu_r + R^T v_c
    xc.segment<3>(kNu) += attitude(x).toRotationMatrix().transpose() * c.velocity_ned({}, 0);
    StateVector a, b;
    rhs(still.m, still.d, 0.0, x, Inputs{}, a);
    rhs(moving.m, moving.d, 0.0, xc, Inputs{}, b);
    EXPECT_LT((still.d.nu_r_dot - moving.d.nu_r_dot).norm(), 1e-12);
    EXPECT_LT((b.segment<3>(kPos) - a.segment<3>(kPos) - c.velocity_ned({}, 0)).norm(), 1e-12);
    // d/dt nu = d/dt nu_r + d/dt (R^T v_c), the latter checked by finite differences of R.
    const double h = 1e-6;
    auto vcb = [&](double dt) {
      StateVector xs = xc + dt * b;
      normalize_quaternion(xs);
      return Vector3(attitude(xs).toRotationMatrix().transpose() * c.velocity_ned({}, 0));
    };
    const Vector3 fd = (vcb(h) - vcb(-h)) / (2 * h);
    EXPECT_LT((fd - moving.d.nu_c_dot.head<3>()).norm(), 1e-8);
  }
}

TEST(MassMatrix, CachedFactorisationMatchesAFreshSolveAsTheMovingMassMoves) {
  // While the moving mass stands still, acceleration() solves with the factorisation cached
  // in Data (mass_matrix.cpp); it must give the derivative of a fresh block solve at every
  // state and density, and be rebuilt when the moving mass moves (or rolls).
  Fixture f;
  f.v.moving_mass.roll_radius_m = 0.02;  // the roll moves the CG too
  // Density and temperature change with depth, so each evaluation sees another rho.
  f.m.water = WaterTable::sample(
      [](double z) {
        ocean::WaterProperties w = water(1020.0 + 0.05 * z);
        w.temperature_c = 18.0 - 0.05 * z;
        return w;
      },
      200.0, 1.0);
  std::mt19937 rng(11);
  const std::vector<std::pair<double, double>> keys = {
      {0.0, 0.0}, {0.03, 0.0}, {0.03, 0.4}, {-0.05, -0.3}, {0.0, 0.0}};
  for (const auto& [x_mm, roll] : keys) {
    Inputs u;
    u.moving_mass_x_m = x_mm;
    u.moving_mass_roll_rad = roll;
    u.engine_volume_m3 = 1e-4;
    for (int k = 0; k < 60; ++k) {
      const StateVector x = random_state(rng);
      StateVector cached, fresh;
      rhs(f.m, f.d, 0.0, x, u, cached);  // the same Data throughout: the cache
      Data d0;
      rhs(f.m, d0, 0.0, x, u, fresh);  // a fresh Data: the block solve
      EXPECT_FALSE(d0.mass_factored);
      // The first evaluations at a new key solve fresh; once the mass has stood still for
      // a few ticks' evaluations (48), the cache.
      if (k == 0) {
        EXPECT_FALSE(f.d.mass_factored) << x_mm << " " << roll;
      }
      if (k == 59) {
        EXPECT_TRUE(f.d.mass_factored) << x_mm << " " << roll;
      }
      for (int i = 0; i < kStateSize; ++i)
        EXPECT_NEAR(cached[i], fresh[i], 1e-12 * (1.0 + std::abs(fresh[i])))
            << "x_mm " << x_mm << " roll " << roll << " component " << i;
    }
  }
  EXPECT_EQ(f.d.mass_cache.factorisations, static_cast<long long>(keys.size()));
}

TEST(Rhs, AllocatesNothing) {
  Fixture f;
  std::mt19937 rng(5);
  StateVector x = random_state(rng), xdot;
  Inputs u;
  u.moving_mass_x_m = 0.01;
  u.engine_volume_m3 = -1e-4;
  if (!glidekit::testing::kCountsAllocations)
    GTEST_SKIP() << "allocation counting needs the global operator new, which AddressSanitizer "
                    "owns; it runs in the release suite";
  const long before = glidekit::testing::g_allocations.load();
  for (int i = 0; i < 1000; ++i) {
    rhs(f.m, f.d, 0.1 * i, x, u, xdot);
    x.segment<6>(kNu) += 1e-6 * xdot.segment<6>(kNu);
  }
  EXPECT_EQ(glidekit::testing::g_allocations.load() - before, 0);
  EXPECT_TRUE(xdot.allFinite());
}

TEST(WaterTableTest, InterpolatesLinearlyAndHoldsOutside) {
  auto w = [](double z) {
    ocean::WaterProperties p;
    p.temperature_c = 20 - 0.1 * z;
    p.salinity_psu = 34;
    p.pressure_dbar = 1.01 * z;
    p.density_kg_m3 = 1022 + 0.02 * z;
    return p;
  };
  const WaterTable t = WaterTable::sample(w, 100.0, 0.5);
  EXPECT_NEAR(t.at(37.3).density_kg_m3, w(37.3).density_kg_m3, 1e-12);
  EXPECT_NEAR(t.at(37.3).temperature_c, w(37.3).temperature_c, 1e-12);
  EXPECT_NEAR(t.at(-2).density_kg_m3, w(0).density_kg_m3, 1e-12);
  EXPECT_NEAR(t.at(150).density_kg_m3, w(100).density_kg_m3, 1e-12);
  EXPECT_TRUE(t.covers(100.0));
  EXPECT_FALSE(t.covers(100.1));
}

TEST(ModelTest, RejectsMissingParts) {
  Model m;
  EXPECT_THROW(m.finalize(), InputError);
}

/// An added-mass matrix that takes more than the body's 60 kg out of surge: M is indefinite.
class NegativeSurgeAddedMass : public testing::AddedMassOnly {
 public:
  Matrix6 added_mass(double rho) const override {
    Matrix6 M = AddedMassOnly::added_mass(rho);
    M(0, 0) = -80.0 * rho / 1025.0;
    return M;
  }
};

TEST(ModelTest, RejectsAMassMatrixThatIsNotPositiveDefinite) {
  const vehicle::Vehicle v = testing::test_vehicle();
  const NegativeSurgeAddedMass bad;
  Model m;
  m.vehicle = &v;
  m.hydro = &bad;
  try {
    m.finalize();
    FAIL() << "finalize accepted an indefinite mass matrix";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  const testing::AddedMassOnly good;
  m.hydro = &good;
  EXPECT_NO_THROW(m.finalize());
}

}  // namespace
}  // namespace glidekit::dynamics
