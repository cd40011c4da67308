// Report documents: what `glidekit hydro`, `glidekit steady` and `glidekit ocean` compute, as
// JSON documents built by one function each. The CLI prints them (as JSON with --json, as
// tables otherwise) and the Python module returns them, so both give the same numbers and the
// same error messages.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/io/run_file.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::study {

/// The tree a vehicle command reads: `run` with `sets` applied (the default run when null), or,
/// with `vehicle` (a built-in name or a YAML file), a tree whose only section is that vehicle.
/// `command` names the subcommand in the error for giving both.
io::RunTree vehicle_tree(const io::RunTree* run, const std::string& vehicle,
                         const std::vector<std::string>& sets, const char* command);

/// The water and speed of `glidekit hydro`'s drag breakdown.
struct DragQuery {
  double speed_m_s = 0.5;
  double temperature_c = 10.0;  // for the viscosity (ocean/viscosity.hpp)
  double salinity_psu = 35.0;
};
/// Water `glidekit hydro`'s drag breakdown assumes for the viscosity by default.
inline constexpr double kDefaultTemperatureC = 10.0;
inline constexpr double kDefaultSalinityPsu = 35.0;

/// (vehicle section, rho, drag query) => geometry, mass properties, coefficients and the
/// drag breakdown of a straight run at the query's speed (`glidekit hydro`; `drag_breakdown`
/// is null for a model without a drag build-up).
nlohmann::json hydro_doc(const io::RunTree& tree, double rho_kg_m3, const DragQuery& q = {});

struct SteadyRequest {
  std::vector<double> net_mass_kg, net_buoyancy_pct, net_volume_cc;
  std::vector<double> pitch_deg, glide_angle_deg, speed_m_s;
  std::string optimize;  // "" or "horizontal-speed"
  bool both = false;     // also the mirrored rows
  std::optional<double> density_kg_m3;
  /// Steady turns (sim/steady_turn): rudder (actuator sign, positive to starboard) and
  /// moving-mass roll angles, deg; each combination with each glide. Empty: wings level.
  std::vector<double> rudder_deg, roll_deg;
  /// The glide at this depth of the run's ocean: its density (unless density_kg_m3), its
  /// temperature and salinity (the viscosity) and the hull compressed to its pressure and
  /// temperature, as the 6-DOF flies there. Unset: the surface water, the hull at its
  /// reference volume.
  std::optional<double> depth_m;
};
/// The request's own consistency (before any run is loaded); InputError when inconsistent.
void check_steady_request(const SteadyRequest& q);
/// (vehicle [and ocean] sections, request) => one row per requested steady glide (and per
/// rudder and roll angle when a turn is requested: then the row is the steady spiral with
/// turn_rate_deg_s, turn_radius_m, roll_deg and sideslip_deg, flown by the 6-DOF in the same
/// water and with the same hull as the straight glide). The water is the run's ocean (the
/// default run's when `vehicle_only` or the tree has no ocean section) at the request's
/// depth_m, else at the surface: its temperature and salinity give the viscosity, its density
/// the density unless the request gives one; `water`, `density_source` and
/// `viscosity_source` say which. Each feasible row says whether its engine volume is within
/// the engine's +-range (`within_engine_range`, `engine_beyond_range_cc`).
nlohmann::json steady_doc(const io::RunTree& tree, bool vehicle_only, const SteadyRequest& q);

struct OceanRequest {
  std::optional<double> vehicle_mass_kg, vehicle_volume_m3, step_m;
  bool rigid_hull = false;
};
/// (ocean [and vehicle] sections) => the water column and a vehicle's buoyancy change.
nlohmann::json ocean_doc(const io::RunTree& tree, const OceanRequest& q);

}  // namespace glidekit::study
