#include "glidekit/study/optimize.hpp"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <thread>

#include "glidekit/actuators/hotel.hpp"
#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/core/config_ranges.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/study/endurance.hpp"
#include "glidekit/study/evaluate.hpp"
#include "glidekit/study/inflection.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit::study {

namespace {

constexpr double kBig = 1e3;  // the constraint value of a candidate that cannot be evaluated
// engine_reverses of a candidate whose inflection flight fails before its turn: beyond any
// flown margin (a broach above the surface of ten inflection depths).
constexpr double kFlightFailed = 10.0;

bool metric_is_minimised(const std::string& m) {
  return m == "energy_per_km_j";
}

std::string fmt_value(double v) {
  return fmt::format("{:.17g}", v);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The section.
OptimizeSpec read_optimize_section(cfg::Reader& r) {
  OptimizeSpec s;
  std::vector<cfg::Reader> vars = r.list("variables");
  if (vars.empty()) r.fail("variables", "expected at least one design variable");
  for (cfg::Reader& v : vars) {
    DesignVariable d;
    d.key = v.string("key");
    d.where = v.mark_of("key").str();
    const auto dot = d.key.find('.');
    const std::string section = d.key.substr(0, dot);
    if (dot == std::string::npos ||
        std::none_of(std::begin(io::kSections), std::end(io::kSections),
                     [&](const io::SectionInfo& i) { return i.name == section; }))
      v.fail("key", fmt::format("'{}' is not a run key (section.key..., the --set syntax; "
                                "sections: vehicle, ocean, mission, simulation, output)",
                                d.key));
    d.min = v.number("min");
    d.max = v.number("max");
    if (!std::isfinite(d.min) || !std::isfinite(d.max))
      v.fail("min", "the bounds must be finite numbers");
    if (!(d.max > d.min)) v.fail("max", fmt::format("must be greater than min ({})", d.min));
    d.start = v.optional_number("start", cfg::range(d.min, d.max));
    for (const auto& other : s.variables)
      if (other.key == d.key) v.fail("key", fmt::format("'{}' is varied twice", d.key));
    s.variables.push_back(d);
  }
  {
    cfg::Reader o = r.section("objective");
    const bool has_max = o.has("maximize"), has_min = o.has("minimize");
    if (has_max == has_min)
      o.fail_here("expected exactly one of maximize: METRIC or minimize: METRIC");
    const char* key = has_max ? "maximize" : "minimize";
    s.objective = o.choice(key, objective_names());
    s.maximize = has_max;
    if (metric_is_minimised(s.objective) == s.maximize)
      o.fail(key, fmt::format("{} is to be {}", s.objective,
                              metric_is_minimised(s.objective) ? "minimized" : "maximized"));
  }
  // A head current up to 5 kn (the strongest western boundary currents).
  s.current_m_s = r.number_or("current_speed_kn", 0.0, cfg::range(0.0, 5.0)) * kKnot;
  if (auto c = r.optional_section("constraints")) {
    if (auto v = c->optional_number("min_speed_made_good_kn", cfg::range(0.0, 10.0)))
      s.min_speed_made_good_m_s = *v * kKnot;
    s.max_mass_kg = c->optional_number("max_mass_kg", cfg::range_open_low(0.0, 1e5));
    s.moving_mass_trims = c->boolean_or("moving_mass_trims", true);
    s.engine_reverses = c->boolean_or("engine_reverses", true);
    s.surface_clearance_m = c->number_or("surface_clearance_m", 1.0, cfg::range(0.0, 100.0));
    s.engine_covers_band = c->boolean_or("engine_covers_band", true);
  }
  if (auto t = r.optional_section("trim")) {
    if (t->has("depth_m") && t->has("launch_density_kg_m3"))
      t->fail("launch_density_kg_m3", "give either depth_m or launch_density_kg_m3, not both");
    if (auto z = t->optional_number("depth_m", cfg::range(0.0, cfg::kMaxOceanDepthM))) {
      s.trim_point = analysis::TrimPoint::depth;
      s.trim_depth_m = *z;
    }
    if (auto rho = t->optional_number("launch_density_kg_m3", cfg::range(950.0, 1100.0))) {
      s.trim_point = analysis::TrimPoint::launch;
      s.trim_launch_density_kg_m3 = *rho;
    }
  }
  if (auto g = r.optional_section("search")) {
    s.seed = static_cast<unsigned>(g->integer_or("seed", 1, 0, 4294967295LL));
    s.samples = static_cast<int>(g->integer_or("samples", 32, 1, 100000));
    s.local_starts = static_cast<int>(g->integer_or("local_starts", 3, 0, 1000));
    s.local_evaluations = static_cast<int>(g->integer_or("local_evaluations", 60, 1, 100000));
    s.xtol_rel = g->number_or("xtol_rel", 1e-4, cfg::range_open_low(0.0, 1.0));
  }
  if (auto v = r.optional_section("verify")) {
    s.verify = v->boolean_or("enabled", true);
    s.verify_cycles = v->integer_or("cycles", 2, 2, 1000);
    s.verify_fallbacks = static_cast<int>(v->integer_or("fallbacks", 3, 0, 100));
  }
  if (auto p = r.optional_section("pareto")) {
    s.pareto_samples = static_cast<int>(p->integer_or("samples", 128, 2, 100000));
    std::vector<cfg::Reader> fronts = p->list("fronts");
    for (cfg::Reader& f : fronts) {
      ParetoSpec ps;
      ps.x = f.choice("x", objective_names());
      ps.y = f.choice("y", objective_names());
      if (ps.x == ps.y) f.fail("y", "the two objectives of a front must differ");
      ps.current_m_s = f.number_or("current_speed_kn", 0.0, cfg::range(0.0, 5.0)) * kKnot;
      ps.name = f.string_or("name", fmt::format("{}-{}", ps.y, ps.x));
      s.pareto.push_back(ps);
    }
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Metrics.
nlohmann::json cycle_metrics(const CycleFigures& f, double c) {
  const double U = f.horizontal_speed_m_s;
  const double Ug = U - c;
  const double endurance_s = f.usable_battery_j * f.cycle_duration_s / f.energy_per_cycle_j;
  nlohmann::json j;
  j["horizontal_speed_m_s"] = U;
  j["speed_made_good_m_s"] = Ug;
  j["speed_made_good_kn"] = Ug / kKnot;
  j["current_speed_kn"] = c / kKnot;
  j["endurance_days"] = endurance_s / 86400.0;
  j["range_km"] = std::max(0.0, Ug) * endurance_s / 1000.0;
  // No progress against the current: an energy per km larger than any (never a NaN or inf).
  j["energy_per_km_j"] =
      Ug > 1e-6 ? f.energy_per_cycle_j / (Ug * f.cycle_duration_s / 1000.0) : 1e12;
  j["cycle_duration_s"] = f.cycle_duration_s;
  j["energy_per_cycle_j"] = f.energy_per_cycle_j;
  j["dive_speed_m_s"] = f.dive_speed_m_s;
  j["climb_speed_m_s"] = f.climb_speed_m_s;
  j["dive_vertical_speed_m_s"] = f.dive_vertical_speed_m_s;
  j["climb_vertical_speed_m_s"] = f.climb_vertical_speed_m_s;
  j["mass_kg"] = f.mass_kg;
  return j;
}

std::vector<std::string> candidate_sets(const OptimizeSpec& spec, const std::vector<double>& x,
                                        const std::optional<analysis::TrimResult>& trim) {
  std::vector<std::string> sets;
  for (std::size_t i = 0; i < spec.variables.size(); ++i)
    sets.push_back(fmt::format("{}={}", spec.variables[i].key, fmt_value(x[i])));
  if (trim) {
    sets.push_back(fmt::format("vehicle.ballast.mass_kg={}", fmt_value(trim->ballast_mass_kg)));
    sets.push_back(fmt::format("vehicle.ballast.position_m=[{}, {}, {}]",
                               fmt_value(trim->ballast_station_m), fmt_value(trim->ballast_y_m),
                               fmt_value(trim->ballast_z_m)));
  }
  return sets;
}

namespace {

io::RunTree with_sets(const io::RunTree& base, const std::vector<std::string>& sets) {
  cfg::Node root = base.root();
  for (const auto& s : sets) io::apply_set(root, s);
  return io::RunTree(std::move(root));
}

std::optional<double> depth_rating(const io::RunTree& t) {
  const cfg::Node* v = t.root().find("vehicle");
  const cfg::Node* r = v && v->is_map() ? v->find("depth_rating_m") : nullptr;
  if (!r || !r->is_scalar()) return std::nullopt;
  return cfg::parse_number(r->text());
}

analysis::TrimRequest trim_request(const OptimizeSpec& spec, const sim::Model& m) {
  analysis::TrimRequest q;
  q.point = spec.trim_point;
  q.depth_m = spec.trim_depth_m;
  q.launch_density_kg_m3 = spec.trim_launch_density_kg_m3;
  q.shallow_depth_m = m.control.yoyo.climb_depth_m;
  q.deep_depth_m = m.control.yoyo.dive_depth_m;
  q.pitch_rad = m.control.yoyo.pitch_rad;
  q.engine_range_m3 = m.vehicle->buoyancy_engine.range_m3;
  return q;
}

}  // namespace

Evaluation evaluate_candidate(const io::RunTree& base, const OptimizeSpec& spec,
                              const std::vector<double>& x) {
  Evaluation e;
  e.x = x;
  const auto fail_all = [&](std::string why) {
    e.reason = std::move(why);
    e.g.clear();
    for (const char* n : {"evaluated"}) e.g.emplace_back(n, kBig);
    return e;
  };
  try {
    const io::RunTree t = with_sets(base, candidate_sets(spec, x, std::nullopt));
    // Without the optimisation sections' keys the run is what `glidekit simulate` reads.
    const io::SimRun run = io::read_sim_run(t);
    const sim::Model& m = run.model;
    const vehicle::Vehicle& v0 = *m.vehicle;
    const control::YoyoParams& y = m.control.yoyo;
    e.trim = analysis::trim(v0, m.hydro, *m.ocean, trim_request(spec, m));
    if (!e.trim.feasible) return fail_all("trim: " + e.trim.reason);
    vehicle::Vehicle v = analysis::trimmed_vehicle(v0, e.trim);
    // The moving mass's travel, unbounded for the solve (its need is the constraint).
    const vehicle::MovingMass travel = v.moving_mass;
    v.moving_mass.x_min_m -= 10.0;
    v.moving_mass.x_max_m += 10.0;
    const double z1 = y.climb_depth_m, z2 = y.dive_depth_m, zm = 0.5 * (z1 + z2);
    const ocean::WaterProperties wm = m.ocean->water_at(zm);
    const ocean::WaterProperties w1 = m.ocean->water_at(z1);
    const ocean::WaterProperties w2 = m.ocean->water_at(z2);
    const double rho = wm.density_kg_m3;
    const double mn = rho * vehicle::hull_volume_m3(v, wm.pressure_dbar, wm.temperature_c);
    const double E = y.engine_volume_m3;
    const analysis::SteadyGlide glide(
        v, m.hydro, rho, ocean::kinematic_viscosity(wm.salinity_psu, wm.temperature_c, rho));
    const analysis::GlideSolution dive =
        glide.from_net_mass_and_pitch(e.trim.mass_kg - mn + rho * E, -y.pitch_rad);
    const analysis::GlideSolution climb =
        glide.from_net_mass_and_pitch(e.trim.mass_kg - mn - rho * E, y.pitch_rad);
    if (!dive.feasible) return fail_all("dive: " + dive.reason);
    if (!climb.feasible) return fail_all("climb: " + climb.reason);
    const double wd = std::abs(dive.vertical_speed_m_s), wc = std::abs(climb.vertical_speed_m_s);
    if (!(wd > 1e-6) || !(wc > 1e-6)) return fail_all("no vertical speed");
    CycleFigures& f = e.figures;
    const double dz = z2 - z1;
    const double td = dz / wd, tc = dz / wc;
    const actuators::ActuatorParams& a = m.actuators;
    f.cycle_duration_s = td + tc;
    f.horizontal_speed_m_s =
        (dive.horizontal_speed_m_s * td + climb.horizontal_speed_m_s * tc) / f.cycle_duration_s;
    f.dive_speed_m_s = dive.speed_m_s;
    f.climb_speed_m_s = climb.speed_m_s;
    f.dive_vertical_speed_m_s = dive.vertical_speed_m_s;
    f.climb_vertical_speed_m_s = climb.vertical_speed_m_s;
    const double q_pump = a.engine.pump_rate_m3_s(w2.pressure_dbar);
    const double q_ret = a.engine.return_rate_m3_s(w1.pressure_dbar);
    f.energy_per_cycle_j = actuators::pump_power(a.engine, w2.pressure_dbar) * 2 * E / q_pump +
                           a.engine.valve_power_w * 2 * E / q_ret +
                           actuators::hotel_power_w(a.hotel, actuators::Phase::dive) * td +
                           actuators::hotel_power_w(a.hotel, actuators::Phase::climb) * tc;
    f.usable_battery_j = a.battery.usable_j();
    f.mass_kg = e.trim.mass_kg;
    e.metrics = cycle_metrics(f, spec.current_m_s);
    e.metrics["ballast_mass_kg"] = e.trim.ballast_mass_kg;
    e.metrics["ballast_station_m"] = e.trim.ballast_station_m;
    e.metrics["dive_moving_mass_x_m"] = dive.moving_mass_position_m.value_or(0.0);
    e.metrics["climb_moving_mass_x_m"] = climb.moving_mass_position_m.value_or(0.0);
    e.objective = e.metrics[spec.objective].get<double>();
    e.evaluated = true;

    // Constraints.
    const double Ug = e.metrics["speed_made_good_m_s"].get<double>();
    if (spec.min_speed_made_good_m_s)
      e.g.emplace_back("min_speed_made_good",
                       (*spec.min_speed_made_good_m_s - Ug) / *spec.min_speed_made_good_m_s);
    if (spec.max_mass_kg)
      e.g.emplace_back("max_mass", (f.mass_kg - *spec.max_mass_kg) / *spec.max_mass_kg);
    if (const auto rating = depth_rating(t))
      e.g.emplace_back("depth_rating", (z2 - *rating) / *rating);
    if (spec.moving_mass_trims && travel.mass_kg > 0) {
      const double span = std::max(travel.x_max_m - travel.x_min_m, 1e-6);
      double worst = -std::numeric_limits<double>::infinity();
      for (const auto* s : {&dive, &climb}) {
        const double xm = s->moving_mass_position_m.value_or(0.0);
        worst = std::max(worst, std::max(xm - travel.x_max_m, travel.x_min_m - xm) / span);
      }
      e.metrics["moving_mass_trims_steady_g"] = worst;
      // The inflections: the controller moves the mass towards the new pitch at once while the
      // engine still holds the old phase's volume for E / q (tens of seconds). The mass at its
      // stop must then turn the glider the new way against that volume's moment, which sits
      // at the engine (r_e, in the nose): the gravity-buoyancy moment at zero pitch
      // (steady_glide.hpp's M_gb at theta = 0, Leonard & Graver 2001, sec. IV),
      //   M0 = -g m x_g(x_stop) + rho g (V_d x_b + dV_old x_e),
      // nose-up (> 0) at the deep inflection (dV_old = -E, the mass aft at x_min) and nose-down
      // (< 0) at the shallow one (dV_old = +E, the mass forward at x_max); normalised by the
      // mass's authority from mid-travel, m_mm g (x_max - x_min) / 2.
      const vehicle::MovingMass& mm = v.moving_mass;
      const double authority = travel.mass_kg * kGravity * 0.5 * span;
      const auto moment_at_zero_pitch = [&](double x_mm, double dV, double rho_z) {
        const Vector3 rg =
            vehicle::center_of_gravity(v, vehicle::moving_mass_position(mm, x_mm, 0.0));
        return -kGravity * v.mass_kg() * rg.x() +
               rho_z * kGravity *
                   (v.displaced_volume_m3 * v.r_b_m.x() + dV * v.buoyancy_engine.r_m.x());
      };
      const double g_deep = -moment_at_zero_pitch(travel.x_min_m, -E, w2.density_kg_m3) / authority;
      const double g_shallow =
          moment_at_zero_pitch(travel.x_max_m, E, w1.density_kg_m3) / authority;
      e.metrics["moving_mass_turns_deep_g"] = g_deep;
      e.metrics["moving_mass_turns_shallow_g"] = g_shallow;
      worst = std::max({worst, g_deep, g_shallow});
      e.g.emplace_back("moving_mass_trims", worst);
    }
    if (spec.engine_reverses) {
      // The shallow inflections flown by the 6-DOF with the trimmed vehicle (study/
      // inflection.hpp), as many as the verification's flight dives again after (at least
      // one): the least depth after the worst must keep the clearance, normalised by the
      // inflection depth. The flight is bounded by ten steady cycles per inflection.
      sim::Model tm = m;
      tm.vehicle = std::make_shared<const vehicle::Vehicle>(analysis::trimmed_vehicle(v0, e.trim));
      tm.finalize();
      const int n_inflections = static_cast<int>(std::max<std::int64_t>(1, spec.verify_cycles - 1));
      const ShallowInflection si = fly_shallow_inflection(
          tm, n_inflections, 10.0 * f.cycle_duration_s * (n_inflections + 1) + 3600.0);
      if (si.flown) {
        e.metrics["shallow_inflection_margin_m"] = si.margin_m;
        e.metrics["shallow_inflection_rise_m"] = si.rise_m;
        e.metrics["shallow_inflection_turn_s"] = si.turn_time_s;
        e.g.emplace_back("engine_reverses",
                         (spec.surface_clearance_m - si.margin_m) / std::max(z1, 1.0));
      } else {
        // The flight did not get through its inflections (it left the envelope before, for
        // one): worse than any flown margin, and the reason in the history.
        e.reason = "6-DOF inflection flight: " + si.reason;
        e.g.emplace_back("engine_reverses", kFlightFailed);
      }
    }
    if (spec.engine_covers_band)
      e.g.emplace_back("engine_covers_band",
                       (e.trim.required_half_range_kg - e.trim.available_half_range_kg) /
                           std::max(e.trim.available_half_range_kg, 1e-9));
    e.feasible = std::all_of(e.g.begin(), e.g.end(), [](const auto& c) { return c.second <= 0; });
  } catch (const std::runtime_error& err) {
    return fail_all(err.what());
  }
  return e;
}

// ---------------------------------------------------------------------------------------------
// The search.
namespace {

double violation(const Evaluation& e) {
  double s = 0;
  for (const auto& [n, g] : e.g) s += std::max(0.0, g);
  return s;
}

/// Minimised merit: feasible points by objective, all before infeasible ones (by violation).
bool better(const Evaluation& a, const Evaluation& b, bool maximize) {
  if (a.feasible != b.feasible) return a.feasible;
  if (a.feasible) {
    if (a.objective != b.objective)
      return maximize ? a.objective > b.objective : a.objective < b.objective;
    return a.index < b.index;
  }
  const double va = violation(a), vb = violation(b);
  if (va != vb) return va < vb;
  return a.index < b.index;
}

/// The first primes, one Halton base per dimension.
unsigned prime(std::size_t i) {
  static const unsigned p[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  return p[i % 16];
}
double radical_inverse(unsigned long long n, unsigned base) {
  double inv = 1.0 / base, f = inv, r = 0;
  while (n > 0) {
    r += static_cast<double>(n % base) * f;
    n /= base;
    f *= inv;
  }
  return r;
}

/// Points in [0,1]^d: Halton, rotated by a shift drawn from mt19937_64(seed) (its raw output,
/// so the same on every platform).
std::vector<std::vector<double>> halton_points(std::size_t n, std::size_t d, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> shift(d);
  for (auto& s : shift) s = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  std::vector<std::vector<double>> pts(n, std::vector<double>(d));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < d; ++k) {
      double u = radical_inverse(i + 1, prime(k)) + shift[k];
      pts[i][k] = u - std::floor(u);
    }
  return pts;
}

std::vector<double> to_box(const OptimizeSpec& s, const std::vector<double>& u) {
  std::vector<double> x(u.size());
  for (std::size_t k = 0; k < u.size(); ++k)
    x[k] =
        s.variables[k].min + std::clamp(u[k], 0.0, 1.0) * (s.variables[k].max - s.variables[k].min);
  return x;
}
std::vector<double> to_unit(const OptimizeSpec& s, const std::vector<double>& x) {
  std::vector<double> u(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    u[k] = (x[k] - s.variables[k].min) / (s.variables[k].max - s.variables[k].min);
  return u;
}

/// Run f(i) for i in [0, n) on `jobs` threads.
template <class F>
void parallel_for(std::size_t n, unsigned jobs, F f) {
  unsigned j = jobs ? jobs : std::max(1u, std::thread::hardware_concurrency());
  j = static_cast<unsigned>(std::min<std::size_t>(j, std::max<std::size_t>(n, 1)));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) f(i);
  };
  if (j <= 1) {
    worker();
    return;
  }
  std::vector<std::thread> ts;
  for (unsigned k = 0; k < j; ++k) ts.emplace_back(worker);
  for (auto& t : ts) t.join();
}

struct LocalRun {
  const io::RunTree* base;
  const OptimizeSpec* spec;
  std::vector<Evaluation> evals;
  std::size_t n_constraints = 0;
  // The last evaluation, shared by the objective and the constraint callbacks of one point.
  const Evaluation& at(const double* u) {
    std::vector<double> uu(u, u + spec->variables.size());
    if (!evals.empty() && to_unit(*spec, evals.back().x) == uu) return evals.back();
    // Exactly the point COBYLA asks for (inside the unit box; its iterates may step out).
    std::vector<double> x(uu.size());
    for (std::size_t k = 0; k < uu.size(); ++k)
      x[k] = spec->variables[k].min + uu[k] * (spec->variables[k].max - spec->variables[k].min);
    evals.push_back(evaluate_candidate(*base, *spec, x));
    return evals.back();
  }
};

double local_objective(unsigned, const double* u, double*, void* data) {
  auto* lr = static_cast<LocalRun*>(data);
  const Evaluation& e = lr->at(u);
  if (!e.evaluated) return 1e6;
  return lr->spec->maximize ? -e.objective : e.objective;
}

void local_constraints(unsigned m, double* result, unsigned, const double* u, double*, void* data) {
  auto* lr = static_cast<LocalRun*>(data);
  const Evaluation& e = lr->at(u);
  for (unsigned i = 0; i < m; ++i) result[i] = e.evaluated && i < e.g.size() ? e.g[i].second : kBig;
}

/// The 6-DOF flight of a candidate (its variables and its trim) for spec.verify_cycles cycles,
/// against its steady figures.
Verification verify_design(const io::RunTree& base, const OptimizeSpec& spec, const Evaluation& e) {
  Verification ver;
  ver.ran = true;
  const std::vector<std::string> sets = candidate_sets(spec, e.x, e.trim);
  try {
    const io::RunTree t = with_sets(base, sets);
    io::SimOverrides ov;
    ov.cycles = spec.verify_cycles;
    const SimOutcome out = simulate(t, ov, false);
    if (out.summary.failed()) {
      ver.reason = out.end.reason;
    } else {
      const Endurance en = endurance(out.run.model, out.summary);
      CycleFigures f;
      f.horizontal_speed_m_s = en.horizontal_speed_m_s;
      f.cycle_duration_s = en.cycle_duration_s;
      f.energy_per_cycle_j = en.energy_per_cycle_j;
      f.usable_battery_j = en.usable_battery_j;
      f.mass_kg = out.run.model.vehicle->mass_kg();
      if (!(en.cycle_duration_s > 0) || !(en.energy_per_cycle_j > 0)) {
        ver.reason = "the 6-DOF completed no cycle to average";
      } else {
        nlohmann::json m = cycle_metrics(f, spec.current_m_s);
        for (const char* k : {"dive_speed_m_s", "climb_speed_m_s", "dive_vertical_speed_m_s",
                              "climb_vertical_speed_m_s"})
          m.erase(k);
        m["cycles_averaged"] = en.cycles_averaged;
        ver.ok = true;
        if (spec.min_speed_made_good_m_s)
          ver.meets_min_speed_made_good =
              m["speed_made_good_m_s"].get<double>() >= *spec.min_speed_made_good_m_s;
        for (const char* k :
             {"horizontal_speed_m_s", "speed_made_good_m_s", "endurance_days", "range_km",
              "energy_per_km_j", "cycle_duration_s", "energy_per_cycle_j", "mass_kg"}) {
          const double s = e.metrics[k].get<double>(), v = m[k].get<double>();
          ver.relative_difference[k] = std::abs(s) > 0 ? (v - s) / s : 0.0;
        }
        ver.metrics = m;
      }
    }
  } catch (const std::runtime_error& err) {
    ver.reason = err.what();
  }
  return ver;
}

/// Within 1 % of the box of each other in every variable: the same design for the fallbacks.
bool same_design(const OptimizeSpec& s, const std::vector<double>& a,
                 const std::vector<double>& b) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k] - b[k]) > 0.01 * (s.variables[k].max - s.variables[k].min)) return false;
  return true;
}

}  // namespace

