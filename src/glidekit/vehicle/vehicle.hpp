// The vehicle: geometry and mass properties derived from its description (immutable).
//
// Frames: body frame x forward, y starboard, z down (Fossen 2021, sec. 2.1) with its origin
// at the centre of buoyancy CB of the displaced volume at neutral engine (Prestero 2001,
// sec. 3.1). In YAML, positions along the hull are stations measured aft from the nose tip
// (`station_m`) and 3-vectors are `position_m: [station, y, z]`; they are converted to body
// coordinates (x = station_CB - station) once, here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/core/types.hpp"

namespace glidekit::vehicle {

/// Myring (1976) body of revolution, parameters as in Prestero 2001, Table 2.1 / eqs. 2.1-2.3.
struct MyringParams {
  double a_m = 0;         // nose length
  double a_offset_m = 0;  // nose offset
  double b_m = 0;         // mid-body length
  double c_m = 0;         // tail length
  double c_offset_m = 0;  // tail offset
  double n = 2;           // nose shape exponent
  double theta_rad = 0;   // tail half-angle
  double d_m = 0;         // maximum diameter
};

/// Radius against station s (m aft of the nose tip), from a Myring profile or a table.
class HullProfile {
 public:
  static HullProfile myring(const MyringParams& p);
  /// Piecewise-linear radius table; stations strictly increasing from 0.
  static HullProfile table(std::vector<double> station_m, std::vector<double> radius_m);

  double length() const { return length_; }
  double radius(double s) const;  // 0 outside [0, length]
  bool is_myring() const { return myring_.has_value(); }
  const std::optional<MyringParams>& myring_params() const { return myring_; }
  /// The table's stations (empty for a Myring profile).
  const std::vector<double>& table_stations() const { return station_; }

 private:
  double length_ = 0;
  std::optional<MyringParams> myring_;
  std::vector<double> station_, radius_;
};

/// Integrated hull properties (Prestero 2001, Table A.1).
struct HullProperties {
  double length_m = 0;
  double max_diameter_m = 0;
  double volume_m3 = 0;
  double wetted_area_m2 = 0;
  double frontal_area_m2 = 0;
  double projected_area_m2 = 0;             // planform (side) area, integral of 2r ds
  double center_of_buoyancy_station_m = 0;  // volume centroid, aft of nose
};
HullProperties hull_properties(const HullProfile& hull);

/// A pair of lifting surfaces (wings, horizontal or vertical tail fins / rudder).
struct LiftingSurface {
  std::string name;
  bool vertical = false;  // true: acts in the x-y plane (rudder, vertical fins)
  double span_m = 0;      // tip to tip of the pair (including the hull between the roots)
  double root_chord_m = 0;
  double tip_chord_m = 0;
  double sweep_rad = 0;           // quarter-chord sweep
  double planform_area_m2 = 0;    // both panels
  double aspect_ratio = 0;        // span^2 / area
  double lift_slope_per_rad = 0;  // c_L_alpha of the pair
  Vector3 r_m = Vector3::Zero();  // quarter-chord point of the mean chord, body frame
  bool movable = false;           // a rudder / elevator
  double max_deflection_rad = 0;
  // Added by the vehicle module (derived geometry used by the hydrodynamic estimates):
  bool is_wing = false;       // from `wings:` (else `fins:`); selects the added-mass method
  int panels = 2;             // 2: a symmetric pair about the hull; 1: a single fin
  double root_radius_m = 0;   // hull radius at the root quarter-chord
  double semispan_m = 0;      // tip distance from the hull axis (Prestero's a_fin)
  double exposed_span_m = 0;  // one panel, root to tip (semispan - root radius)
  double mean_chord_m = 0;    // planform area / exposed span, per panel
  double x_leading_m = 0;     // body x of the mean chord's leading edge (strip limits)
  double x_trailing_m = 0;    // body x of the mean chord's trailing edge
};

/// (taper) trapezoidal panels => the geometry of a surface. `station_le_m` is the station of
/// the root chord's leading edge; `z_m` its body z; `sweep_rad` the quarter-chord sweep.
struct SurfaceSpec {
  std::string name;
  bool is_wing = false;
  bool vertical = false;
  int panels = 2;
  double span_m = 0;  // pair: tip to tip; single fin: tip distance from the hull axis
  double root_chord_m = 0, tip_chord_m = 0, sweep_rad = 0;
  double station_le_m = 0, z_m = 0;
  std::optional<double> lift_slope_per_rad;
  bool movable = false;
  double max_deflection_rad = 0;
};
/// (spec, hull, origin station) => LiftingSurface, with its lift slope when not given
/// (wings: Helmbold/DATCOM, fins: Prestero 2001 eq. 4.x, see the functions below).
LiftingSurface make_lifting_surface(const SurfaceSpec& spec, const HullProfile& hull,
                                    double origin_station_m);
/// Wing lift-curve slope, per rad, from aspect ratio and quarter-chord sweep (Helmbold/DATCOM,
/// as used for Slocum by Merckelbach et al. 2019): a = 2 pi AR / (2 + sqrt(AR^2 (1 + tan^2) + 4)).
double helmbold_lift_slope(double aspect_ratio, double sweep_rad) noexcept;
/// Low-aspect-ratio fin lift slope, per rad (Prestero 2001, sec. 4.6, after Hoerner & Borst
/// 1985): c_La = [1/(2 a0 pi) + 1/(pi AR_e)]^-1 with a0 = 0.9.
double prestero_fin_lift_slope(double effective_aspect_ratio) noexcept;

/// Inertia of a solid box of mass m and sides (lx, ly, lz) about its own CG, body axes.
Matrix3 box_inertia(double mass_kg, const Vector3& sides_m) noexcept;

struct MassComponent {
  std::string name;
  double mass_kg = 0;
  Vector3 r_m = Vector3::Zero();            // its CG, body frame
  Matrix3 inertia_kg_m2 = Matrix3::Zero();  // about its own CG (a box's, or zero for a point)
};

/// Internal moving mass (pitch by sliding along x, roll by rotating about x).
struct MovingMass {
  double mass_kg = 0;
  double x_min_m = 0, x_max_m = 0;  // travel limits of its CG, body frame x
  double y_m = 0, z_m = 0;          // CG offset at zero roll angle, body frame
  double roll_radius_m = 0;         // 0: no roll rotation
  double max_roll_rad = 0;
};

struct BuoyancyEngine {
  double range_m3 = 0;            // +/- half-range of displaced volume
  Vector3 r_m = Vector3::Zero();  // where the displaced volume changes, body frame
};

struct Thruster {
  Vector3 r_m = Vector3::Zero();
  Vector3 axis = Vector3::UnitX();  // unit vector, body frame
};

/// How the vehicle turns (`steering:` in the vehicle YAML): a movable vertical fin (Slocum, the
/// [Seed]'s glider), or rolling the battery pack about the hull axis so the lift vector
/// banks (Seaglider; Eriksen et al. 2001); none: it holds no heading.
enum class Steering { none, rudder, roll };

/// A drag-only appendage (antenna mast, thruster housing, CTD, sensors): drag
/// D = 1/2 rho (C_D A) u|u| along -x at its position, so an offset one adds a moment
/// (hydro/drag_buildup.hpp). `cd_area_m2` is C_D times its own reference area.
struct Appendage {
  std::string name;
  double cd_area_m2 = 0;
  Vector3 r_m = Vector3::Zero();  // body frame
};

/// A battery made of cells (`vehicle.battery` with `cell_mass_kg` and `packs:`): its cells
/// weigh, so a change of `cells` moves the mass and the CG as well as the energy. The fixed
/// packs are mass components (in `components` and the fixed totals); the moving pack, when
/// there is one, is the moving mass. The energy is read by actuators::read_battery.
struct BatteryLayout {
  std::int64_t cells = 0;         // all packs
  double cell_mass_kg = 0;        // one cell, with its share of the pack's wiring and frame
  std::int64_t moving_cells = 0;  // in the moving pack (0: none)
  double mass_kg() const { return static_cast<double>(cells) * cell_mass_kg; }
};

struct Vehicle {
  std::string name;
  HullProfile hull;
  HullProperties hull_properties;
  double hull_compressibility_per_dbar = 0;  // fraction of volume lost per dbar
  double thermal_expansion_per_c = 0;        // fraction of volume gained per degC
  double reference_temperature_c = 10;
  double origin_station_m = 0;      // station of the body origin (the CB), m aft of the nose
  double displaced_volume_m3 = 0;   // hull + appendages at neutral engine, surface, T_ref
  Vector3 r_b_m = Vector3::Zero();  // centre of buoyancy of that volume (origin: ~0)
  std::vector<LiftingSurface> surfaces;
  std::vector<Appendage> appendages;

