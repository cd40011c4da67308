// Design optimisation (`glidekit optimize`): design variables (any numeric key of the run,
// with bounds), one objective, constraints; every candidate trimmed (analysis/trim.hpp) and
// evaluated by steady glides (the search), the optimum flown by the 6-DOF (the verification).
//
// Steady evaluation of a candidate (the trimmed vehicle in the water of the middle of the
// yo-yo band, density rho_m, neutral mass m_n,m): the dive at pitch -theta with net mass
//   m0_dive = m - m_n,m + rho_m E,   the climb at +theta with m0_climb = m - m_n,m - rho_m E
// (E the commanded engine volume, mission.yoyo.buoyancy_fraction x range), each solved by
// analysis::SteadyGlide (Leonard & Graver 2001, sec. IV) for speed V, glide angle xi and the
// moving-mass position. Over the band dz = z2 - z1:
//   t_d = dz / |w_d|,  t_c = dz / |w_c|,  T = t_d + t_c,  d = U_d t_d + U_c t_c,  U = d / T
//   E_cycle = P_pump(p2) 2E / q_pump(p2) + P_valve 2E / q_ret(p1) + P_hotel,d t_d + P_hotel,c t_c
// (the engine's pumping at the deep and valve return at the shallow inflection, [Seed] eqs. 6-7
// and buoyancy_budget.hpp; the moving mass's small shifts are left out: the 6-DOF counts them).
// Heading into a head current c:
//   speed made good  U_g = U - c;  endurance  E_usable T / E_cycle;  range  endurance x U_g;
//   energy per km    E_cycle / (U_g T / 1000).
// Constraints, each normalised so that g <= 0 holds (COBYLA's convention):
//   speed made good  (U_min - U_g) / U_min         mass       (m - m_max) / m_max
//   depth rating     (z2 - rating) / rating        trim       the trim exists (trim.hpp)
//   moving mass trims  max(x - x_max, x_min - x) / travel over dive and climb (x from a
//                      steady solve with the travel unbounded)
//   engine reverses  (c - z_min) / max(z1, 1 m), c the surface clearance (1 m: the hull's
//                    radius and the spread of the inflection over a 1 Hz tick, ~0.5 m at
//                    0.5 m/s, with room): the 6-DOF flies the trimmed candidate through the
//                    shallow inflections its verification dives again after (study/
//                    inflection.hpp) and z_min, the least depth after the worst, must keep c
//                    (the engine makes it heavy and the moving mass pitches it over before
//                    the surface; past a broach z_min < 0, the height it rises to)
//   engine covers the band  (h_req - h) / h (trim.hpp: max |m_n(z) - m| + margin)
// Search: a global stage of `samples` points of a Halton sequence in the box, shifted by a
// seeded rotation (Cranley-Patterson), all evaluated; the `local_starts` best (feasible first,
// by objective; then by violation) start NLopt's COBYLA (Powell 1994, derivative-free,
// inequality-constrained) in the box scaled to [0, 1]. Every evaluation is a pure function of
// its point, the stages run in parallel and the results are gathered in order, so the outcome
// depends on the seed and not on the thread count.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/analysis/trim.hpp"
#include "glidekit/core/config.hpp"
#include "glidekit/io/run_file.hpp"

