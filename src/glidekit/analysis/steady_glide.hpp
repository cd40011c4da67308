// Steady wings-level glide in the vertical plane, for any HydroModel.
//
// References:
//   Leonard & Graver 2001: N. E. Leonard and J. G. Graver, "Model-based feedback control of
//     autonomous underwater gliders", IEEE J. Oceanic Eng. 26(4): steady glide equations
//     (sec. IV) and the Slocum-like check (validation.md sec. 3).
//   Graver 2005: J. G. Graver, PhD thesis, Princeton, ch. 5 (glider design: the steady glide
//     solved for the ballast and the moving-mass position that trim a desired glide).
//   Fossen 2021: C_A(nu_r) (eq. 6.43), g(eta) (eq. 4.6).
//
// Conventions: body axes x forward, z down; angles in rad, negative diving, positive
// climbing: pitch theta, angle of attack alpha = atan2(w, u), glide (path) angle
// xi = theta - alpha. Net mass m0 = m - rho V_displaced, positive sinks. Vertical speed is
// V sin(xi) (negative diving), horizontal speed V cos(xi) >= 0.
//
// Equations. With nu_r = V (cos alpha, 0, sin alpha, 0, 0, 0) the hydrodynamic force and
// moment on the body are tau_h = forces(nu_r) - C_A(nu_r) nu_r (the Munk moment included);
// (X, Z, M) are its surge, heave and pitch parts. The net weight m0 g acts along the body
// direction of down, (-sin theta, 0, cos theta) (Fossen 2021, eq. 4.6), so the steady glide is
//   X cos(theta) + Z sin(theta) = 0                 (no horizontal force)
//   m0 g = X sin(theta) - Z cos(theta)              (vertical force balance)
//   M + M_gb(theta, x_mm) = 0                       (pitch trim)
// with the gravity and buoyancy moment about the body origin
//   M_gb = -m g (x_g cos(theta) + z_g sin(theta))
//          + rho g [V_d (x_b cos(theta) + z_b sin(theta)) + dV (x_e cos(theta) + z_e sin(theta))]
// (Leonard & Graver 2001, sec. IV: -m_bar g (r_P1 cos(theta) + r_P3 sin(theta)) for a moving
// mass alone), where r_g = center_of_gravity(v, moving mass at x_mm), V_d and r_b the neutral
// displaced volume and its centre, and dV = (m - m0) / rho - V_d the volume the buoyancy
// engine (at r_e) adds. M_gb is linear in x_mm, which is solved directly.
//
// Numerics: alpha is bracketed on a 0.5 deg grid over +-45 deg (plus the alpha of the
// shallowest glide, so near-tangent roots are not missed) and refined with TOMS 748; where a
// request has two equilibria (a low-alpha, efficient one and a high-alpha one), the solution
// with the smallest |alpha| is returned. V is bracketed from a V^2 estimate and refined with
// TOMS 748, each speed iterate starting from the previous root (continuation). Glide angles
// are optimized with Brent's method after a 2 deg grid.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "glidekit/core/types.hpp"
#include "glidekit/hydro/hydro_model.hpp"
#include "glidekit/vehicle/vehicle.hpp"

namespace glidekit::analysis {

/// One steady glide. When `feasible` is false, `reason` says why and every number is NaN.
struct GlideSolution {
  bool feasible = false;
  std::string reason;
  double speed_m_s = 0;
  double horizontal_speed_m_s = 0;
  double vertical_speed_m_s = 0;  // V sin(xi): negative diving
  double angle_of_attack_rad = 0;
  double pitch_rad = 0;
  double glide_angle_rad = 0;
  double net_mass_kg = 0;
  /// Moving-mass CG x (body frame) that trims the pitching moment; nullopt when the vehicle
  /// has no moving mass.
  std::optional<double> moving_mass_position_m;
  /// Volume the buoyancy engine displaces beyond the neutral volume V_d (m^3).
  double engine_volume_m3 = 0;
};

/// The shallowest steady glide of one direction (its |xi| is the minimum).
struct ShallowestGlide {
  bool feasible = false;
  std::string reason;
  double glide_angle_rad = 0;
  double angle_of_attack_rad = 0;
};

enum class Direction { Dive, Climb };

class SteadyGlide {
 public:
  /// The vehicle, its hydrodynamics and the water it glides in: density (kg/m^3) and
  /// kinematic viscosity (m^2/s, ocean::kinematic_viscosity; for Reynolds-dependent drag).
  SteadyGlide(const vehicle::Vehicle& v, std::shared_ptr<const hydro::HydroModel> model,
              double rho_kg_m3, double nu_m2_s);

  /// (a) (m0, theta) => V, alpha, xi, trim.
  GlideSolution from_net_mass_and_pitch(double net_mass_kg, double pitch_rad) const;
  /// (a) (m0, xi) => V, alpha, theta, trim.
  GlideSolution from_net_mass_and_glide_angle(double net_mass_kg, double glide_angle_rad) const;
  /// (b) (V, xi) => m0, alpha, theta and the moving-mass position (Graver's design problem).
  GlideSolution from_speed_and_glide_angle(double speed_m_s, double glide_angle_rad) const;
  /// (c) the glide angle that maximizes V cos(xi) for this m0 (m0 > 0 dives, m0 < 0 climbs).
  GlideSolution max_horizontal_speed(double net_mass_kg) const;
  /// (c) the shallowest steady glide, evaluated at speed V (independent of V when the forces
  /// scale with V^2; with Reynolds-dependent friction, `prestero`, it varies slowly with V).
  ShallowestGlide shallowest_glide(Direction dir, double speed_m_s = 0.5) const;

  double density() const { return rho_; }
  double viscosity() const { return nu_; }

 private:
  struct Hydro {
    double X, Z, M;
  };
  struct Trim {
    double alpha, theta, m0;
  };
  Hydro hydro_at(double alpha, double V) const;
  double branch_glide_angle(double alpha, double V, int s) const;
  std::optional<double> alpha_of_shallowest(double V, int s) const;
  template <class ThetaOf>
  std::optional<Trim> solve_alpha(double V, int s, ThetaOf theta_of, std::optional<double> extra,
                                  std::optional<double> hint) const;
  std::optional<Trim> trim_fixed_xi(double V, double xi, int s, std::optional<double> hint) const;
  std::optional<Trim> trim_fixed_theta(double V, double theta, int s,
                                       std::optional<double> hint) const;
  template <class Inner>
  std::optional<std::pair<double, Trim>> solve_speed(double m0, Inner inner) const;
  GlideSolution finish(double V, const Trim& t) const;

  vehicle::Vehicle v_;
  std::shared_ptr<const hydro::HydroModel> model_;
  double rho_;
  double nu_;
  Matrix6 M_A_;
};

}  // namespace glidekit::analysis
