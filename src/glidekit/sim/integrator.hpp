// Integrators for x_dot = f(t, x) between two controller ticks (the step never crosses one).
//
// rk4_step:   classical fixed-step Runge-Kutta 4 (Fossen 2021, sec. B.1 style; Butcher table
//             of Kutta 1901), allocation-free, followed by quaternion renormalization.
// Dopri5:     adaptive Dormand-Prince 5(4) with error control, Boost.Odeint's
//             runge_kutta_dopri5 in a controlled stepper (absolute and relative tolerances);
//             integrate_to() advances from t to exactly t_end, the last step clipped to t_end.
// f is any callable f(double t, const StateVector& x, StateVector& x_dot).
#pragma once

#include <algorithm>
// Boost.Odeint copies its (fixed-size Eigen) stage buffers before first use: a false positive
// (reported as maybe- or as certainly uninitialized, depending on how GCC inlines the copy).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen_algebra.hpp>
#include <cmath>

#include "glidekit/core/error.hpp"
#include "glidekit/dynamics/state.hpp"

namespace glidekit::sim {

using dynamics::StateVector;

enum class IntegratorKind { rk4, dopri5 };

struct Rk4Scratch {
  StateVector k1 = StateVector::Zero(), k2 = StateVector::Zero(), k3 = StateVector::Zero(),
              k4 = StateVector::Zero(), xt = StateVector::Zero();
};

/// One RK4 step of size h from (t, x); x is replaced by x(t + h), quaternion renormalized.
template <class F>
void rk4_step(F& f, double t, StateVector& x, double h, Rk4Scratch& s) noexcept {
  f(t, x, s.k1);
  s.xt = x + (0.5 * h) * s.k1;
  f(t + 0.5 * h, s.xt, s.k2);
  s.xt = x + (0.5 * h) * s.k2;
  f(t + 0.5 * h, s.xt, s.k3);
  s.xt = x + h * s.k3;
  f(t + h, s.xt, s.k4);
  x += (h / 6.0) * (s.k1 + 2.0 * s.k2 + 2.0 * s.k3 + s.k4);
  dynamics::normalize_quaternion(x);
}

/// RK4 from t to t_end in equal steps no longer than h_max (the last tick may be shorter).
/// Returns the number of steps taken.
template <class F>
int rk4_integrate_to(F& f, double t, double t_end, StateVector& x, double h_max,
                     Rk4Scratch& s) noexcept {
  const double span = t_end - t;
  if (span <= 0) return 0;
  const int n = std::max(1, static_cast<int>(std::ceil(span / h_max - 1e-9)));
  const double h = span / n;
  for (int i = 0; i < n; ++i) rk4_step(f, t + i * h, x, h, s);
  return n;
}

/// Adaptive Dormand-Prince 5(4) (Boost.Odeint controlled runge_kutta_dopri5).
class Dopri5 {
 public:
  Dopri5(double abs_tol, double rel_tol, double h_max)
      : stepper_(boost::numeric::odeint::make_controlled(abs_tol, rel_tol, Base())),
        h_max_(h_max),
        h_(std::min(0.1, h_max)) {}

  /// Advance x from t to exactly t_end; returns the number of accepted steps. Throws
  /// RunError when the step size collapses (the error cannot be controlled).
  template <class F>
  int integrate_to(F& f, double t, double t_end, StateVector& x) {
    namespace odeint = boost::numeric::odeint;
    auto sys = [&f](const StateVector& xi, StateVector& dxdt, double ti) { f(ti, xi, dxdt); };
    stepper_.reset();  // inputs may have changed at the tick: no stale FSAL derivative
    int steps = 0;
    while (t < t_end) {
      double dt = std::min({h_, h_max_, t_end - t});
      const bool clipped = dt >= t_end - t;
      const double tried = dt;
      if (stepper_.try_step(sys, x, t, dt) == odeint::success) {
        ++steps;
        dynamics::normalize_quaternion(x);
        // Keep the proposed size unless it was only clipped to reach t_end.
        if (!clipped || dt > h_) h_ = dt;
        if (clipped) t = t_end;  // exactly on the tick
      } else {
        h_ = dt;
        if (dt < 1e-9 * std::max(1.0, std::abs(t)))
          throw RunError("the adaptive integrator's step size collapsed at t = " +
                         std::to_string(t) + " s (step " + std::to_string(tried) + " s).");
      }
    }
    return steps;
  }

 private:
  using Base =
      boost::numeric::odeint::runge_kutta_dopri5<StateVector, double, StateVector, double,
                                                 boost::numeric::odeint::vector_space_algebra>;
  using Controlled = boost::numeric::odeint::controlled_runge_kutta<Base>;
  Controlled stepper_;
  double h_max_;
  double h_;
};

}  // namespace glidekit::sim

#pragma GCC diagnostic pop
