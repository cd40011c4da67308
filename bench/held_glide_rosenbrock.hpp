// Boost.Odeint's rosenbrock4 over a held glide (bench_held_glide.cpp), behind a C interface:
// Boost 1.74's ublas, the storage rosenbrock4 works on, does not compile as C++20, so the one
// file that instantiates it (held_glide_rosenbrock.cpp) is C++17 and this header includes
// nothing of glidekit.
#pragma once

namespace glidekit::bench_held {

/// x_dot = f(x) for the 13 states, the inputs held (autonomous over the span).
using HeldRhs = void (*)(void* ctx, const double* x, double* x_dot);

struct HeldCount {
  long steps = 0;         // accepted steps
  long rhs = 0;           // right-hand sides, the Jacobians' included
  double max_step_s = 0;  // the longest accepted step
};

/// Integrates x (13 doubles, in place) over [t0, t1] with rosenbrock4 in its dense-output
/// controller at abs_tol (rel_tol = 10 abs_tol), the Jacobian by central differences at every
/// step (Odeint's controller takes it at each step attempt; Hairer & Wanner 1996, sec. IV.7:
/// the method's order assumes the exact Jacobian).
HeldCount rosenbrock4_held(HeldRhs f, void* ctx, double* x, double t0, double t1, double abs_tol);

}  // namespace glidekit::bench_held
