// rosenbrock4 over a held glide (held_glide_rosenbrock.hpp). C++17: see the header.
#include "held_glide_rosenbrock.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <utility>

namespace glidekit::bench_held {

HeldCount rosenbrock4_held(HeldRhs f, void* ctx, double* x, double t0, double t1, double abs_tol) {
  namespace ode = boost::numeric::odeint;
  using Vec = boost::numeric::ublas::vector<double>;
  using Mat = boost::numeric::ublas::matrix<double>;
  constexpr int n = 13;
  HeldCount c;
  Vec s(n);
  for (int i = 0; i < n; ++i) s[i] = x[i];
  auto sys = [&](const Vec& y, Vec& dy, double) {
    f(ctx, &y[0], &dy[0]);
    ++c.rhs;
  };
  // Central differences, step 1e-6 max(1, |y_j|): the held inputs make f autonomous, so
  // df/dt = 0.
  auto jac = [&](const Vec& y, Mat& J, double, Vec& dfdt) {
    Vec a(y), fa(n), fb(n);
    for (int j = 0; j < n; ++j) {
      const double e = 1e-6 * std::max(1.0, std::abs(y[j]));
      a[j] = y[j] + e;
      f(ctx, &a[0], &fa[0]);
      a[j] = y[j] - e;
      f(ctx, &a[0], &fb[0]);
      a[j] = y[j];
      for (int i = 0; i < n; ++i) J(i, j) = (fa[i] - fb[i]) / (2 * e);
    }
    c.rhs += 2 * n;
    for (int i = 0; i < n; ++i) dfdt[i] = 0;
  };
  double t_prev = t0;
  c.steps = static_cast<long>(ode::integrate_adaptive(
      ode::make_dense_output<ode::rosenbrock4<double>>(abs_tol, 10 * abs_tol),
      std::make_pair(sys, jac), s, t0, t1, 1.0, [&](const Vec&, double t) {
        c.max_step_s = std::max(c.max_step_s, t - t_prev);
        t_prev = t;
      }));
  for (int i = 0; i < n; ++i) x[i] = s[i];
  return c;
}

}  // namespace glidekit::bench_held
