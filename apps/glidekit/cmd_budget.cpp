// glidekit budget: the minimum buoyancy change a vehicle needs for its sea and depth band,
// and the maximum worth carrying against a current (analysis/buoyancy_budget.hpp).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/analysis/buoyancy_budget.hpp"
#include "glidekit/io/sim_config.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_budget {
namespace {

struct Options {
  RunOptions run;
  std::optional<double> margin_g;
  double min_speed_m_s = 0.15;
  double current_kn = 0.7;
  double speed_margin_kn = 0.5;
};

nlohmann::json to_json(const analysis::BudgetResult& b, const analysis::BudgetRequest& q) {
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& L : b.levels)
    levels.push_back({{"depth_m", L.depth_m},
                      {"pressure_dbar", L.pressure_dbar},
                      {"temperature_c", L.temperature_c},
                      {"density_kg_m3", L.density_kg_m3},
                      {"neutral_mass_kg", L.neutral_mass_kg},
                      {"seawater_part_g", L.seawater_part_kg * 1e3},
                      {"compression_part_g", L.compression_part_kg * 1e3},
                      {"thermal_part_g", L.thermal_part_kg * 1e3}});
  nlohmann::json cands = nlohmann::json::array();
  for (const auto& c : b.candidates) {
    nlohmann::json j = {{"half_range_g", c.half_range_kg * 1e3},
                        {"half_range_cc", c.half_range_m3 * 1e6},
                        {"feasible", c.feasible},
                        {"pump_energy_per_cycle_j", c.pump_energy_per_cycle_j},
                        {"return_energy_per_cycle_j", c.return_energy_per_cycle_j}};
    if (c.feasible) {
      j["best_glide_angle_deg"] = c.best_glide_angle_deg;
      j["horizontal_speed_m_s"] = c.horizontal_speed_m_s;
      j["horizontal_speed_kn"] = c.horizontal_speed_m_s / kKnot;
      j["cycle_distance_m"] = c.cycle_distance_m;
      j["engine_energy_per_km_j"] = c.energy_per_km_j;
    }
    cands.push_back(j);
  }
  nlohmann::json out = {{"mass_kg", b.mass_kg},
                        {"volume_m3", b.volume_m3},
                        {"shallow_depth_m", q.shallow_depth_m},
                        {"deep_depth_m", q.deep_depth_m},
                        {"density_range_kg_m3", b.density_range_kg_m3},
                        {"neutral_mass_range_g", b.neutral_mass_range_kg * 1e3},
                        {"parts_g",
                         {{"seawater_density", b.seawater_part_kg * 1e3},
                          {"hull_compression", b.compression_part_kg * 1e3},
                          {"hull_thermal_expansion", b.thermal_part_kg * 1e3}}},
                        {"control_margin_g", b.margin_kg * 1e3},
                        {"control_margin_source", b.margin_source},
                        {"min_half_range_g", b.min_half_range_kg * 1e3},
                        {"min_half_range_surface_trim_g", b.min_half_range_surface_trim_kg * 1e3},
                        {"current_speed_kn", q.current_speed_m_s / kKnot},
                        {"target_speed_kn", b.target_speed_m_s / kKnot},
                        {"max_worth_found", b.max_found},
                        {"candidates", cands},
                        {"levels", levels}};
  if (b.max_found) out["max_worth_half_range_g"] = b.max_worth_half_range_kg * 1e3;
  return out;
}