  std::vector<MassComponent> components;  // fixed masses (the moving mass excluded)
  /// The trim ballast (`vehicle.ballast`), also one of `components`; the mass and station
  /// `glidekit trim` sets (analysis/trim.hpp). nullopt: the vehicle names none.
  std::optional<MassComponent> ballast;
  std::optional<BatteryLayout> battery;  // cells that weigh; nullopt: energy only (or none)
  double fixed_mass_kg = 0;
  Vector3 r_g_fixed_m = Vector3::Zero();          // CG of the fixed masses
  Matrix3 inertia_fixed_kg_m2 = Matrix3::Zero();  // fixed masses, about the body origin

  MovingMass moving_mass;
  BuoyancyEngine buoyancy_engine;
  std::optional<Thruster> thruster;
  Steering steering = Steering::none;

  double mass_kg() const { return fixed_mass_kg + moving_mass.mass_kg; }
  /// Body x of a station (x forward, origin at the CB).
  double x_of_station(double station_m) const { return origin_station_m - station_m; }
};

/// Mass excess m - rho V at neutral engine (positive sinks), kg.
double mass_excess_kg(const Vehicle& v, double rho_kg_m3) noexcept;
/// Moving-mass travel x (body frame) that puts the total CG x on the CB's (0); clamped to the
/// travel limits. With no moving mass, 0.
double neutral_moving_mass_x(const Vehicle& v) noexcept;

/// Moving-mass CG in body frame for travel x and roll angle (rad), with its roll radius: the
/// CG turns on a circle of radius R about (y_m, z_m - R), so positive roll moves it to
/// starboard: (x, y_m + R sin(roll), z_m - R (1 - cos(roll))).
Vector3 moving_mass_position(const MovingMass& mm, double x_m, double roll_rad) noexcept;
/// Total CG and inertia about the body origin with the moving mass at r_mm (point mass).
Vector3 center_of_gravity(const Vehicle& v, const Vector3& r_mm) noexcept;
Matrix3 inertia_about_origin(const Vehicle& v, const Vector3& r_mm) noexcept;

}  // namespace glidekit::vehicle
