// Stage: integration between two ticks, and the right-hand side at the tick (sim/stages.hpp).
#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/sim/simulator.hpp"
#include "glidekit/sim/stages.hpp"

namespace glidekit::sim {

void integrate(const Model& m, Data& d, double t1_s) {
  auto f = [&m, &d](double t, const dynamics::StateVector& x, dynamics::StateVector& xdot) {
    dynamics::rhs(m.dyn, d.dyn, t, x, inputs_at(m, d, t), xdot);
  };
  if (m.settings.integrator == IntegratorKind::rk4) {
    d.steps += rk4_integrate_to(f, d.t_s, t1_s, d.x, m.settings.step_s, d.rk4);
  } else {
    if (!d.dopri) d.dopri.emplace(m.settings.abs_tol, m.settings.rel_tol, m.settings.step_s);
    d.steps += d.dopri->integrate_to(f, d.t_s, t1_s, d.x);
  }
  d.t_s = t1_s;
}

void evaluate(const Model& m, Data& d) noexcept {
  dynamics::StateVector xdot;
  dynamics::rhs(m.dyn, d.dyn, d.t_s, d.x, inputs_at(m, d, d.t_s), xdot);
}

Vector3 water_velocity_ned(const dynamics::Data& dd) noexcept {
  return dd.R * dd.nu_r.head<3>();
}

}  // namespace glidekit::sim
