// glidekit hydro: a vehicle's geometry, mass properties and hydrodynamic coefficients
// (the document of study::hydro_doc, printed as JSON or as a report).
//
//   glidekit hydro [RUN.yaml | --vehicle NAME|FILE] [--set ...] [--density-kg-m3 RHO]
//                  [--speed-m-s U] [--temperature-c T] [--salinity-psu S] [--json]
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/ocean/validity.hpp"
#include "glidekit/study/reports.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_hydro {
namespace {

using nlohmann::json;

struct Options {
  RunOptions run;
  std::string vehicle;
  double density_kg_m3 = 1025.0;
  study::DragQuery drag;
};

void print_report(const json& d) {
  std::cout << fmt::format("vehicle {} (hydro model {}, rho = {} kg/m3)\n\n",
                           d["vehicle"].get<std::string>(), d["hydro_model"].get<std::string>(),
                           d["density_kg_m3"].get<double>());
  std::cout << fmt::format(
      "geometry\n  length            {:10.4f} m\n  max diameter      {:10.4f} m\n"
      "  hull volume       {:10.6f} m3\n  displaced volume  {:10.6f} m3\n"
      "  wetted area       {:10.4f} m2\n  frontal area      {:10.5f} m2\n"
      "  projected area    {:10.4f} m2\n  CB station        {:10.4f} m aft of the nose\n\n",
      d["length_m"].get<double>(), d["max_diameter_m"].get<double>(), d["volume_m3"].get<double>(),
      d["displaced_volume_m3"].get<double>(), d["wetted_area_m2"].get<double>(),
      d["frontal_area_m2"].get<double>(), d["projected_area_m2"].get<double>(),
      d["center_of_buoyancy_m"].get<double>());
  const json& g = d["center_of_gravity_m"];
  const json& I = d["inertia_kg_m2"];
  std::cout << fmt::format(
      "mass properties (moving mass at mid-travel)\n  mass              {:10.3f} kg\n"
      "  mass excess       {:10.3f} kg (m - rho V, positive sinks)\n"
      "  CG - CB           [{:.4f}, {:.4f}, {:.4f}] m (x fwd, z down)\n",
      d["mass_kg"].get<double>(), d["mass_excess_kg"].get<double>(), g[0].get<double>(),
      g[1].get<double>(), g[2].get<double>());
  std::cout << "  inertia about CB  [";
  for (int i = 0; i < 3; ++i)
    std::cout << fmt::format("{:.4f} {:.4f} {:.4f}{}", I[i][0].get<double>(), I[i][1].get<double>(),
                             I[i][2].get<double>(), i < 2 ? "; " : "");
  std::cout << "] kg m2\n\n";
  if (!d["surfaces"].empty()) {
    std::cout << "lifting surfaces\n";
    for (const auto& s : d["surfaces"])
      std::cout << fmt::format(
          "  {:<14} area {:.4f} m2, AR {:.2f}, lift slope {:.3f} /rad at x = {:.3f} m\n",
          s["name"].get<std::string>(), s["planform_area_m2"].get<double>(),
          s["aspect_ratio"].get<double>(), s["lift_slope_per_rad"].get<double>(),
          s["position_m"][0].get<double>());
    std::cout << '\n';
  }
  std::cout << "coefficients (SI)\n";
  for (const auto& [name, value] : d["coefficients"].items())
    std::cout << fmt::format("  {:<16} {:>14.6g}\n", name, value.get<double>());
  const json& b = d["drag_breakdown"];
  if (b.is_null()) return;
  std::cout << fmt::format(
      "\ndrag build-up, straight run at {} m/s ({} degC, {} psu: nu = {:.4g} m2/s, hull Re = "
      "{:.3g})\n",
      b["speed_m_s"].get<double>(), b["temperature_c"].get<double>(),
      b["salinity_psu"].get<double>(), b["kinematic_viscosity_m2_s"].get<double>(),
      b["hull_reynolds"].get<double>());
  std::cout << fmt::format("  {:<34} {:>9} {:>11} {:>10} {:>7}\n", "component", "drag_n",
                           "cd_area_m2", "cd_frontal", "share");
  for (const auto& l : b["components"])
    std::cout << fmt::format("  {:<34} {:>9.4f} {:>11.5f} {:>10.4f} {:>6.1f}%\n",
                             l["name"].get<std::string>(), l["drag_n"].get<double>(),
                             l["cd_area_m2"].get<double>(), l["cd_on_frontal_area"].get<double>(),
                             100.0 * l["share"].get<double>());
  std::cout << fmt::format("  {:<34} {:>9.4f} {:>11.5f} {:>10.4f} {:>6.1f}%\n", "total",
                           b["total_drag_n"].get<double>(), b["total_cd_area_m2"].get<double>(),
                           b["cd_on_frontal_area"].get<double>(), 100.0);
  std::cout << fmt::format(
      "  (cd_frontal: on the frontal area {:.5f} m2; induced drag is zero "
      "in a straight run)\n",
      b["frontal_area_m2"].get<double>());
}

const bool registered = register_command(
    {"hydro", "Print a vehicle's geometry, mass properties and hydrodynamic coefficients", 40,
     [](CLI::App& sub) -> Action {
       auto o = std::make_shared<Options>();
       add_run_options(sub, o->run);
       sub.add_option("--vehicle", o->vehicle,
                      "A built-in vehicle name (data/vehicles/) or a vehicle YAML file");
       sub.add_option("--density-kg-m3", o->density_kg_m3,
                      "Water density for the coefficients and the mass excess (default 1025)")
           ->check(CLI::Range(900.0, 1100.0));
       sub.add_option("--speed-m-s", o->drag.speed_m_s,
                      "Speed of the drag breakdown's straight run (default 0.5)")
           ->check(CLI::Range(1e-3, 10.0));
       sub.add_option("--temperature-c", o->drag.temperature_c,
                      "Water temperature for the viscosity of the drag breakdown (default 10)")
           ->check(CLI::Range(ocean::kTemperatureRange.lo, ocean::kTemperatureRange.hi));
       sub.add_option("--salinity-psu", o->drag.salinity_psu,
                      "Water salinity for the viscosity of the drag breakdown (default 35)")
           ->check(CLI::Range(ocean::kSalinityRange.lo, ocean::kSalinityRange.hi));
       return [o] {
         const bool has_run = !o->run.run_file.empty();
         const io::RunTree run = has_run ? io::load_run(o->run.run_file) : io::RunTree();
         const io::RunTree tree =
             study::vehicle_tree(has_run ? &run : nullptr, o->vehicle, o->run.sets, "hydro");
         const json doc = study::hydro_doc(tree, o->density_kg_m3, o->drag);
         if (o->run.json)
           print_json(doc);
         else
           print_report(doc);
         return 0;
       };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_hydro
