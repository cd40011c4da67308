// glidekit trim: the ballast mass and station that make a glider neutral and level with its
// moving mass at mid-travel, and whether its engine covers the sea's density span
// (analysis/trim.hpp).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/analysis/trim.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/io/sim_config.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_trim {
namespace {

struct Options {
  RunOptions run;
  std::optional<double> launch_density;
  std::optional<double> depth_m;
};

nlohmann::json to_json(const analysis::TrimResult& t, const analysis::TrimRequest& q) {
  nlohmann::json j = {
      {"feasible", t.feasible},
      {"trim_point", q.point == analysis::TrimPoint::mid_band ? "mid-band"
                     : q.point == analysis::TrimPoint::depth  ? "depth"
                                                              : "launch"},
      {"density_kg_m3", t.density_kg_m3},
      {"neutral_mass_kg", t.neutral_mass_kg},
      {"rest_mass_kg", t.rest_mass_kg},
      {"ballast_mass_kg", t.ballast_mass_kg},
      {"ballast_station_m", t.ballast_station_m},
      {"ballast_position_m", {t.ballast_station_m, t.ballast_y_m, t.ballast_z_m}},
      {"mass_kg", t.mass_kg},
      {"center_of_gravity_m",
       {t.center_of_gravity_m.x(), t.center_of_gravity_m.y(), t.center_of_gravity_m.z()}},
      {"moving_mass_mid_x_m", t.moving_mass_mid_x_m},
      {"shallow_depth_m", q.shallow_depth_m},
      {"deep_depth_m", q.deep_depth_m},
      {"density_span_kg_m3", t.density_span_kg_m3},
      {"neutral_mass_span_g", t.neutral_mass_span_kg * 1e3},
      {"control_margin_g", t.control_margin_kg * 1e3},
      {"required_half_range_g", t.required_half_range_kg * 1e3},
      {"available_half_range_g", t.available_half_range_kg * 1e3},
      {"engine_covers_band", t.engine_covers_band}};
  if (t.depth_m) j["depth_m"] = *t.depth_m;
  if (!t.feasible) j["reason"] = t.reason;
  return j;
}

void print_human(const analysis::TrimResult& t, const analysis::TrimRequest& q,
                 const std::string& name) {
  const std::string point =
      q.point == analysis::TrimPoint::mid_band
          ? fmt::format("the middle of the {:.0f}-{:.0f} m band's neutral mass", q.shallow_depth_m,
                        q.deep_depth_m)
      : q.point == analysis::TrimPoint::depth
          ? fmt::format("{:.1f} m ({:.3f} kg/m3)", q.depth_m, t.density_kg_m3)
          : fmt::format("the surface in {:.3f} kg/m3 water", q.launch_density_kg_m3);
  std::cout << fmt::format(
      "Trim of {}: neutral at {}, level with the moving mass at mid-travel\n\n", name, point);
  if (!t.feasible) {
    std::cout << "  cannot be trimmed: " << t.reason << '\n';
    return;
  }
  std::cout << fmt::format(
      "  neutral mass rho*V:        {:9.3f} kg\n"
      "  vehicle without ballast:   {:9.3f} kg\n"
      "  ballast:                   {:9.3f} kg at station {:.4f} m, {:.0f} mm below the axis\n"
      "  trimmed CG (body, mid-travel): x {:+.2f} mm, z {:+.2f} mm (below the CB)\n\n"
      "  band {:.0f}-{:.0f} m: density span {:.3f} kg/m3, neutral-mass span {:.1f} g\n"
      "  engine half-range needed:  {:7.1f} g (worst |m_n(z) - m| + {:.1f} g margin)\n"
      "  engine half-range:         {:7.1f} g  -> {}\n\n"
      "vehicle:\n  ballast: {{mass_kg: {:.4f}, position_m: [{:.4f}, {:.4f}, {:.4f}]}}\n",
      t.neutral_mass_kg, t.rest_mass_kg, t.ballast_mass_kg, t.ballast_station_m,
      t.ballast_z_m * 1e3, t.center_of_gravity_m.x() * 1e3, t.center_of_gravity_m.z() * 1e3,
      q.shallow_depth_m, q.deep_depth_m, t.density_span_kg_m3, t.neutral_mass_span_kg * 1e3,
      t.required_half_range_kg * 1e3, t.control_margin_kg * 1e3, t.available_half_range_kg * 1e3,
      t.engine_covers_band ? "covers the band" : "does NOT cover the band", t.ballast_mass_kg,
      t.ballast_station_m, t.ballast_y_m, t.ballast_z_m);
}

const bool registered = register_command(
    {"trim", "Ballast mass and station that make the glider neutral and level", 63,
     [](CLI::App& sub) -> Action {
       auto opts = std::make_shared<Options>();
       sub.footer(
           "Default: neutral at the middle of the yo-yo band's neutral mass (the smallest "
           "engine). The ballast is vehicle.ballast (its height kept); the trimmed vehicle is "
           "level with the moving mass at mid-travel and the engine at neutral.");
       add_run_options(sub, opts->run);
       auto* l = sub.add_option("--launch-density-kg-m3", opts->launch_density,
                                "Neutral at the surface in water of this density")
                     ->check(CLI::Range(950.0, 1100.0));
       auto* d = sub.add_option("--depth-m", opts->depth_m, "Neutral at this depth of the ocean")
                     ->check(CLI::Range(0.0, 11000.0));
       l->excludes(d);
       return [opts]() -> int {
         const io::RunTree tree = load_run(opts->run);
         const io::SimRun run = io::read_sim_run(tree);
         const sim::Model& m = run.model;
         analysis::TrimRequest q;
         q.shallow_depth_m = m.control.yoyo.climb_depth_m;
         q.deep_depth_m = m.control.yoyo.dive_depth_m;
         q.pitch_rad = m.control.yoyo.pitch_rad;
         if (opts->launch_density) {
           q.point = analysis::TrimPoint::launch;
           q.launch_density_kg_m3 = *opts->launch_density;
         } else if (opts->depth_m) {
           q.point = analysis::TrimPoint::depth;
           q.depth_m = *opts->depth_m;
         }
         const analysis::TrimResult t = analysis::trim(*m.vehicle, m.hydro, *m.ocean, q);
         if (opts->run.json)
           print_json(to_json(t, q));
         else
           print_human(t, q, m.vehicle->name);
         return t.feasible ? 0 : 1;
       };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_trim
