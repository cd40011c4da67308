// glidekit ocean: the run's water column as a table, and how a vehicle trimmed neutral at the
// surface gains or loses buoyancy with depth (the seed paper's Fig. 4 argument).
//
//   glidekit ocean [RUN.yaml] [--set ...] [--vehicle-mass-kg M | --vehicle-volume-m3 V]
//                  [--rigid-hull] [--step-m DZ] [--json]
//
// Rows: the surface and every level of the profile down to the deepest (or every DZ metres).
// buoyancy_change_g = 1000 (rho(z) V(z) - rho(0) V(0)): the extra mass of water the hull
// displaces at depth z compared with the surface. Positive means the vehicle, neutral at the
// surface, is that many grams buoyant at z and must be made that much heavier to stay neutral
// (the paper's "a 60 kg glider weighs 150 g more at 30 m"). Vehicle volume at the surface:
// V(0) = M / rho(0) (neutral there). Hull: V(z) = V(0) exp(-kappa (p(z) - p(0)) +
// alpha_T (T(z) - T(0))) with kappa and alpha_T from the run's vehicle (Seaglider hull model,
// Eriksen et al. 2001), or rigid (kappa = alpha_T = 0) with --rigid-hull or when the run has
// no vehicle. Mass: --vehicle-mass-kg, --vehicle-volume-m3, else the run's vehicle, else 60 kg
// (the seed paper's glider).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/study/reports.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_ocean {
namespace {

using nlohmann::json;

struct Options {
  RunOptions run;
  study::OceanRequest q;
};

void print_table(const json& d) {
  const json& o = d["ocean"];
  const json& p = o["profile"];
  const json& v = d["vehicle"];
  std::cout << fmt::format("ocean: {}, origin {:.4f} N {:.4f} E, {}, {} / extrapolate {}\n",
                           o["eos"].get<std::string>(), o["latitude_deg"].get<double>(),
                           o["longitude_deg"].get<double>(), p["source"].get<std::string>(),
                           p["interpolation"].get<std::string>(),
                           p["extrapolate"].get<std::string>());
  std::cout << fmt::format("profile: {}\n", p["note"].get<std::string>());
  std::cout << fmt::format(
      "vehicle: {:.3f} kg ({}), neutral at the surface: V = {:.6f} m^3; hull {}: "
      "compressibility {:g} /dbar, thermal expansion {:g} /degC\n",
      v["mass_kg"].get<double>(), v["mass_source"].get<std::string>(),
      v["volume_at_surface_m3"].get<double>(), v["hull"].get<std::string>(),
      v["hull_compressibility_per_dbar"].get<double>(), v["thermal_expansion_per_c"].get<double>());
  std::cout << "buoyancy_change_g > 0: the water displaced at depth weighs that much more than "
               "at the surface (the vehicle must be made that much heavier to stay neutral)\n\n";
  std::cout << fmt::format("{:>9} {:>14} {:>14} {:>13} {:>14} {:>18}\n", "depth_m", "pressure_dbar",
                           "temperature_c", "salinity_psu", "density_kg_m3", "buoyancy_change_g");
  for (const json& r : d["rows"])
    std::cout << fmt::format("{:>9.1f} {:>14.2f} {:>14.3f} {:>13.3f} {:>14.4f} {:>18.1f}\n",
                             r["depth_m"].get<double>(), r["pressure_dbar"].get<double>(),
                             r["temperature_c"].get<double>(), r["salinity_psu"].get<double>(),
                             r["density_kg_m3"].get<double>(),
                             r["buoyancy_change_g"].get<double>());
}

int run_ocean(const Options& o) {
  const json doc = study::ocean_doc(load_run(o.run), o.q);
  if (o.run.json)
    print_json(doc);
  else
    print_table(doc);
  return 0;
}

const bool registered = register_command(
    {"ocean", "Print the run's water column and a vehicle's buoyancy change with depth", 30,
     [](CLI::App& sub) -> Action {
       auto opts = std::make_shared<Options>();
       add_run_options(sub, opts->run);
       auto* m = sub.add_option("--vehicle-mass-kg", opts->q.vehicle_mass_kg,
                                "Mass of a vehicle neutral at the surface (default: the run's "
                                "vehicle, else 60 kg)")
                     ->check(CLI::PositiveNumber);
       auto* v = sub.add_option("--vehicle-volume-m3", opts->q.vehicle_volume_m3,
                                "Displaced volume at the surface instead of a mass")
                     ->check(CLI::PositiveNumber);
       m->excludes(v);
       v->excludes(m);
       sub.add_flag("--rigid-hull", opts->q.rigid_hull,
                    "Ignore the vehicle's hull compressibility and thermal expansion");
       sub.add_option("--step-m", opts->q.step_m,
                      "Print every DZ metres instead of at the profile's levels")
           ->check(CLI::PositiveNumber);
       return [opts] { return run_ocean(*opts); };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_ocean