void print_human(const analysis::BudgetResult& b, const analysis::BudgetRequest& q) {
  std::cout << fmt::format(
      "Buoyancy budget for a {:.2f} kg, {:.5f} m3 vehicle, {:.0f}-{:.0f} m\n\n", b.mass_kg,
      b.volume_m3, q.shallow_depth_m, q.deep_depth_m);
  std::cout << fmt::format(
      "  change of the neutral mass rho*V over the band: {:8.1f} g\n"
      "    seawater density ({:.3f} kg/m3 range):       {:8.1f} g (largest, vs {:.0f} m)\n"
      "    hull compression:                            {:8.1f} g\n"
      "    hull thermal expansion:                      {:8.1f} g\n"
      "  control margin ({}): {:.1f} g\n\n"
      "  minimum half-range, ballast at the band's middle: +/-{:.0f} g\n"
      "  minimum half-range, neutral at {:.0f} m:            +/-{:.0f} g\n",
      b.neutral_mass_range_kg * 1e3, b.density_range_kg_m3, b.seawater_part_kg * 1e3,
      q.shallow_depth_m, b.compression_part_kg * 1e3, b.thermal_part_kg * 1e3, b.margin_source,
      b.margin_kg * 1e3, b.min_half_range_kg * 1e3, q.shallow_depth_m,
      b.min_half_range_surface_trim_kg * 1e3);
  if (b.max_found)
    std::cout << fmt::format(
        "  maximum worth carrying (beats {:.2f} kn by {:.2f} kn, i.e. {:.2f} kn): +/-{:.0f} g\n",
        q.current_speed_m_s / kKnot, q.speed_margin_m_s / kKnot, b.target_speed_m_s / kKnot,
        b.max_worth_half_range_kg * 1e3);
  else
    std::cout << fmt::format("  no half-range up to 20 % of the mass reaches {:.2f} kn\n",
                             b.target_speed_m_s / kKnot);
  std::cout << "\n  half-range   best glide  horiz. speed   engine energy   engine energy\n"
               "     g    cc      deg        m/s    kn    J/cycle          J/km\n";
  for (const auto& c : b.candidates) {
    if (c.feasible)
      std::cout << fmt::format(
          "  {:5.0f} {:5.0f}    {:6.1f}     {:6.3f} {:5.2f}   {:8.0f}      {:8.0f}\n",
          c.half_range_kg * 1e3, c.half_range_m3 * 1e6, c.best_glide_angle_deg,
          c.horizontal_speed_m_s, c.horizontal_speed_m_s / kKnot,
          c.pump_energy_per_cycle_j + c.return_energy_per_cycle_j, c.energy_per_km_j);
    else
      std::cout << fmt::format("  {:5.0f} {:5.0f}    (too small for the density change)\n",
                               c.half_range_kg * 1e3, c.half_range_m3 * 1e6);
  }
}

const bool registered = register_command(
    {"budget", "Minimum and maximum useful buoyancy change for a sea and a current", 62,
     [](CLI::App& sub) -> Action {
       auto opts = std::make_shared<Options>();
       sub.footer(
           "The table's horizontal speed is the best steady glide with what the stroke leaves "
           "for flight at the worst point of the band (net mass h less half the neutral-mass "
           "change, the ballast trimmed at mid-band), the pessimistic sizing figure; "
           "`glidekit steady` gives the glide at a "
           "chosen net mass and pitch, `glidekit simulate` the 6-DOF cycle mean with the "
           "inflections (docs/physics.md, \"One stroke, three speeds\").");
       add_run_options(sub, opts->run);
       sub.add_option("--margin-g", opts->margin_g,
                      "Control margin as net mass (default: from --min-speed-m-s)");
       sub.add_option("--min-speed-m-s", opts->min_speed_m_s,
                      "Minimum useful horizontal speed defining the control margin")
           ->capture_default_str();
       sub.add_option("--current-speed-kn", opts->current_kn, "Current the glider must beat")
           ->capture_default_str();
       sub.add_option("--speed-margin-kn", opts->speed_margin_kn,
                      "Required glide speed above the current")
           ->capture_default_str();
       return [opts]() -> int {
         const io::RunTree tree = load_run(opts->run);
         const io::SimRun run = io::read_sim_run(tree);
         const sim::Model& m = run.model;
         analysis::BudgetRequest q;
         q.shallow_depth_m = m.control.yoyo.climb_depth_m;
         q.deep_depth_m = m.control.yoyo.dive_depth_m;
         q.pitch_rad = m.control.yoyo.pitch_rad;
         q.min_horizontal_speed_m_s = opts->min_speed_m_s;
         if (opts->margin_g) q.margin_kg = *opts->margin_g / 1e3;
         q.current_speed_m_s = opts->current_kn * kKnot;
         q.speed_margin_m_s = opts->speed_margin_kn * kKnot;
         const analysis::BudgetResult b =
             analysis::buoyancy_budget(*m.vehicle, m.hydro, *m.ocean, m.actuators.engine, q);
         if (opts->run.json)
           print_json(to_json(b, q));
         else
           print_human(b, q);
         return 0;
       };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_budget
