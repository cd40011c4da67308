// HydroModel: the one interface the dynamics and the steady-glide solver consume, whichever
// hydrodynamic model a vehicle selects (`prestero`, `coefficients`, `lift-drag`).
//
// Frames and origin: body frame, x forward, y starboard, z down (Fossen 2021, sec. 2.1), with
// its origin at the hull's centre of buoyancy CB (Prestero 2001, sec. 3.1). nu_r is the
// velocity relative to the water, nu_r = nu - nu_c (Fossen 2021, eq. 10.3).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "glidekit/core/types.hpp"

namespace glidekit::hydro {

/// Control-surface state seen by the hydrodynamics (rad; positive by Prestero 2001 sec. 3.5:
/// rudder delta_r positive turns the nose to port... see the model's docs).
struct Surfaces {
  double rudder_rad = 0.0;    // delta_r
  double elevator_rad = 0.0;  // delta_s (stern planes); gliders usually have none: 0
};

class HydroModel {
 public:
  virtual ~HydroModel() = default;
  virtual std::string_view name() const = 0;

  /// M_A, the 6x6 added-mass matrix at density rho (Fossen 2021, eq. 6.53: M_A = -[X_udot ...]),
  /// symmetric positive semi-definite, about the body origin (CB).
  virtual Matrix6 added_mass(double rho_kg_m3) const = 0;

  /// (nu_r, rho, nu, surfaces) => tau: every hydrodynamic force and moment on the body about
  /// the body origin, at the water's density rho and kinematic viscosity nu (m^2/s, for
  /// Reynolds-dependent drag: ocean/viscosity.hpp), EXCEPT the added-mass inertia (M_A nu_r_dot)
  /// and the added-mass Coriolis-centripetal term C_A(nu_r) nu_r, which the caller forms from
  /// added_mass() (Fossen 2021, eq. 6.43). Includes damping, lift, fin forces. Allocation-free,
  /// noexcept.
  virtual Vector6 forces(const Vector6& nu_r, double rho_kg_m3, double nu_m2_s,
                         const Surfaces& surfaces) const noexcept = 0;

  /// Named coefficients for reporting (`glidekit hydro`), SI units, at density rho.
  virtual std::vector<std::pair<std::string, double>> report(double rho_kg_m3) const = 0;
};

/// C_A(nu_r) nu_r from M_A (Fossen 2021, eq. 6.43, skew-symmetric form with
/// [A11 A12; A21 A22] = M_A): returned as the force term on the left-hand side of
/// M nu_r_dot + C_A(nu_r) nu_r + ... = tau. Allocation-free.
Vector6 coriolis_added_mass(const Matrix6& M_A, const Vector6& nu_r) noexcept;

}  // namespace glidekit::hydro
