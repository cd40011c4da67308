// glidekit propulsion: glide only against thruster-assisted flight in a current
// (study/propulsion.hpp; the seed paper's Figs. 18-20).
//
//   glidekit propulsion [RUN.yaml] [--set K=V] --current-speed-kn LIST [--thruster-v LIST]
//       [--current-direction-deg D] [--cycles N] [--jobs N] [--retry-climb-depths-m LIST] [--json]
// For each current speed and thruster input (0 = glide only) the run is flown with a uniform
// current (replacing the run's) and the thruster on at that input; the table gives the speed
// made good along the course, the energy per km made good, the best input per current and the
// current above which gliding alone makes no headway.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/study/propulsion.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_propulsion {
namespace {

struct Options {
  RunOptions run;
  std::vector<double> current_kn;
  std::vector<double> thruster_v = {0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5, 5};
  std::optional<double> direction_deg;
  std::int64_t cycles = 3;
  unsigned jobs = 0;
  std::vector<double> retry_climb_depths_m;
};

std::string energy_text(double j_per_km) {
  return std::isfinite(j_per_km) ? fmt::format("{:.0f}", j_per_km) : std::string("no headway");
}

int run(const Options& o) {
  study::PropulsionOptions po;
  if (!o.run.run_file.empty()) po.run_file = o.run.run_file;
  po.sets = o.run.sets;
  for (const double kn : o.current_kn) po.current_speed_m_s.push_back(kn * kKnot);
  po.thruster_v = o.thruster_v;
  po.current_direction_deg = o.direction_deg;
  po.cycles = o.cycles;
  po.jobs = o.jobs;
  po.progress = true;
  po.retry_climb_depths_m = o.retry_climb_depths_m;
  const study::PropulsionResult r = study::run_propulsion(po);
  if (o.run.json) {
    print_json(study::to_json(r));
    return 0;
  }
  fmt::print(
      "glidekit propulsion: heading {:.0f} deg, current toward {:.0f} deg, {} cycles per case\n",
      r.heading_deg, r.current_direction_deg, r.cycles);
  for (const study::PropulsionCurrent& c : r.currents) {
    fmt::print("\ncurrent {:.2f} kn ({:.3f} m/s)\n", c.current_speed_m_s / kKnot,
               c.current_speed_m_s);
    fmt::print("  {:>9} {:>10} {:>9} {:>18} {:>11} {:>12} {:>10}\n", "thruster", "SMG [m/s]",
               "SMG [kn]", "E/km made good [J]", "power [W]", "thruster [W]", "pitch [deg]");
    for (const study::PropulsionPoint& p : c.points) {
      if (!p.feasible) {
        fmt::print("  {:>7.1f} V  infeasible: {}\n", p.thruster_v, p.reason);
        continue;
      }
      if (p.climb_depth_m)
        fmt::print("  ({:.1f} V flown from {:g} m: {})\n", p.thruster_v, *p.climb_depth_m,
                   p.first_reason);
      fmt::print("  {:>7.1f} V {:>10.3f} {:>9.3f} {:>18} {:>11.2f} {:>12.2f} {:>10.1f}\n",
                 p.thruster_v, p.speed_made_good_m_s, p.speed_made_good_m_s / kKnot,
                 energy_text(p.energy_per_km_made_good_j), p.endurance.mean_power_w,
                 p.thruster_power_w, 0.5 * (p.dive_pitch_deg + p.climb_pitch_deg));
    }
    if (c.best_thruster_v)
      fmt::print("  least energy per km made good: {:.1f} V ({:.0f} J/km)\n", *c.best_thruster_v,
                 c.best_energy_per_km_made_good_j);
    else
      fmt::print("  no input makes headway\n");
  }
  if (r.headway_limit_m_s)
    fmt::print("\ngliding alone makes no headway above {:.3f} kn ({:.3f} m/s; {})\n",
               *r.headway_limit_m_s / kKnot, *r.headway_limit_m_s, r.headway_note);
  else
    fmt::print("\nheadway limit of gliding alone: none ({})\n", r.headway_note);
  return 0;
}

const bool registered = register_command(
    {"propulsion", "Glide-only versus thruster-assisted headway against a current", 64,
     [](CLI::App& sub) -> Action {
       auto o = std::make_shared<Options>();
       add_run_options(sub, o->run);
       sub.add_option("--current-speed-kn", o->current_kn, "Current speeds, kn (comma-separated)")
           ->required()
           ->delimiter(',')
           ->check(CLI::NonNegativeNumber);
       sub.add_option("--thruster-v", o->thruster_v,
                      "Thruster control inputs, V (0 = glide only; default 0,0.5,...,5)")
           ->delimiter(',')
           ->check(CLI::Range(-5.0, 5.0));
       sub.add_option("--current-direction-deg", o->direction_deg,
                      "Direction the current flows toward, degrees true (default: opposite the "
                      "mission heading, a head current)");
       sub.add_option("--cycles", o->cycles, "Yo-yo cycles per case (the first is not averaged)")
           ->check(CLI::Range(std::int64_t{2}, std::int64_t{1000}));
       sub.add_option("--jobs", o->jobs, "Threads (default: all cores)");
       sub.add_option("--retry-climb-depths-m", o->retry_climb_depths_m,
                      "When a case broaches the surface (the engine cannot reverse above the "
                      "shallow inflection), fly it again with mission.yoyo.climb_depth_m at each "
                      "of these depths in turn")
           ->delimiter(',')
           ->check(CLI::PositiveNumber);
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_propulsion
