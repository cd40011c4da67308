// LiftDragModel: the wind-frame glider model (`model: lift-drag`).
//
// References:
//   Leonard & Graver 2001: N. E. Leonard and J. G. Graver, "Model-based feedback control of
//     autonomous underwater gliders", IEEE J. Oceanic Eng. 26(4), 633-645 (sec. II, the
//     hydrodynamic forces and moments; sec. III, the Slocum-like parameter set).
//   Graver 2005: J. G. Graver, "Underwater gliders: dynamics, control and design", PhD thesis,
//     Princeton University, ch. 2 (viscous forces in the wind frame, rotation R_BW).
//
// Symbols: V = |v_r|, angle of attack alpha = atan2(w, u), sideslip beta = asin(v / V).
//   lift      L  = (K_L0 + K_L alpha) V^2      drag       D = (K_D0 + K_D alpha^2) V^2
//   sideforce SF = K_beta beta V^2
//   moments (wind axes)  T_1 = K_MR beta V^2,  T_2 = (K_M0 + K_M alpha) V^2,  T_3 = K_MY beta V^2
//   rotational damping (body axes)  T_Omega = diag(K_Omega_p, K_Omega_q, K_Omega_r) omega V^2
// The wind-frame force (-D, SF, -L) and moment (T_1, T_2, T_3) are rotated to the body with
// R_BW = [e1 e2 e3], e1 = (ca cb, sb, sa cb), e2 = (-ca sb, cb, -sa sb), e3 = (-sa, 0, ca)
// (Graver 2005, ch. 2). Departure: Graver puts the rotational damping inside the wind-frame
// moment components; glidekit applies it about the body axes (identical at alpha = beta = 0,
// and zero in every steady glide). Units: K_L0, K_L, K_D0, K_D, K_beta in kg/m (per rad, per
// rad^2 where alpha or beta multiplies), K_M0, K_M, K_MR, K_MY in kg (per rad), K_Omega in kg s.
//
// Added mass: M_A = diag(m_f1, m_f2, m_f3, J_f1, J_f2, J_f3) about the body origin (Leonard &
// Graver 2001, sec. II). forces() excludes C_A(nu_r) nu_r: the Munk moment (m_f3 - m_f1) u w
// of the steady glide comes from C_A.
//
// Every coefficient holds at rho_ref and scales with rho / rho_ref.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "glidekit/hydro/hydro_model.hpp"

namespace glidekit::hydro {

struct LiftDragParams {
  double K_L0 = 0, K_L = 0;                       // lift, kg/m and kg/(m rad)
  double K_D0 = 0, K_D = 0;                       // drag, kg/m and kg/(m rad^2)
  double K_beta = 0;                              // sideforce, kg/(m rad)
  double K_M0 = 0, K_M = 0;                       // pitching moment, kg and kg/rad
  double K_MR = 0, K_MY = 0;                      // rolling and yawing moments, kg/rad
  Vector3 K_Omega = Vector3::Zero();              // rotational damping (p, q, r), kg s
  Vector3 added_mass_kg = Vector3::Zero();        // m_f1, m_f2, m_f3
  Vector3 added_inertia_kg_m2 = Vector3::Zero();  // J_f1, J_f2, J_f3
  double rho_ref_kg_m3 = 1025.0;
};

class LiftDragModel final : public HydroModel {
 public:
  explicit LiftDragModel(const LiftDragParams& p);

  std::string_view name() const override { return "lift-drag"; }
  Matrix6 added_mass(double rho_kg_m3) const override;
  Vector6 forces(const Vector6& nu_r, double rho_kg_m3, double /*nu_m2_s*/,
                 const Surfaces& surfaces) const noexcept override;
  std::vector<std::pair<std::string, double>> report(double rho_kg_m3) const override;

  const LiftDragParams& params() const { return p_; }

 private:
  LiftDragParams p_;
};

}  // namespace glidekit::hydro