OptimizeResult optimize(const io::RunTree& base, const OptimizeSpec& spec,
                        const OptimizeOptions& o) {
  OptimizeResult r;
  const std::size_t d = spec.variables.size();
  // Global stage.
  std::vector<std::vector<double>> starts;
  std::vector<double> given_start;
  bool any_start = false;
  for (const auto& v : spec.variables) {
    any_start = any_start || v.start.has_value();
    given_start.push_back(v.start.value_or(0.5 * (v.min + v.max)));
  }
  if (any_start) starts.push_back(given_start);
  for (const auto& u : halton_points(static_cast<std::size_t>(spec.samples), d, spec.seed))
    starts.push_back(to_box(spec, u));
  std::vector<Evaluation> samples(starts.size());
  parallel_for(starts.size(), o.jobs,
               [&](std::size_t i) { samples[i] = evaluate_candidate(base, spec, starts[i]); });
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].index = i;
    samples[i].stage = "sample";
  }
  // The number of constraints: that of an evaluated sample (the same for every evaluated point).
  std::size_t n_con = 0;
  for (const auto& e : samples)
    if (e.evaluated) {
      n_con = e.g.size();
      break;
    }
  // Local stage from the best samples.
  std::vector<std::size_t> order(samples.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return better(samples[a], samples[b], spec.maximize);
  });
  const std::size_t k_local =
      n_con > 0 ||
              std::any_of(samples.begin(), samples.end(), [](const auto& e) { return e.evaluated; })
          ? std::min<std::size_t>(static_cast<std::size_t>(spec.local_starts), order.size())
          : 0;
  std::vector<LocalRun> locals(k_local);
  parallel_for(k_local, o.jobs, [&](std::size_t k) {
    LocalRun& lr = locals[k];
    lr.base = &base;
    lr.spec = &spec;
    lr.n_constraints = n_con;
    nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, static_cast<unsigned>(d));
    std::vector<double> lo(d, 0.0), hi(d, 1.0), tol(n_con, 1e-6);
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_min_objective(opt, local_objective, &lr);
    if (n_con > 0)
      nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(n_con), local_constraints, &lr,
                                       tol.data());
    nlopt_set_xtol_rel(opt, spec.xtol_rel);
    nlopt_set_maxeval(opt, spec.local_evaluations);
    std::vector<double> step(d, 0.1);
    nlopt_set_initial_step(opt, step.data());
    std::vector<double> u = to_unit(spec, samples[order[k]].x);
    double fmin = 0;
    nlopt_optimize(opt, u.data(), &fmin);  // the result is the best of lr.evals
    nlopt_destroy(opt);
  });
  r.history = std::move(samples);
  for (std::size_t k = 0; k < locals.size(); ++k)
    for (auto& e : locals[k].evals) {
      e.index = r.history.size();
      e.stage = fmt::format("local {}", k);
      r.history.push_back(std::move(e));
    }
  // The optimum: the best evaluation of all.
  const Evaluation* best = &r.history.front();
  for (const auto& e : r.history)
    if (better(e, *best, spec.maximize)) best = &e;
  r.best = *best;
  r.feasible = best->feasible;
  if (!r.feasible) {
    // Which constraints no evaluation met: each one's smallest value over the evaluations.
    std::vector<std::string> unmet;
    bool any_evaluated = false;
    for (std::size_t c = 0; c < n_con; ++c) {
      double lowest = std::numeric_limits<double>::infinity();
      std::string name;
      for (const auto& e : r.history)
        if (e.evaluated) {
          any_evaluated = true;
          lowest = std::min(lowest, e.g[c].second);
          name = e.g[c].first;
        }
      if (lowest > 0)
        unmet.push_back(fmt::format("{} (at best {:+.3g} of its limit)", name, lowest));
    }
    // Constraints each met somewhere but never together: name those that no candidate meeting
    // all the others meets, with the best value each reached there.
    std::vector<std::string> conflicting;
    if (unmet.empty())
      for (std::size_t c = 0; c < n_con; ++c) {
        double lowest = std::numeric_limits<double>::infinity();
        std::string name;
        for (const auto& e : r.history) {
          if (!e.evaluated || e.g.size() != n_con) continue;
          bool others = true;
          for (std::size_t k = 0; k < n_con; ++k)
            if (k != c && e.g[k].second > 0) others = false;
          if (!others) continue;
          lowest = std::min(lowest, e.g[c].second);
          name = e.g[c].first;
        }
        if (lowest > 0 && std::isfinite(lowest))
          conflicting.push_back(fmt::format("{} (at best {:+.3g} of its limit)", name, lowest));
      }
    if (!any_evaluated)
      r.infeasible_reason =
          fmt::format("no candidate could be evaluated; the best sample: {}", best->reason);
    else if (!conflicting.empty())
      r.infeasible_reason = fmt::format("no candidate meeting the other constraints meets: {}",
                                        fmt::join(conflicting, "; "));
    else if (unmet.empty())
      r.infeasible_reason = "no evaluated candidate meets every constraint at once";
    else
      r.infeasible_reason = fmt::format("no candidate meets: {}", fmt::join(unmet, "; "));
  }
  if (r.feasible) r.sets = candidate_sets(spec, r.best.x, r.best.trim);

  // Verification by the 6-DOF. When it fails the optimum (the flight leaves its envelope, for
  // one), the next best feasible design that differs from every rejected one by more than 1 %
  // of the box is flown, up to spec.verify_fallbacks of them: the result is the best design
  // the 6-DOF flies, with the rejected ones and their reasons.
  if (r.feasible && spec.verify) {
    std::vector<const Evaluation*> ranked;
    for (const auto& e : r.history)
      if (e.feasible) ranked.push_back(&e);
    std::stable_sort(ranked.begin(), ranked.end(), [&](const Evaluation* a, const Evaluation* b) {
      return better(*a, *b, spec.maximize);
    });
    int tries = 0;
    for (const Evaluation* e : ranked) {
      if (tries > spec.verify_fallbacks) break;
      if (std::any_of(r.rejected.begin(), r.rejected.end(), [&](const OptimizeResult::Rejected& q) {
            return same_design(spec, q.x, e->x);
          }))
        continue;
      ++tries;
      Verification v = verify_design(base, spec, *e);
      if (v.ok) {
        r.best = *e;
        r.sets = candidate_sets(spec, e->x, e->trim);
        r.verified = std::move(v);
        break;
      }
      r.rejected.push_back({e->x, e->objective, v.reason});
      if (tries == 1) r.verified = std::move(v);  // when none flies: the optimum's own failure
    }
  }

  // Pareto fronts: the non-dominated subset of a Halton sample (the search's constraints except
  // the speed made good, which is one of the objectives).
  if (!spec.pareto.empty()) {
    const auto pts = halton_points(static_cast<std::size_t>(spec.pareto_samples), d, spec.seed + 1);
    std::vector<Evaluation> ev(pts.size());
    parallel_for(pts.size(), o.jobs, [&](std::size_t i) {
      ev[i] = evaluate_candidate(base, spec, to_box(spec, pts[i]));
    });
    for (const ParetoSpec& ps : spec.pareto) {
      struct P {
        std::size_t i;
        double x, y;
        bool front = false;
      };
      std::vector<P> ok;
      for (std::size_t i = 0; i < ev.size(); ++i) {
        const Evaluation& e = ev[i];
        if (!e.evaluated) continue;
        bool feasible = true;
        for (const auto& [n, g] : e.g)
          if (n != "min_speed_made_good" && g > 0) feasible = false;
        if (!feasible) continue;
        const nlohmann::json m = cycle_metrics(e.figures, ps.current_m_s);
        // Both maximised (energy per km: its negative).
        const auto val = [&](const std::string& k) {
          const double v = m[k].get<double>();
          return metric_is_minimised(k) ? -v : v;
        };
        ok.push_back({i, val(ps.x), val(ps.y)});
      }
      std::size_t on = 0;
      for (auto& p : ok) {
        p.front = std::none_of(ok.begin(), ok.end(), [&](const P& q) {
          return q.x >= p.x && q.y >= p.y && (q.x > p.x || q.y > p.y);
        });
        on += p.front ? 1 : 0;
      }
      std::ostringstream csv;
      for (const auto& v : spec.variables) csv << v.key << ',';
      csv << ps.x << ',' << ps.y << ",on_front,current_speed_kn,mass_kg,ballast_mass_kg\n";
      for (const auto& p : ok) {
        const Evaluation& e = ev[p.i];
        const nlohmann::json m = cycle_metrics(e.figures, ps.current_m_s);
        for (double xv : e.x) csv << fmt_value(xv) << ',';
        csv << fmt_value(m[ps.x].get<double>()) << ',' << fmt_value(m[ps.y].get<double>()) << ','
            << (p.front ? 1 : 0) << ',' << fmt_value(ps.current_m_s / kKnot) << ','
            << fmt_value(e.figures.mass_kg) << ',' << fmt_value(e.trim.ballast_mass_kg) << '\n';
      }
      r.fronts.push_back({ps, csv.str(), ok.size(), on});
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Output.
std::string history_csv(const OptimizeSpec& spec, const OptimizeResult& r) {
  std::vector<std::string> cons;
  for (const auto& e : r.history)
    if (e.evaluated) {
      for (const auto& [n, g] : e.g) cons.push_back(n);
      break;
    }
  const std::vector<std::string> mets = {"horizontal_speed_m_s",
                                         "speed_made_good_m_s",
                                         "endurance_days",
                                         "range_km",
                                         "energy_per_km_j",
                                         "mass_kg",
                                         "ballast_mass_kg",
                                         "ballast_station_m",
                                         "shallow_inflection_margin_m"};
  std::ostringstream o;
  o << "evaluation,stage";
  for (const auto& v : spec.variables) o << ',' << v.key;
  o << ",evaluated,feasible,objective." << spec.objective;
  for (const auto& c : cons) o << ",g." << c;
  for (const auto& m : mets) o << ',' << m;
  o << ",reason\n";
  for (const auto& e : r.history) {
    o << e.index << ',' << e.stage;
    for (double x : e.x) o << ',' << fmt_value(x);
    o << ',' << (e.evaluated ? 1 : 0) << ',' << (e.feasible ? 1 : 0) << ',';
    if (e.evaluated) o << fmt_value(e.objective);
    for (std::size_t c = 0; c < cons.size(); ++c) {
      o << ',';
      if (e.evaluated && c < e.g.size()) o << fmt_value(e.g[c].second);
    }
    for (const auto& m : mets) {
      o << ',';
      if (e.evaluated && e.metrics.contains(m)) o << fmt_value(e.metrics[m].get<double>());
    }
    std::string why = e.reason;
    std::replace(why.begin(), why.end(), '"', '\'');
    std::replace(why.begin(), why.end(), '\n', ' ');
    o << ",\"" << why << "\"\n";
  }
  return o.str();
}

nlohmann::json to_json(const OptimizeSpec& spec, const OptimizeResult& r) {
  nlohmann::json vars = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.variables.size(); ++i)
    vars[spec.variables[i].key] = {
        {"value", r.best.x[i]}, {"min", spec.variables[i].min}, {"max", spec.variables[i].max}};
  nlohmann::json cons = nlohmann::json::object();
  for (const auto& [n, g] : r.best.g) cons[n] = {{"g", g}, {"holds", g <= 0}};
  nlohmann::json j;
  j["feasible"] = r.feasible;
  if (!r.feasible) j["infeasible_reason"] = r.infeasible_reason;
  j["variables"] = vars;
  j["objective"] = {
      {"metric", spec.objective},
      {"sense", spec.maximize ? "maximize" : "minimize"},
      {"value", r.best.evaluated ? nlohmann::json(r.best.objective) : nlohmann::json()},
      {"current_speed_kn", spec.current_m_s / kKnot}};
  j["constraints"] = cons;
  j["steady"] = r.best.metrics;
  j["trim"] = {{"ballast_mass_kg", r.best.trim.ballast_mass_kg},
               {"ballast_station_m", r.best.trim.ballast_station_m},
               {"ballast_z_m", r.best.trim.ballast_z_m},
               {"mass_kg", r.best.trim.mass_kg}};
  nlohmann::json ver = {{"ran", r.verified.ran}, {"ok", r.verified.ok}};
  if (!r.verified.reason.empty()) ver["reason"] = r.verified.reason;
  if (r.verified.ok) {
    ver["six_dof"] = r.verified.metrics;
    ver["relative_difference"] = r.verified.relative_difference;
  }
  if (r.verified.meets_min_speed_made_good)
    ver["meets_min_speed_made_good"] = *r.verified.meets_min_speed_made_good;
  nlohmann::json rej = nlohmann::json::array();
  for (const auto& q : r.rejected) {
    nlohmann::json x = nlohmann::json::object();
    for (std::size_t i = 0; i < spec.variables.size(); ++i) x[spec.variables[i].key] = q.x[i];
    rej.push_back({{"variables", x}, {"objective", q.objective}, {"reason", q.reason}});
  }
  ver["rejected"] = rej;
  j["verified"] = ver;
  j["evaluations"] = r.history.size();
  j["sets"] = r.sets;
  nlohmann::json fronts = nlohmann::json::array();
  for (const auto& f : r.fronts)
    fronts.push_back({{"name", f.spec.name},
                      {"x", f.spec.x},
                      {"y", f.spec.y},
                      {"current_speed_kn", f.spec.current_m_s / kKnot},
                      {"points", f.points},
                      {"on_front", f.on_front}});
  j["pareto"] = fronts;
  return j;
}

}  // namespace glidekit::study
