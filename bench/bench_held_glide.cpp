// What limits an integrator's step over a held glide: 300 s of a steady dive through 100 m
// with every input held (no controller tick, no actuator moving), from the state the 6-DOF
// run reaches there. Explicit dopri5 against Boost.Odeint's implicit rosenbrock4 (a fresh
// Jacobian at every step), each at abs 1e-7 / rel 1e-6 (the tolerance a day's 0.1 % needs,
// docs/performance.md), both against RK4 at h = 0.05 s over the same span. The steps and the
// error are the point (issue 16 item 1: steps that span ticks); results in docs/performance.md.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "glidekit/actuators/motion.hpp"
#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/sim/simulator.hpp"
#include "held_glide_rosenbrock.hpp"

namespace glidekit::bench_held {
namespace {

constexpr double kHeldSpanS = 300.0;
constexpr double kHeldTol = 1e-7;
using HeldState = std::array<double, dynamics::kStateSize>;

/// The model, the inputs and the state at the first tick past 100 m in the first dive with
/// every actuator at rest; its dynamics data (the mass-matrix cache) is the span's own.
struct HeldGlide {
  sim::Model model;
  dynamics::Inputs u;
  dynamics::Data dyn;
  HeldState x0{};
  double t0_s = 0;
  HeldState x_ref{};                    // RK4, h = 0.05 s, at t0 + 300 s
  double path_m = 0;                    // |x_ref - x0| (position)
  double max_abs_eigenvalue_per_s = 0;  // of the Jacobian at x0 (central differences)
};

void held_f(void* ctx, const double* x, double* x_dot) {
  auto* h = static_cast<HeldGlide*>(ctx);
  const dynamics::StateVector X = Eigen::Map<const dynamics::StateVector>(x);
  dynamics::StateVector Xd;
  dynamics::rhs(h->model.dyn, h->dyn, h->t0_s, X, h->u, Xd);
  Eigen::Map<dynamics::StateVector> out(x_dot);
  out = Xd;
}

bool held_at_rest(const sim::Data& d) {
  const double t = d.t_s;
  return !actuators::moving_at(d.act.engine.motion, t) &&
         !actuators::moving_at(d.act.moving_mass.x, t) &&
         !actuators::moving_at(d.act.moving_mass.roll, t) &&
         !actuators::moving_at(d.act.rudder.angle, t);
}

HeldGlide& held_glide(int vehicle) {
  static std::vector<HeldGlide> cache = [] {
    const std::array<std::string, 3> runs = {
        "vehicle: {builtin: east-sea-60kg}\nocean: {builtin: east-sea-summer}\n"
        "mission: {builtin: default}\n",
        "vehicle: {builtin: slocum-like}\nocean: {builtin: east-sea-summer}\n"
        "mission: {yoyo: {dive_depth_m: 200, climb_depth_m: 10, pitch_deg: 26}}\n",
        "vehicle: {builtin: slocum-g2}\nocean: {builtin: east-sea-summer}\n"
        "mission: {builtin: default}\n"};
    std::vector<HeldGlide> out(3);
    for (int v = 0; v < 3; ++v) {
      // At heading 045, so the lateral states are not zero by symmetry; slocum-g2
      // re-ballasted for ocean water as its file gives (tests/cli/test_flight_3d.cpp).
      std::vector<std::string> sets = {"mission.heading_deg=45", "mission.yoyo.cycles=1"};
      if (v == 2) sets.push_back("vehicle.hull.displaced_volume_m3=0.06830");
      io::SimRun run = io::read_sim_run(io::load_run_text(runs[v], "<bench>", sets));
      HeldGlide& h = out[v];
      h.model = run.model;
      h.model.settings.record = false;
      h.model.finalize();
      sim::Data d;
      sim::init(h.model, d);
      while (sim::tick(h.model, d) && !(d.x[2] >= 100.0 && held_at_rest(d))) {
      }
      h.u = sim::inputs_at(h.model, d, d.t_s);
      h.dyn = d.dyn;
      h.t0_s = d.t_s;
      Eigen::Map<dynamics::StateVector>(h.x0.data()) = d.x;
      h.x_ref = h.x0;
      boost::numeric::odeint::runge_kutta4<HeldState> rk4;
      auto f = [&h](const HeldState& x, HeldState& xd, double) { held_f(&h, x.data(), xd.data()); };
      const int n = static_cast<int>(std::lround(kHeldSpanS / 0.05));
      for (int k = 0; k < n; ++k) rk4.do_step(f, h.x_ref, h.t0_s + 0.05 * k, 0.05);
      Eigen::Matrix<double, dynamics::kStateSize, dynamics::kStateSize> J;
      for (int j = 0; j < dynamics::kStateSize; ++j) {
        HeldState a = h.x0, b = h.x0, fa{}, fb{};
        const double e = 1e-6 * std::max(1.0, std::abs(h.x0[j]));
        a[j] += e;
        b[j] -= e;
        held_f(&h, a.data(), fa.data());
        held_f(&h, b.data(), fb.data());
        for (int i = 0; i < dynamics::kStateSize; ++i) J(i, j) = (fa[i] - fb[i]) / (2 * e);
      }
      h.max_abs_eigenvalue_per_s = J.eigenvalues().cwiseAbs().maxCoeff();
      h.path_m = std::hypot(h.x_ref[0] - h.x0[0], h.x_ref[1] - h.x0[1], h.x_ref[2] - h.x0[2]);
    }
    return out;
  }();
  return cache[static_cast<std::size_t>(vehicle)];
}

double held_error(const HeldGlide& h, const HeldState& x) {
  return std::hypot(x[0] - h.x_ref[0], x[1] - h.x_ref[1], x[2] - h.x_ref[2]) / h.path_m;
}

/// Argument 0: vehicle (0 east-sea-60kg, 1 slocum-like, 2 slocum-g2); argument 1: 0 dopri5,
/// 1 rosenbrock4. One iteration is the 300 s span.
void BM_HeldGlide(benchmark::State& st) {
  HeldGlide& h = held_glide(static_cast<int>(st.range(0)));
  HeldCount c;
  HeldState x{};
  for (auto _ : st) {
    x = h.x0;
    c = HeldCount{};
    if (st.range(1) == 0) {
      namespace ode = boost::numeric::odeint;
      double t_prev = h.t0_s;
      auto f = [&h, &c](const HeldState& y, HeldState& yd, double) {
        held_f(&h, y.data(), yd.data());
        ++c.rhs;
      };
      c.steps = static_cast<long>(ode::integrate_adaptive(
          ode::make_controlled<ode::runge_kutta_dopri5<HeldState>>(kHeldTol, 10 * kHeldTol), f, x,
          h.t0_s, h.t0_s + kHeldSpanS, 1.0, [&](const HeldState&, double t) {
            c.max_step_s = std::max(c.max_step_s, t - t_prev);
            t_prev = t;
          }));
    } else {
      c = rosenbrock4_held(held_f, &h, x.data(), h.t0_s, h.t0_s + kHeldSpanS, kHeldTol);
    }
    benchmark::DoNotOptimize(x.data());
  }
  st.counters["steps"] = static_cast<double>(c.steps);
  st.counters["mean_step_s"] = kHeldSpanS / static_cast<double>(std::max(c.steps, 1L));
  st.counters["max_step_s"] = c.max_step_s;
  st.counters["rhs_per_s"] = static_cast<double>(c.rhs) / kHeldSpanS;
  st.counters["rel_error_vs_rk4"] = held_error(h, x);
  st.counters["max_abs_eigenvalue_per_s"] = h.max_abs_eigenvalue_per_s;
  st.SetLabel(st.range(0) == 0 ? "east-sea-60kg" : st.range(0) == 1 ? "slocum-like" : "slocum-g2");
}
BENCHMARK(BM_HeldGlide)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMicrosecond);

/// The runs of consecutive ticks over which every input holds (the spans a tick-spanning
/// integrator could take), over cycles 2-3 of the same flights at heading 045. Argument 0:
/// vehicle; argument 1: the heading deadband, degrees (mission.heading_control.deadband_deg;
/// 0 is the default). A tick holds when the inputs at its end equal those at the previous
/// tick's end, bit for bit, and no actuator was moving at the previous tick's end.
void BM_HeldTickRuns(benchmark::State& st) {
  sim::Model m = held_glide(static_cast<int>(st.range(0))).model;
  m.control.yoyo.cycles = 3;
  m.control.heading.deadband_rad = static_cast<double>(st.range(1)) * kDegToRad;
  m.finalize();
  long ticks = 0, held = 0, runs = 0, longest = 0, in_60 = 0;
  for (auto _ : st) {
    sim::Data d;
    sim::init(m, d);
    dynamics::Inputs prev{};
    bool have_prev = false, moving_prev = true;
    long cur = 0;
    ticks = held = runs = longest = in_60 = 0;
    auto close_run = [&] {
      if (cur == 0) return;
      ++runs;
      longest = std::max(longest, cur);
      if (cur >= 60) in_60 += cur;
      cur = 0;
    };
    while (sim::tick(m, d)) {
      const dynamics::Inputs u = sim::inputs_at(m, d, d.t_s);
      if (have_prev && !d.cycles.empty()) {  // from the second cycle on
        ++ticks;
        const bool same = u.engine_volume_m3 == prev.engine_volume_m3 &&
                          u.moving_mass_x_m == prev.moving_mass_x_m &&
                          u.moving_mass_roll_rad == prev.moving_mass_roll_rad &&
                          u.rudder_rad == prev.rudder_rad && u.thrust_n == prev.thrust_n;
        if (same && !moving_prev) {
          ++held;
          ++cur;
        } else {
          close_run();
        }
      }
      const double t = d.t_s;
      moving_prev = actuators::moving_at(d.act.engine.motion, t) ||
                    actuators::moving_at(d.act.moving_mass.x, t) ||
                    actuators::moving_at(d.act.moving_mass.roll, t) ||
                    actuators::moving_at(d.act.rudder.angle, t);
      prev = u;
      have_prev = true;
    }
    close_run();
  }
  const auto share = [&](long n) {
    return ticks > 0 ? static_cast<double>(n) / static_cast<double>(ticks) : 0.0;
  };
  st.counters["ticks"] = static_cast<double>(ticks);
  st.counters["held_share"] = share(held);
  st.counters["runs"] = static_cast<double>(runs);
  st.counters["mean_run_ticks"] =
      runs > 0 ? static_cast<double>(held) / static_cast<double>(runs) : 0.0;
  st.counters["longest_run_ticks"] = static_cast<double>(longest);
  st.counters["share_in_runs_ge_60"] = share(in_60);
  st.SetLabel(st.range(0) == 0 ? "east-sea-60kg" : st.range(0) == 1 ? "slocum-like" : "slocum-g2");
}
BENCHMARK(BM_HeldTickRuns)
    ->ArgsProduct({{0, 1, 2}, {0, 2}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace glidekit::bench_held
