// glidekit steady: steady glides of a vehicle in the vertical plane (analysis/steady_glide).
//
//   glidekit steady [RUN.yaml | --vehicle NAME|FILE] [--set ...]
//       (--net-mass-kg M | --net-buoyancy-pct P | --net-volume-cc V)
//       (--pitch-deg THETA | --glide-angle-deg XI | --optimize horizontal-speed)
//       [--rudder-deg DELTA] [--roll-deg PHI_MM] [--both] [--depth-m D] [--density-kg-m3 RHO]
//       [--json]
//   glidekit steady ... --speed-m-s V --glide-angle-deg XI [--both]      (the inverse)
//
// Every value option takes a comma-separated list; the rows are every combination. Signs:
// angles negative diving, positive climbing; net mass positive = heavy (dives).
// --net-buoyancy-pct is a percentage of the vehicle's mass (the seed paper's "1 % to 9 % of
// the total weight"), --net-volume-cc the volume of water the net mass weighs (m0 = rho V).
// --both adds the mirrored row of each (net mass and angles negated). Water: the run's ocean
// (the default run's with --vehicle or without a run file) at --depth-m D, else at the
// surface; its temperature and salinity give the viscosity, its density the density unless
// --density-kg-m3 is given; at --depth-m the hull is compressed to the pressure there, as in
// the 6-DOF (the output says which water). --rudder-deg / --roll-deg turn each glide into the
// steady spiral (sim/steady_turn, in the same water) at that rudder or battery roll angle,
// with the straight glide's engine volume and moving-mass trim held: --pitch-deg (or
// --glide-angle-deg) then sets that straight glide, and the spiral pitches as it settles; the
// rows get turn rate, radius, bank and sideslip. Each row flags an engine volume beyond the
// engine's +-range.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/study/reports.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_steady {
namespace {

using nlohmann::json;

struct Options {
  RunOptions run;
  std::string vehicle;
  study::SteadyRequest q;
};

double number(const json& j) {
  return j.is_null() ? 0.0 : j.get<double>();
}

void print_table(const json& d) {
  const double mass = d["mass_kg"].get<double>();
  std::cout << fmt::format("vehicle {} (hydro model {}), mass {:.3f} kg, rho = {:.3f} kg/m3 ({})\n",
                           d["vehicle"].get<std::string>(), d["hydro_model"].get<std::string>(),
                           mass, d["density_kg_m3"].get<double>(),
                           d["density_source"].get<std::string>());
  std::cout << fmt::format(
      "viscosity nu = {:.4e} m2/s from {}; hull volume {:.6f} m3 ({}); engine range +-{:.1f} "
      "cc\n",
      d["kinematic_viscosity_m2_s"].get<double>(), d["viscosity_source"].get<std::string>(),
      d["hull_volume_m3"].get<double>(), d["hull_source"].get<std::string>(),
      d["engine_range_cc"].get<double>());
  if (!d["shallowest_dive_deg"].is_null() && !d["shallowest_climb_deg"].is_null())
    std::cout << fmt::format("shallowest steady glide: dive {:.2f} deg, climb {:.2f} deg\n",
                             d["shallowest_dive_deg"].get<double>(),
                             d["shallowest_climb_deg"].get<double>());
  std::cout << "angles negative diving; vertical speed negative diving; net mass positive sinks; "
               "x_mass: moving-mass position along the body x axis\n\n";
  const bool turning = d.value("turning", false);
  if (turning)
    std::cout << "turns: each row is the steady spiral the 6-DOF settles to with the engine volume "
                 "(dV) and moving-mass position (x_mass) of the straight glide requested "
                 "(--pitch-deg / --glide-angle-deg set that straight glide's trim, not the "
                 "spiral's pitch) at rudder dr and battery roll mr; V, a, th, xi are the "
                 "spiral's, ph its bank, b its sideslip, r its turn rate, R its radius\n\n";
  std::cout << fmt::format("{:>10} {:>7} {:>8} {:>8} {:>8} {:>7} {:>8} {:>8} {:>10} {:>8}",
                           "m0 [kg]", "m0 [%]", "V [m/s]", "Vh [m/s]", "Vz [m/s]", "a [deg]",
                           "th [deg]", "xi [deg]", "x_mass [m]", "dV [cc]");
  if (turning)
    std::cout << fmt::format(" {:>8} {:>8} {:>8} {:>8} {:>9} {:>8} {:>6}", "dr [deg]", "mr [deg]",
                             "ph [deg]", "b [deg]", "r [deg/s]", "R [m]", "stable");
  std::cout << "\n";
  for (const json& r : d["rows"]) {
    const json& q = r["request"];
    const std::string mode = q["mode"].get<std::string>();
    if (!r["feasible"].get<bool>()) {
      const std::string asked =
          mode == "inverse"
              ? fmt::format("V {} m/s, glide angle {} deg", number(q["speed_m_s"]),
                            number(q["glide_angle_deg"]))
              : fmt::format("m0 {:.4g} kg ({})", number(q["net_mass_kg"]),
                            mode == "pitch" ? fmt::format("pitch {} deg", number(q["pitch_deg"]))
                            : mode == "glide-angle"
                                ? fmt::format("glide {} deg", number(q["glide_angle_deg"]))
                                : std::string("best horizontal speed"));
      const std::string turn =
          q.contains("rudder_deg")
              ? fmt::format(", rudder {} deg, battery roll {} deg", number(q["rudder_deg"]),
                            number(q["battery_roll_deg"]))
              : std::string();
      std::cout << fmt::format("  infeasible: {}{}: {}\n", asked, turn,
                               r["reason"].get<std::string>());
      continue;
    }
    const json& x = r["moving_mass_position_m"];
    const std::string xs = x.is_null() ? "         -" : fmt::format("{:10.4f}", x.get<double>());
    const double m0 = r["net_mass_kg"].get<double>();
    std::cout << fmt::format(
        "{:10.4f} {:7.2f} {:8.4f} {:8.4f} {:8.4f} {:7.3f} {:8.3f} {:8.3f} {} {:8.1f}", m0,
        100.0 * m0 / mass, number(r["speed_m_s"]), number(r["horizontal_speed_m_s"]),
        number(r["vertical_speed_m_s"]), number(r["angle_of_attack_deg"]), number(r["pitch_deg"]),
        number(r["glide_angle_deg"]), xs, number(r["engine_volume_cc"]));
    if (turning) {
      const json& R = r["turn_radius_m"];
      std::cout << fmt::format(
          " {:8.2f} {:7.2f} {:8.3f} {:8.3f} {:9.4f} {}", number(q["rudder_deg"]),
          number(q["battery_roll_deg"]), number(r["roll_deg"]), number(r["sideslip_deg"]),
          number(r["turn_rate_deg_s"]),
          R.is_null() ? std::string("       -") : fmt::format("{:8.2f}", R.get<double>()));
      std::cout << fmt::format(" {:>6}", r["spiral_stable"].get<bool>() ? "yes" : "no");
    }
    if (!r["within_engine_range"].get<bool>())
      std::cout << fmt::format("  ! dV beyond the engine's +-{:.1f} cc by {:.1f} cc",
                               d["engine_range_cc"].get<double>(),
                               number(r["engine_beyond_range_cc"]));
    std::cout << "\n";
  }
}

int run(const Options& o) {
  study::check_steady_request(o.q);
  const bool has_run = !o.run.run_file.empty();
  const io::RunTree run = has_run ? io::load_run(o.run.run_file) : io::RunTree();
  const io::RunTree tree =
      study::vehicle_tree(has_run ? &run : nullptr, o.vehicle, o.run.sets, "steady");
  const json doc = study::steady_doc(tree, !o.vehicle.empty(), o.q);
  if (o.run.json)
    print_json(doc);
  else
    print_table(doc);
  return 0;
}

const bool registered = register_command(
    {"steady", "Steady glides: speed, angles and trim from net buoyancy, or the inverse", 45,
     [](CLI::App& sub) -> Action {
       auto o = std::make_shared<Options>();
       sub.footer(
           "Each row is one steady glide (or spiral) at one net mass and density: no "
           "inflections, no change of the net mass with depth. `glidekit budget` sizes the "
           "stroke with the net mass left at the worst depth; `glidekit simulate` flies the "
           "whole cycle, whose mean speed is lower (docs/physics.md, \"One stroke, three "
           "speeds\").");
       add_run_options(sub, o->run);
       sub.add_option("--vehicle", o->vehicle,
                      "A built-in vehicle name (data/vehicles/) or a vehicle YAML file");
       sub.add_option("--net-mass-kg", o->q.net_mass_kg,
                      "Net mass m0 = m - rho V, kg (positive sinks); comma-separated list")
           ->delimiter(',');
       sub.add_option("--net-buoyancy-pct", o->q.net_buoyancy_pct,
                      "Net mass as a percentage of the vehicle's mass (positive sinks); list")
           ->delimiter(',');
       sub.add_option("--net-volume-cc", o->q.net_volume_cc,
                      "Net mass as the volume of water it weighs, cc (m0 = rho V; positive "
                      "sinks); list")
           ->delimiter(',');
       sub.add_option("--pitch-deg", o->q.pitch_deg,
                      "Pitch, deg (negative diving); in a turn, the pitch of the straight "
                      "glide whose engine volume and moving-mass trim the spiral holds; list")
           ->delimiter(',');
       sub.add_option("--glide-angle-deg", o->q.glide_angle_deg,
                      "Glide path angle, deg (negative diving); list")
           ->delimiter(',');
       sub.add_option("--optimize", o->q.optimize,
                      "Find the glide angle that maximizes the horizontal speed")
           ->check(CLI::IsMember({"horizontal-speed"}));
       sub.add_option("--speed-m-s", o->q.speed_m_s,
                      "Speed through the water, m/s, for the inverse (with --glide-angle-deg); "
                      "list")
           ->delimiter(',');
       sub.add_option("--rudder-deg", o->q.rudder_deg,
                      "Steady turn: rudder angle, deg (positive turns to starboard); list")
           ->delimiter(',');
       sub.add_option("--roll-deg", o->q.roll_deg,
                      "Steady turn: moving-mass (battery) roll angle, deg (positive to "
                      "starboard); list")
           ->delimiter(',');
       sub.add_flag("--both", o->q.both,
                    "Also give the mirrored row (net mass and angles negated)");
       sub.add_option("--depth-m", o->q.depth_m,
                      "Glide at this depth of the run's ocean (the default run's with "
                      "--vehicle): its density, temperature and salinity (viscosity) and the "
                      "hull compressed there (default: the surface, hull at reference volume)")
           ->check(CLI::Range(0.0, 11000.0));
       sub.add_option("--density-kg-m3", o->q.density_kg_m3,
                      "Water density (default: the run's ocean at the surface or at --depth-m; "
                      "the viscosity stays that water's)")
           ->check(CLI::Range(900.0, 1100.0));
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_steady
