// Physics identities of the integrated equations of motion (dynamics + integrators).
#include <gtest/gtest.h>

#include <cmath>

#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/sim/integrator.hpp"
#include "glidekit/sim/simulator.hpp"
#include "sim_fixtures.hpp"

namespace glidekit::sim {
namespace {

using dynamics::StateVector;

struct Body {
  vehicle::Vehicle v = testing::test_vehicle(1025.0);
  std::unique_ptr<hydro::HydroModel> hydro;
  dynamics::Model m;
  dynamics::Data d;
  dynamics::Inputs u;
  explicit Body(std::unique_ptr<hydro::HydroModel> h, double gravity) : hydro(std::move(h)) {
    m.vehicle = &v;
    m.hydro = hydro.get();
    m.water = dynamics::WaterTable::uniform(testing::uniform_water());
    m.gravity_m_s2 = gravity;
    m.finalize();
  }
  void operator()(double t, const StateVector& x, StateVector& xdot) {
    dynamics::rhs(m, d, t, x, u, xdot);
  }
  double energy(const StateVector& x) {
    StateVector xdot;
    (*this)(0, x, xdot);
    return dynamics::kinetic_energy(d);
  }
};

TEST(Invariants, KineticEnergyWithAddedMassConservedWhileTumbling) {
  // No drag, no gravity or buoyancy: an ideal-fluid body; T = 1/2 nu^T (M_RB + M_A) nu is a
  // constant of the motion (C_RB and C_A do no work). The CG is off the origin (moving mass
  // forward) so every block of M_RB and C_RB is exercised.
  Body b(std::make_unique<testing::AddedMassOnly>(), 0.0);
  b.u.moving_mass_x_m = 0.05;
  StateVector x = StateVector::Zero();
  dynamics::set_attitude(x, dynamics::quaternion_from_euler(0.3, -0.4, 1.0));
  Vector6 nu;
  nu << 0.6, -0.2, 0.15, 0.8, -0.5, 0.4;  // tumbling: about 1 rad/s
  dynamics::set_velocity(x, nu);
  const double T0 = b.energy(x);
  Rk4Scratch s;
  const double h = 0.005;
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {  // 1000 s
    rk4_step(b, i * h, x, h, s);
    if (i % 1000 == 0) worst = std::max(worst, std::abs(b.energy(x) - T0) / T0);
  }
  worst = std::max(worst, std::abs(b.energy(x) - T0) / T0);
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(x.segment<4>(dynamics::kQuat).norm(), 1.0, 1e-14);
  // The body did tumble (the test is not trivially satisfied by a body at rest).
  EXPECT_GT(dynamics::velocity(x).tail<3>().norm(), 0.1);
  EXPECT_GT((dynamics::position(x)).norm(), 10.0);
}

TEST(Invariants, NeutralTrimmedGliderStaysPut) {
  Body b(std::make_unique<testing::SimpleGliderHydro>(), kGravity);
  StateVector x = StateVector::Zero();
  dynamics::set_position(x, Vector3(0, 0, 50));
  dynamics::set_attitude(x, Quaternion::Identity());
  const StateVector x0 = x;
  Rk4Scratch s;
  for (int i = 0; i < 4000; ++i) rk4_step(b, i * 0.25, x, 0.25, s);  // 1000 s
  // W = B and CG directly below CB: equilibrium to rounding.
  EXPECT_LT((x - x0).norm(), 1e-9);
  EXPECT_NEAR(b.d.W_n, b.d.B_n, 1e-9);
}

TEST(Invariants, TiltedNeutralGliderRightsItself) {
  Body b(std::make_unique<testing::SimpleGliderHydro>(), kGravity);
  StateVector x = StateVector::Zero();
  dynamics::set_position(x, Vector3(0, 0, 50));
  dynamics::set_attitude(x, dynamics::quaternion_from_euler(0.2, 0.3, 0.0));
  Rk4Scratch s;
  for (int i = 0; i < 8000; ++i) rk4_step(b, i * 0.25, x, 0.25, s);  // 2000 s
  const Vector3 e = dynamics::euler_from_quaternion(dynamics::attitude(x));
  EXPECT_LT(std::abs(e[0]), 1e-3);
  EXPECT_LT(std::abs(e[1]), 1e-3);
}

class Uniform : public ocean::CurrentField {
 public:
  explicit Uniform(Vector3 v) : v_(std::move(v)) {}
  Vector3 velocity_ned(const Vector3&, double) const noexcept override { return v_; }

