// CoefficientModel: a HydroModel from a Prestero/Fossen coefficient set (`model: prestero`,
// coefficients estimated from the geometry, and `model: coefficients`, given directly).
//
// References:
//   Prestero 2001: T. Prestero, "Verification of a six-degree of freedom simulation model for
//     the REMUS autonomous underwater vehicle", MSc thesis, MIT/WHOI. Force sums eqs. 3.x
//     (sec. 3.8, "Total vehicle forces") and the added-mass cross terms of sec. 4.3.
//   Fossen 2021: T. I. Fossen, "Handbook of Marine Craft Hydrodynamics and Motion Control",
//     2nd ed., Wiley. M_A (eq. 6.53) and C_A(nu_r) (eq. 6.43).
//
// Added-mass bookkeeping. The set stores Prestero's *totals*: e.g. X_wq = Z_wdot is a pure
// added-mass term, M_uw = body-lift moment + Munk moment -(Z_wdot - X_udot), Y_ur = X_udot +
// fin part. The dynamics adds -C_A(nu_r) nu_r from M_A itself, so forces() contains only what
// is left after subtracting the part of each total that -C_A(nu_r) nu_r produces. With
// m11 = -X_udot, m22 = -Y_vdot, m33 = -Z_wdot, m44 = -K_pdot, m55 = -M_qdot, m66 = -N_rdot,
// m26 = -(Y_rdot + N_vdot)/2, m35 = -(Z_qdot + M_wdot)/2, expanding Fossen eq. 6.43 gives
//   -C_A nu_r = [ m22 vr + m26 rr - m33 wq - m35 qq,
//                 m33 wp + m35 pq - m11 ur,
//                 m11 uq - m22 vp - m26 rp,
//                 (m22 - m33) vw + (m26 + m35)(wr - vq) + (m55 - m66) qr,
//                 (m33 - m11) uw + m35 uq + m26 vp + (m66 - m44) rp,
//                 (m11 - m22) uv - m26 ur + (m44 - m55) pq - m35 wp ],
// which reproduces Prestero's Kirchhoff relations (X_wq = Z_wdot, X_vr = -Y_vdot, Y_ura =
// X_udot, Z_uqa = -X_udot, M_uwa = -(Z_wdot - X_udot), N_uva = -(X_udot - Y_vdot), M_rp =
// K_pdot - N_rdot, N_pq = M_qdot - K_pdot, ...). So
//   forces(nu_r) - C_A(nu_r) nu_r = Prestero's sum with the totals
//                                   + K_A = (m22 - m33) vw + (m26 + m35)(wr - vq) + (m55 - m66) qr,
// where K_A, the Munk rolling moment, vanishes for a body of revolution (m22 = m33, m55 = m66,
// m26 = -m35) and is absent from Prestero's sum; glidekit keeps it (a winged glider has
// m33 > m22). Departure from Prestero: fin lift terms use u|u| in place of u^2 (identical for
// u >= 0, and the lift reverses sign when the flow does).
//
// Coefficients hold at `rho_ref_kg_m3`; every term scales with rho / rho_ref. An optional
// DragBuildup (hydro/drag_buildup.hpp: Reynolds-dependent friction, form, induced and
// appendage drag) adds its force at the local speed, density and viscosity; `prestero` uses
// it in place of a constant X_uu (hydro_schema.hpp).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "glidekit/hydro/coefficients.hpp"
#include "glidekit/hydro/drag_buildup.hpp"
#include "glidekit/hydro/hydro_model.hpp"

namespace glidekit::hydro {

/// The part of each total coefficient that -C_A(nu_r) nu_r already produces (sec. above).
/// Only the 20 cross terms have one; every other field is 0.
Coefficients added_mass_parts(const Coefficients& c);

class CoefficientModel final : public HydroModel {
 public:
  /// `name` is "prestero" or "coefficients"; `totals` are Prestero-style totals at rho_ref.
  CoefficientModel(std::string name, const Coefficients& totals, double rho_ref_kg_m3,
                   DragBuildup drag = {});

  std::string_view name() const override { return name_; }
  Matrix6 added_mass(double rho_kg_m3) const override;
  Vector6 forces(const Vector6& nu_r, double rho_kg_m3, double nu_m2_s,
                 const Surfaces& surfaces) const noexcept override;
  std::vector<std::pair<std::string, double>> report(double rho_kg_m3) const override;

  const Coefficients& totals() const { return totals_; }
  /// totals - added_mass_parts(totals): what forces() uses.
  const Coefficients& residual() const { return residual_; }
  double reference_density() const { return rho_ref_; }
  /// The drag build-up forces() adds (empty: none).
  const DragBuildup& drag() const { return drag_; }

 private:
  std::string name_;
  Coefficients totals_;
  Coefficients residual_;
  Matrix6 M_A_ref_;
  double rho_ref_;
  DragBuildup drag_;
};

}  // namespace glidekit::hydro