namespace glidekit::study {

struct DesignVariable {
  std::string key;  // a --set key path, e.g. mission.yoyo.pitch_deg
  double min = 0, max = 0;
  std::optional<double> start;
  std::string where;  // file:line:column of the entry
};

/// What a steady evaluation gives, from which every objective follows for any current.
struct CycleFigures {
  double horizontal_speed_m_s = 0;  // U, through water
  double dive_speed_m_s = 0, climb_speed_m_s = 0;
  double dive_vertical_speed_m_s = 0, climb_vertical_speed_m_s = 0;
  double cycle_duration_s = 0;
  double energy_per_cycle_j = 0;
  double usable_battery_j = 0;
  double mass_kg = 0;
};

/// The metrics of a candidate heading into a head current (m/s).
nlohmann::json cycle_metrics(const CycleFigures& f, double current_m_s);

inline const std::vector<std::string>& objective_names() {
  static const std::vector<std::string> n = {"endurance_days", "range_km", "speed_made_good_m_s",
                                             "energy_per_km_j", "horizontal_speed_m_s"};
  return n;
}

struct ParetoSpec {
  std::string x, y;  // metrics, both maximised except energy_per_km_j (minimised)
  double current_m_s = 0;
  std::string name;  // pareto-<name>.csv
};

struct OptimizeSpec {
  std::vector<DesignVariable> variables;
  std::string objective;  // one of objective_names()
  bool maximize = true;
  double current_m_s = 0;  // head current of the objective and the speed constraint
  std::optional<double> min_speed_made_good_m_s;
  std::optional<double> max_mass_kg;
  bool moving_mass_trims = true, engine_reverses = true, engine_covers_band = true;
  double surface_clearance_m = 1.0;  // engine_reverses: the least depth after an inflection
  analysis::TrimPoint trim_point = analysis::TrimPoint::mid_band;
  double trim_depth_m = 0, trim_launch_density_kg_m3 = 1025;
  unsigned seed = 1;
  int samples = 32;
  int local_starts = 3;
  int local_evaluations = 60;
  double xtol_rel = 1e-4;
  std::int64_t verify_cycles = 2;
  int verify_fallbacks = 3;  // designs flown after a failed verification (optimize.cpp)
  bool verify = true;
  std::vector<ParetoSpec> pareto;
  int pareto_samples = 128;
};

/// The `optimize:` section; InputError naming file:line and key.
OptimizeSpec read_optimize_section(cfg::Reader& r);

struct Evaluation {
  std::size_t index = 0;
  std::string stage;  // "sample" or "local k"
  std::vector<double> x;
  bool evaluated = false;  // the steady solves and the trim succeeded
  bool feasible = false;   // and every constraint holds
  std::string reason;
  double objective = 0;                           // the metric (not negated)
  std::vector<std::pair<std::string, double>> g;  // constraints, <= 0 holds
  nlohmann::json metrics = nlohmann::json::object();
  CycleFigures figures;
  analysis::TrimResult trim;
};

/// A candidate: the base run with the variables set, trimmed, evaluated by steady glides.
Evaluation evaluate_candidate(const io::RunTree& base, const OptimizeSpec& spec,
                              const std::vector<double>& x);
/// The --set assignments of a point and of its trim (the ballast's mass and position).
std::vector<std::string> candidate_sets(const OptimizeSpec& spec, const std::vector<double>& x,
                                        const std::optional<analysis::TrimResult>& trim);

struct Verification {
  bool ran = false;
  bool ok = false;
  std::string reason;
  nlohmann::json metrics = nlohmann::json::object();              // the 6-DOF's
  nlohmann::json relative_difference = nlohmann::json::object();  // (6-DOF - steady) / steady
  /// The 6-DOF's speed made good against the min_speed_made_good constraint, when it has one
  /// (the steady search's speed runs ahead of the 6-DOF's: the inflections take time).
  std::optional<bool> meets_min_speed_made_good;
};

struct OptimizeResult {
  bool feasible = false;
  std::string infeasible_reason;    // which constraints no evaluation met
  Evaluation best;                  // the verified design (or, when none flies, the steady optimum)
  std::vector<Evaluation> history;  // in evaluation order
  Verification verified;
  /// Feasible designs, better by the steady figures, that the 6-DOF did not fly, best first.
  struct Rejected {
    std::vector<double> x;
    double objective = 0;
    std::string reason;
  };
  std::vector<Rejected> rejected;
  std::vector<std::string> sets;  // the optimum's --set lines (variables and ballast)
  struct Front {
    ParetoSpec spec;
    std::string csv;
    std::size_t points = 0, on_front = 0;
  };
  std::vector<Front> fronts;
};

struct OptimizeOptions {
  unsigned jobs = 0;  // 0: all cores
  bool progress = false;
};

/// Run the search, verify the optimum, compute the Pareto fronts. RunError for a run that
/// cannot be evaluated at all.
OptimizeResult optimize(const io::RunTree& base, const OptimizeSpec& spec,
                        const OptimizeOptions& o = {});

std::string history_csv(const OptimizeSpec& spec, const OptimizeResult& r);
nlohmann::json to_json(const OptimizeSpec& spec, const OptimizeResult& r);

}  // namespace glidekit::study