 private:
  Vector3 v_;
};

/// Worst |p_current - (p_still + v_c t)| over the recorded track, and the two water tracks'
/// difference, for one RK4 step.
struct GalileanGap {
  double worst_m = 0, water_track_m = 0, travelled_m = 0;
};

GalileanGap galilean_gap(const Vector3& vc, double step_s) {
  Model still = testing::simple_run();
  Model moving = testing::simple_run(std::make_shared<Uniform>(vc));
  still.settings.duration_s = moving.settings.duration_s = 900.0;
  still.settings.step_s = moving.settings.step_s = step_s;
  still.finalize();
  moving.finalize();
  Data a, b;
  run(still, a);
  run(moving, b);
  EXPECT_FALSE(a.failed()) << sim::end_code_name(a.end.code);
  EXPECT_FALSE(b.failed()) << sim::end_code_name(b.end.code);
  EXPECT_EQ(a.rows.size(), b.rows.size());
  GalileanGap g;
  const std::size_t n = a.columns.size(), rows = std::min(a.rows.size(), b.rows.size()) / n;
  EXPECT_GT(rows, 800u);
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = a.rows[i * n];
    for (int k = 0; k < 3; ++k) {
      const double pa = a.rows[i * n + 1 + k], pb = b.rows[i * n + 1 + k];
      g.worst_m = std::max(g.worst_m, std::abs(pb - (pa + vc[k] * t)));
    }
    g.travelled_m = std::max(g.travelled_m, std::hypot(a.rows[i * n + 1], a.rows[i * n + 2]));
  }
  g.water_track_m = (a.water_track_ned - b.water_track_ned).norm();
  return g;
}

TEST(Invariants, UniformCurrentAddsCurrentTimesTimeToTheTrack) {
  // Galilean invariance: the same yo-yo in still water and in a uniform current; the track
  // over ground in the current is the still-water track plus v_c t. The two runs integrate
  // different variables (nu over ground differs by R^T v_c), so they differ by the RK4
  // truncation error: the gap must vanish as h^4 (a modelling error would not), and be
  // below 1e-6 m at h = 0.0625 s. (Measured: 3.2e-5, 1.8e-6, 1.1e-7, 6.8e-9 m at h = 0.25,
  // 0.125, 0.0625, 0.03125 s: x16 per halving.)
  const Vector3 vc(0.25, -0.4, 0.0);
  const GalileanGap coarse = galilean_gap(vc, 0.125), fine = galilean_gap(vc, 0.0625);
  std::printf("max |p_current - (p_still + v_c t)| = %.3g m at h = 0.125 s, %.3g m at 0.0625 s\n",
              coarse.worst_m, fine.worst_m);
  EXPECT_LT(fine.worst_m, 1e-6);
  EXPECT_GT(coarse.worst_m / fine.worst_m, 12.0);  // fourth order: 16
  EXPECT_GT(fine.travelled_m, 50.0);               // the glider did glide
  // And the track through the water is the same in both runs.
  EXPECT_LT(fine.water_track_m, 1e-6);
}

TEST(Integrators, Dopri5AgreesWithRk4) {
  Model r = testing::simple_run(), p = testing::simple_run();
  r.settings.duration_s = p.settings.duration_s = 300.0;
  r.settings.step_s = 0.05;
  p.settings.integrator = IntegratorKind::dopri5;
  p.settings.step_s = 1.0;
  r.finalize();
  p.finalize();
  Data a, b;
  run(r, a);
  run(p, b);
  ASSERT_FALSE(b.failed()) << sim::end_code_name(b.end.code);
  const double diff = (dynamics::position(a.x) - dynamics::position(b.x)).norm();
  std::printf("rk4 vs dopri5 after 300 s: %.3g m; steps %ld vs %ld\n", diff, a.steps, b.steps);
  EXPECT_LT(diff, 1e-3);
  EXPECT_LT(b.steps, a.steps);  // the adaptive integrator took larger steps
}

}  // namespace
}  // namespace glidekit::sim
