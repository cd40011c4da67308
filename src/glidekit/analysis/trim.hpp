// Trim and ballast: the ballast mass and station that make a glider neutral in a chosen water
// (a depth of its sea, the launch water, or the middle of its yo-yo band) and level, its CG
// under the CB with the moving mass at mid-travel and the engine at neutral; then whether the
// engine's half-range covers the sea's density span about that trim.
//
// With the rest of the vehicle (every mass but the ballast, the moving mass at mid-travel
// x_mid) of mass m_r and first moment S_r = sum_i m_i r_i, and the neutral mass at the trim
// point m_n = rho_t V(p_t, T_t) (V(p, T) = V0 exp(-kappa p + alpha_T (T - T_ref)), the hull
// model of analysis/buoyancy_budget.hpp, after Eriksen et al. 2001):
//   neutral (net mass zero):       m_r + m_b = m_n                   =>  m_b = m_n - m_r
//   level (pitch moment zero at theta = 0, engine at neutral):
//     M_gb(0) = -m g x_g + rho g V x_B = 0 with m = rho V  =>  x_g = x_B
//     (S_r,x + m_b x_b) / m_n = x_B                                    =>  x_b = (m_n x_B - S_r,x)
//     / m_b
// The moment is analysis/steady_glide.hpp's M_gb (Leonard & Graver 2001, sec. IV) at zero
// pitch and zero net mass: Graver 2005, ch. 5, sizes the ballast and places the moving mass
// for a desired glide; at zero speed that design problem reduces to the two lines above. The
// [Seed]'s glider is laid out the same way: 60 kg neutral at the surface with the engine at
// neutral and the 10 kg battery centred on its 15 cm travel. The ballast's height z_b is kept
// (the layout's), and the result must leave the CG below the CB (z_g > z_B, a righting moment).
//
// Engine check (buoyancy_budget.hpp's argument with the ballast as trimmed): an engine of
// half-range h (as mass, rho_0 dV at the surface) dives and climbs everywhere in the band with
// the control margin m_c iff   h >= max_z |m_n(z) - m| + m_c,   m = m_r + m_b.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "glidekit/actuators/buoyancy_engine.hpp"
#include "glidekit/analysis/buoyancy_budget.hpp"
#include "glidekit/hydro/hydro_model.hpp"
#include "glidekit/ocean/ocean.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::analysis {

enum class TrimPoint {
  mid_band,  // m = (max m_n + min m_n) / 2 over the yo-yo band: the smallest engine needed
  depth,     // neutral at `depth_m` of the ocean
  launch     // neutral at the surface in water of `launch_density_kg_m3`
};

struct TrimRequest {
  TrimPoint point = TrimPoint::mid_band;
  double depth_m = 0;
  double launch_density_kg_m3 = 1025;
  double shallow_depth_m = 10;  // the yo-yo band (for mid_band and the engine check)
  double deep_depth_m = 200;
  double pitch_rad = 35 * kDegToRad;       // for the control margin (buoyancy_budget)
  double min_horizontal_speed_m_s = 0.15;  // defines the control margin
  double engine_range_m3 = 0;              // the engine's half-range (vehicle's by default)
  /// Height of the ballast when the vehicle names none (body z, down); else the vehicle's.
  double ballast_z_m = 0;
};

struct TrimResult {
  bool feasible = false;
  std::string reason;  // why not, when not feasible
  // The trim point.
  double density_kg_m3 = 0;
  double neutral_mass_kg = 0;  // m_n
  std::optional<double> depth_m;
  // The ballast.
  double rest_mass_kg = 0;  // m_r
  double ballast_mass_kg = 0;
  double ballast_x_m = 0;  // body frame
  double ballast_station_m = 0;
  double ballast_y_m = 0;
  double ballast_z_m = 0;
  // The trimmed vehicle.
  double mass_kg = 0;
  Vector3 center_of_gravity_m = Vector3::Zero();  // moving mass at mid-travel
  double moving_mass_mid_x_m = 0;
  // Engine against the band.
  double density_span_kg_m3 = 0;       // max - min over the band
  double neutral_mass_span_kg = 0;     // max m_n - min m_n
  double required_half_range_kg = 0;   // max |m_n(z) - m| + m_c
  double available_half_range_kg = 0;  // rho_0 * engine range
  double control_margin_kg = 0;
  bool engine_covers_band = false;
};

/// (vehicle, ocean, request) => the ballast. Never throws for a design that cannot be trimmed
/// (feasible = false and the reason); RunError when the band is outside the ocean profile.
TrimResult trim(const vehicle::Vehicle& v, std::shared_ptr<const hydro::HydroModel> hydro,
                const ocean::Ocean& ocean, const TrimRequest& req);

/// The vehicle with its ballast replaced by the trim's (added when it named none).
vehicle::Vehicle trimmed_vehicle(const vehicle::Vehicle& v, const TrimResult& t);

}  // namespace glidekit::analysis
