#include "glidekit/analysis/buoyancy_budget.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>

#include "glidekit/core/error.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit::analysis {

namespace {

// The root of f in [lo, hi], where f(lo) < 0 <= f(hi) and f increases: TOMS 748 (Alefeld,
// Potra & Shi 1995, via Boost, as steady_glide.cpp), to an absolute tolerance; returns the end
// of the final bracket where f >= 0 (the smallest x found that reaches the target).
template <class F>
double first_reaching(F f, double lo, double hi, double tol) {
  std::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(
      f, lo, hi, f(lo), f(hi), [tol](double a, double b) { return std::abs(b - a) <= tol; },
      iterations);
  return f(r.first) >= 0 ? r.first : r.second;
}

}  // namespace

BudgetResult buoyancy_budget(const vehicle::Vehicle& v,
                             std::shared_ptr<const hydro::HydroModel> hydro,
                             const ocean::Ocean& ocean,
                             const actuators::BuoyancyEngineParams& engine,
                             const BudgetRequest& req) {
  if (!(req.deep_depth_m > req.shallow_depth_m) || req.shallow_depth_m < 0)
    throw RunError(fmt::format("buoyancy budget: the depth band {}-{} m is empty",
                               req.shallow_depth_m, req.deep_depth_m));
  if (!ocean.covers_depth(req.deep_depth_m))
    throw RunError(
        fmt::format("buoyancy budget: the ocean profile does not reach {} m", req.deep_depth_m));
  BudgetResult r;
  r.mass_kg = v.mass_kg();
  r.volume_m3 = v.displaced_volume_m3;

  // Neutral mass over the band, and its parts relative to the shallow inflection.
  const auto w1 = ocean.water_at(req.shallow_depth_m);
  const double V0 = v.displaced_volume_m3;
  double rho_min = w1.density_kg_m3, rho_max = w1.density_kg_m3;
  double mn_min = 0, mn_max = 0, mn1 = 0, max_dev = 0;
  const int n = std::max(
      1, static_cast<int>(std::ceil((req.deep_depth_m - req.shallow_depth_m) / req.depth_step_m)));
  for (int i = 0; i <= n; ++i) {
    const double z = req.shallow_depth_m + (req.deep_depth_m - req.shallow_depth_m) * i / n;
    const auto w = ocean.water_at(z);
    BudgetLevel L;
    L.depth_m = z;
    L.pressure_dbar = w.pressure_dbar;
    L.temperature_c = w.temperature_c;
    L.density_kg_m3 = w.density_kg_m3;
    L.neutral_mass_kg =
        w.density_kg_m3 * vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
    L.seawater_part_kg = V0 * (w.density_kg_m3 - w1.density_kg_m3);
    L.compression_part_kg = -w.density_kg_m3 * V0 * v.hull_compressibility_per_dbar *
                            (w.pressure_dbar - w1.pressure_dbar);
    L.thermal_part_kg =
        w.density_kg_m3 * V0 * v.thermal_expansion_per_c * (w.temperature_c - w1.temperature_c);
    if (i == 0) {
      mn1 = mn_min = mn_max = L.neutral_mass_kg;
    }
    mn_min = std::min(mn_min, L.neutral_mass_kg);
    mn_max = std::max(mn_max, L.neutral_mass_kg);
    max_dev = std::max(max_dev, std::abs(L.neutral_mass_kg - mn1));
    rho_min = std::min(rho_min, w.density_kg_m3);
    rho_max = std::max(rho_max, w.density_kg_m3);
    auto extreme = [](double& acc, double x) {
      if (std::abs(x) > std::abs(acc)) acc = x;
    };
    extreme(r.seawater_part_kg, L.seawater_part_kg);
    extreme(r.compression_part_kg, L.compression_part_kg);
    extreme(r.thermal_part_kg, L.thermal_part_kg);
    r.levels.push_back(L);
  }
  r.density_range_kg_m3 = rho_max - rho_min;
  r.neutral_mass_range_kg = mn_max - mn_min;

  // Control margin: the net mass for the minimum useful horizontal speed at the mission pitch.
  const ocean::WaterProperties w0 = ocean.water_at(0.0);
  const double rho0 = w0.density_kg_m3;
  const SteadyGlide glide(v, hydro, rho0,
                          ocean::kinematic_viscosity(w0.salinity_psu, w0.temperature_c, rho0));
  if (req.margin_kg) {
    r.margin_kg = *req.margin_kg;
    r.margin_source = "given";
  } else {
    // Horizontal speed grows monotonically with net mass at a fixed pitch: solve for m0.
    auto uh = [&](double m0) {
      const GlideSolution s = glide.from_net_mass_and_pitch(m0, -req.pitch_rad);
      return s.feasible ? s.horizontal_speed_m_s : -1.0;
    };
    // Bracket by doubling from 1 g; stop when the speed is reached or the glide becomes
    // infeasible (the moving mass cannot trim it).
    double lo = 1e-5, hi = 1e-3;
    while (hi < 0.2 * r.mass_kg && uh(hi) >= 0 && uh(hi) < req.min_horizontal_speed_m_s) {
      lo = hi;
      hi *= 2;
    }
    if (uh(hi) < req.min_horizontal_speed_m_s)
      throw RunError(fmt::format(
          "buoyancy budget: no trimmable steady glide at {:.1f} deg pitch reaches {} m/s "
          "horizontally",
          req.pitch_rad * kRadToDeg, req.min_horizontal_speed_m_s));
    const auto excess = [&](double m0) { return uh(m0) - req.min_horizontal_speed_m_s; };
    r.margin_kg = excess(lo) >= 0 ? lo : first_reaching(excess, lo, hi, 1e-9);
    r.margin_source = fmt::format("net mass for {:.2f} m/s horizontal speed at {:.0f} deg pitch",
                                  req.min_horizontal_speed_m_s, req.pitch_rad * kRadToDeg);
  }
  r.min_half_range_kg = 0.5 * r.neutral_mass_range_kg + r.margin_kg;
  r.min_half_range_surface_trim_kg = max_dev + r.margin_kg;

  // Candidates: what each half-range buys (speed) and costs (engine energy).
  r.target_speed_m_s = req.current_speed_m_s + req.speed_margin_m_s;
  std::vector<double> hs = req.candidate_half_range_kg;
  if (hs.empty())
    for (double pct : {0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0})
      hs.push_back(pct / 100 * r.mass_kg);
  std::sort(hs.begin(), hs.end());
  const auto w2 = ocean.water_at(req.deep_depth_m);
  for (double h : hs) {
    BudgetCandidate c;
    c.half_range_kg = h;
    c.half_range_m3 = h / rho0;
    const double effective = h - 0.5 * r.neutral_mass_range_kg;  // left for flight, worst point
    if (effective > 0) {
      const GlideSolution s = glide.max_horizontal_speed(effective);
      c.feasible = s.feasible;
      if (s.feasible) {
        c.best_glide_angle_deg = s.glide_angle_rad * kRadToDeg;
        c.horizontal_speed_m_s = s.horizontal_speed_m_s;
        c.cycle_distance_m =
            2.0 * (req.deep_depth_m - req.shallow_depth_m) / std::tan(std::abs(s.glide_angle_rad));
      }
    }
    // Pumping 2h/rho out at the deep inflection, returning it at the shallow one, at the
    // engine tables' rate and power (actuators/buoyancy_engine.hpp, [Seed] eqs. 6-7).
    const double dV = 2.0 * c.half_range_m3;
    c.pump_energy_per_cycle_j = actuators::pump_power(engine, w2.pressure_dbar) * dV /
                                engine.pump_rate_m3_s(w2.pressure_dbar);
    c.return_energy_per_cycle_j =
        engine.valve_power_w * dV / engine.return_rate_m3_s(w1.pressure_dbar);
    if (c.feasible && c.cycle_distance_m > 0)
      c.energy_per_km_j =
          (c.pump_energy_per_cycle_j + c.return_energy_per_cycle_j) / (c.cycle_distance_m / 1000);
    r.candidates.push_back(c);
  }

  // The maximum worth carrying: the smallest h whose best horizontal speed reaches the target
  // (speed rises monotonically with h), found by bisection between h_min and 20 % of the mass.
  auto best_speed = [&](double h) {
    const double effective = h - 0.5 * r.neutral_mass_range_kg;
    if (effective <= 0) return 0.0;
    const GlideSolution s = glide.max_horizontal_speed(effective);
    return s.feasible ? s.horizontal_speed_m_s : 0.0;
  };
  double lo = r.min_half_range_kg, hi = lo;
  while (hi < 0.2 * r.mass_kg && best_speed(hi) > 0 && best_speed(hi) < r.target_speed_m_s) {
    lo = hi;
    hi *= 1.5;
  }
  if (best_speed(hi) >= r.target_speed_m_s) {
    const auto excess = [&](double h) { return best_speed(h) - r.target_speed_m_s; };
    r.max_found = true;
    r.max_worth_half_range_kg = excess(lo) >= 0 ? lo : first_reaching(excess, lo, hi, 1e-7);
  }
  return r;
}

}  // namespace glidekit::analysis
