// A run file => sim::Model: sections vehicle, ocean, mission, simulation, output.
//
// vehicle     vehicle::read_vehicle; `hydro:` hydro::read_hydro_model at the surface density;
//             `buoyancy_engine`, `moving_mass`, `thruster`, `rudder`, `hotel`, `battery` maps
//             give the actuators' performance keys (actuators/*.hpp; absent: defaults).
// ocean       io::read_ocean.
// mission     control::read_control (yoyo, pitch_control, heading_deg, heading_control,
//             thruster); io::read_mission_params (start_utc, waypoints, surfacing, aborts).
// simulation  this file's keys (docs/dynamics.md has the table):
//               integrator: rk4 | dopri5       (rk4)
//               step_s                         (0.25; the adaptive integrator's largest step)
//               abs_tol, rel_tol               (1e-8, 1e-7; dopri5 only)
//               controller_rate_hz             (1; control::read_controller_rate_hz)
//               output_interval_s              (1)
//               duration_s                     (none: until the mission's cycles are done)
//               max_duration_s                 (7776000 = 90 days)
//               initial_depth_m                (the yo-yo's shallow inflection depth)
//               initial_heading_deg            (the mission's heading, else 0)
//               max_pitch_deg, max_roll_deg, max_speed_m_s   (80, 60, 5: the envelope)
//               max_angle_of_attack_deg (90: beyond, it flies tail first), checked above
//               min_speed_for_angle_of_attack_m_s (0.2: at rest the flow angle means nothing)
//               step_s: when absent, 0.25 s or less where the vehicle's fastest mode needs it
//               water_table_step_m             (0.25; at least 0.01)
//             every key has a physical range (docs/config-keys.md); depths are within the
//             ocean (11 000 m), above the vehicle's depth_rating_m when it states one, and a
//             depth below the profile's last level needs ocean.profile.extrapolate: hold.
// output      dir (none: nothing written unless --out), time_series_csv, netcdf, cycles_csv,
//             summary_json (each true).
// The moving-mass feed-forward of the pitch controller is the steady-glide trim
// (analysis::SteadyGlide) for each phase's engine volume and target pitch, at the density of
// the middle of the yo-yo band.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>

#include "glidekit/io/run_file.hpp"
#include "glidekit/mission/mission.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::io {

struct OutputSettings {
  std::optional<std::filesystem::path> dir;
  bool time_series_csv = true;
  bool netcdf = true;
  bool cycles_csv = true;
  bool summary_json = true;
};

/// Command-line overrides of the run file.
struct SimOverrides {
  std::optional<std::int64_t> cycles;
  std::optional<double> duration_s;
  std::optional<std::filesystem::path> out_dir;
};

struct SimRun {
  sim::Model model;  // finalize()d
  OutputSettings output;
  mission::MissionParams mission;  // the mission keys `glidekit plan` flies (mission_config.hpp)
};

/// The `vehicle:` section as every command reads it (simulate, sweep, hydro, steady, calibrate,
/// the Python module): vehicle::read_vehicle, the `hydro:` model at `rho_kg_m3`, and the
/// actuators' performance keys (buoyancy_engine, moving_mass, rudder, thruster, hotel,
/// battery; absent: defaults). One reader, so that a key valid for one command is valid for
/// all, and the unknown-key check sees the same section everywhere.
struct VehicleConfig {
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  std::shared_ptr<const hydro::HydroModel> hydro;
  actuators::ActuatorParams actuators;
  /// `vehicle.depth_rating_m`: the deepest the pressure hull may go, when the vehicle file
  /// states it; a mission below it is refused (read_sim_run).
  std::optional<double> depth_rating_m;
  /// `vehicle.altimeter_range_m`: how far the altimeter sees the bottom (default 30 m,
  /// docs/bathymetry.md).
  double altimeter_range_m = 30.0;
};
VehicleConfig read_vehicle_config(cfg::Reader& vr, double rho_kg_m3);

/// Whether the run wrote the section (or --set changed it), as opposed to leaving it out:
/// io::load_run fills a left-out section from the default run (io/run_file.cpp).
bool section_given(const RunTree& run, std::string_view name);

/// Reads every section, applies the overrides, checks unknown keys, finalizes the model.
/// Throws InputError naming file:line:column and key.
SimRun read_sim_run(const RunTree& run, const SimOverrides& overrides = {});

}  // namespace glidekit::io
