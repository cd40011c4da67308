// Benchmarks of the dynamics and the simulator on the default run (east-sea-60kg, prestero,
// east-sea-summer): one right-hand-side evaluation, one RK4 step, one yo-yo cycle, a 30-day
// mission at the default step, a simulated day per integrator against RK4 at h = 0.05 s.
// Results: docs/performance.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/sim/simulator.hpp"

namespace {

using namespace glidekit;

const io::SimRun& default_run() {
  static const io::SimRun r = [] {
    io::SimRun run = io::read_sim_run(io::load_run(std::nullopt));
    run.model.settings.record = false;
    return run;
  }();
  return r;
}

/// slocum-like (lift-drag) in east-sea-summer, 10-200 m at 26 deg: the whole-run benchmarks also
/// fly it, for the other hydrodynamic model.
const io::SimRun& slocum_run() {
  static const io::SimRun r = [] {
    io::SimRun run = io::read_sim_run(io::load_run_text(
        "vehicle: {builtin: slocum-like}\nocean: {builtin: east-sea-summer}\n"
        "mission: {yoyo: {dive_depth_m: 200, climb_depth_m: 10, pitch_deg: 26, cycles: 1}}\n",
        "<bench>"));
    run.model.settings.record = false;
    return run;
  }();
  return r;
}

/// slocum-g2 (lift-drag, calibrated on a real Slocum record) in east-sea-summer on the default
/// mission, re-ballasted for ocean water as its file gives (tests/cli/test_flight_3d.cpp).
const io::SimRun& slocum_g2_run() {
  static const io::SimRun r = [] {
    io::SimRun run = io::read_sim_run(io::load_run_text(
        "vehicle: {builtin: slocum-g2}\nocean: {builtin: east-sea-summer}\n"
        "mission: {builtin: default}\n",
        "<bench>", {"vehicle.hull.displaced_volume_m3=0.06830", "mission.yoyo.cycles=1"}));
    run.model.settings.record = false;
    return run;
  }();
  return r;
}

/// Benchmark argument 0: the default run (east-sea-60kg, prestero); 1: slocum-like (lift-drag);
/// 2: slocum-g2 (lift-drag).
const sim::Model& model_for(benchmark::State& st) {
  switch (st.range(0)) {
    case 1:
      st.SetLabel("slocum-like");
      return slocum_run().model;
    case 2:
      st.SetLabel("slocum-g2");
      return slocum_g2_run().model;
    default:
      st.SetLabel("east-sea-60kg");
      return default_run().model;
  }
}

/// A state in mid-dive, after 300 s of the run.
sim::Data mid_dive(const sim::Model& m) {
  sim::Data d;
  sim::init(m, d);
  while (d.t_s < 300 && sim::tick(m, d)) {
  }
  return d;
}

void BM_Rhs(benchmark::State& st) {
  const sim::Model& m = model_for(st);
  sim::Data d = mid_dive(m);
  const dynamics::Inputs u = sim::inputs_at(m, d, d.t_s);
  dynamics::StateVector xdot;
  for (auto _ : st) {
    dynamics::rhs(m.dyn, d.dyn, d.t_s, d.x, u, xdot);
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Rhs)->Arg(0)->Arg(1)->Arg(2);

/// BM_Rhs with the mass-matrix cache invalidated before every evaluation: the moving mass
/// moving, or the code before the cache (r_g, I_b, M_RB and the block solve at each call).
void BM_RhsNoMassCache(benchmark::State& st) {
  const sim::Model& m = model_for(st);
  sim::Data d = mid_dive(m);
  const dynamics::Inputs u = sim::inputs_at(m, d, d.t_s);
  dynamics::StateVector xdot;
  for (auto _ : st) {
    d.dyn.mass_cache.model = nullptr;
    dynamics::rhs(m.dyn, d.dyn, d.t_s, d.x, u, xdot);
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_RhsNoMassCache)->Arg(0)->Arg(1)->Arg(2);

void BM_Rk4Step(benchmark::State& st) {
  const sim::Model& m = model_for(st);
  sim::Data d = mid_dive(m);
  const dynamics::StateVector x0 = d.x;
  auto f = [&m, &d](double t, const dynamics::StateVector& x, dynamics::StateVector& xdot) {
    dynamics::rhs(m.dyn, d.dyn, t, x, sim::inputs_at(m, d, t), xdot);
  };
  for (auto _ : st) {
    d.x = x0;
    sim::rk4_step(f, d.t_s, d.x, m.settings.step_s, d.rk4);
    benchmark::DoNotOptimize(d.x.data());
  }
}
BENCHMARK(BM_Rk4Step)->Arg(0)->Arg(1)->Arg(2);

void BM_YoyoCycle(benchmark::State& st) {
  sim::Model m = model_for(st);
  m.control.yoyo.cycles = 1;
  for (auto _ : st) {
    sim::Data d;
    sim::run(m, d);
    benchmark::DoNotOptimize(d.x.data());
    st.counters["sim_s"] = d.t_s;
    st.counters["cycles"] = static_cast<double>(d.cycles.size());
  }
}
BENCHMARK(BM_YoyoCycle)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// A mission of range(1) days (1, 10, 30), unlimited cycles, no recording. Counters: the
/// cycles, RK4 steps, simulated days, and the share of right-hand-side evaluations that solved
/// with the cached mass-matrix factorisation (the moving mass standing still) and how many
/// factorisations were built.
void BM_Mission(benchmark::State& st) {
  sim::Model m = model_for(st);
  m.control.yoyo.cycles = 0;  // unlimited
  m.settings.duration_s = static_cast<double>(st.range(1)) * 86400.0;
  // The whole 30 days: east-sea-60kg's battery lasts 28 days, so give it twice the pack.
  m.actuators.battery.capacity_j *= 2;
  for (auto _ : st) {
    sim::Data d;
    sim::run(m, d);
    benchmark::DoNotOptimize(d.x.data());
    st.counters["cycles"] = static_cast<double>(d.cycles.size());
    st.counters["steps"] = static_cast<double>(d.steps);
    st.counters["sim_days"] = d.t_s / 86400.0;
    st.counters["factorisations"] = static_cast<double>(d.dyn.mass_cache.factorisations);
  }
}
BENCHMARK(BM_Mission)
    ->ArgsProduct({{0, 1, 2}, {1, 10, 30}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

/// Cycles 2-4 of a flight of `m` with RK4 at h = 0.05 s: the reference of issue 16 item 1's
/// accuracy check (distance, energy per cycle and cycle time within 0.1 %).
std::vector<sim::CycleRecord> reference_cycles(const sim::Model& base) {
  sim::Model m = base;
  m.control.yoyo.cycles = 4;
  m.settings.duration_s.reset();
  m.settings.step_s = 0.05;
  m.settings.step_auto = false;
  m.settings.integrator = sim::IntegratorKind::rk4;
  m.finalize();
  sim::Data d;
  sim::run(m, d);
  return d.cycles;
}

/// One simulated day (unlimited cycles, no recording) per vehicle (range(0)) with RK4 at its
/// default step (range(1) = 0) or the adaptive Dormand-Prince 5(4) of sim/integrator.hpp
/// (range(1) = 1: abs_tol 1e-7, rel_tol 1e-6, steps up to 10 s, none across a tick). Counters:
/// steps per tick, and worst_cycle_diff, the largest relative difference of cycles 2-4's
/// distance through the water, energy or duration from the RK4 h = 0.05 s reference.
void BM_DayIntegrator(benchmark::State& st) {
  sim::Model m = model_for(st);
  static std::vector<sim::CycleRecord> refs[3];
  std::vector<sim::CycleRecord>& ref = refs[st.range(0)];
  if (ref.empty()) ref = reference_cycles(m);
  m.control.yoyo.cycles = 0;  // unlimited
  m.settings.duration_s = 86400.0;
  m.actuators.battery.capacity_j *= 2;
  if (st.range(1) == 1) {
    m.settings.integrator = sim::IntegratorKind::dopri5;
    m.settings.abs_tol = 1e-7;
    m.settings.rel_tol = 1e-6;
    m.settings.step_s = 10.0;
    m.settings.step_auto = false;
    m.finalize();
  }
  for (auto _ : st) {
    sim::Data d;
    sim::run(m, d);
    benchmark::DoNotOptimize(d.x.data());
    double worst = 0;
    for (std::size_t k = 1; k < ref.size() && k < d.cycles.size(); ++k) {
      const sim::CycleRecord &a = d.cycles[k], &b = ref[k];
      worst =
          std::max({worst, std::abs(a.distance_through_water_m / b.distance_through_water_m - 1),
                    std::abs(a.energy_j_total() / b.energy_j_total() - 1),
                    std::abs(a.duration_s() / b.duration_s() - 1)});
    }
    st.counters["sim_days"] = d.t_s / 86400.0;
    st.counters["steps_per_tick"] = static_cast<double>(d.steps) / static_cast<double>(d.ticks);
    st.counters["worst_cycle_diff"] = worst;
  }
}
BENCHMARK(BM_DayIntegrator)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

/// The share of right-hand-side evaluations in one yo-yo cycle that used the cached
/// factorisation (the moving mass did not move since the previous evaluation).
void BM_MassCacheHits(benchmark::State& st) {
  const sim::Model& m = model_for(st);
  long long hits = 0, evals = 0;
  for (auto _ : st) {
    sim::Data d;
    sim::init(m, d);
    hits = evals = 0;
    while (sim::tick(m, d)) {
      // One evaluation at the tick's state tells whether the cache is in use there.
      ++evals;
      hits += d.dyn.mass_factored ? 1 : 0;
    }
  }
  st.counters["ticks_on_cache"] =
      evals > 0 ? static_cast<double>(hits) / static_cast<double>(evals) : 0.0;
}
BENCHMARK(BM_MassCacheHits)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
