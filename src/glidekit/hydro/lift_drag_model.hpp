// LiftDragModel: the wind-frame glider model (`model: lift-drag`).
//
// References:
//   Leonard & Graver 2001: N. E. Leonard and J. G. Graver, "Model-based feedback control of
//     autonomous underwater gliders", IEEE J. Oceanic Eng. 26(4), 633-645 (sec. II, the
//     hydrodynamic forces and moments; sec. III, the Slocum-like parameter set).
//   Graver 2005: J. G. Graver, "Underwater gliders: dynamics, control and design", PhD thesis,
//     Princeton University, ch. 2 (viscous forces in the wind frame, rotation R_BW).
//   Mahmoudian, Geisbert & Woolsey 2010: "Approximate analytical turning conditions for
//     underwater gliders", IEEE J. Oceanic Eng. 35(1), 131-143 (the lateral-directional terms
//     of the same wind-frame model: side force and roll/yaw moments in sideslip, rudder).
//   Prestero 2001 (MSc thesis, MIT/WHOI) ch. 4: the geometric estimates the schema uses for
//     lateral terms a vehicle file does not give (hydro_schema.hpp), and the crossflow drag.
//   Beard & McLain 2012, "Small Unmanned Aircraft", Princeton UP, sec. 4.2 (eq. 4.9): lift
//     and drag blended from the attached-flow model to flat-plate/crossflow forces past stall.
//
// Symbols: V = |v_r|, angle of attack alpha = atan2(w, u), sideslip beta = asin(v / V).
//   lift      L  = (K_L0 + K_L alpha) V^2      drag       D = (K_D0 + K_D alpha^2) V^2
//   sideforce SF = K_beta beta V^2
//   moments (wind axes)  T_1 = K_MR beta V^2,  T_2 = (K_M0 + K_M alpha) V^2,  T_3 = K_MY beta V^2
//   rotational damping (body axes)  T_Omega = diag(K_Omega_p, K_Omega_q, K_Omega_r) omega V^2
//                                             + diag(K_Omega2_p, q, r) omega |omega|
// The wind-frame force (-D, SF, -L) and moment (T_1, T_2, T_3) are rotated to the body with
// R_BW = [e1 e2 e3], e1 = (ca cb, sb, sa cb), e2 = (-ca sb, cb, -sa sb), e3 = (-sa, 0, ca)
// (Graver 2005, ch. 2). Departure: Graver puts the rotational damping inside the wind-frame
// moment components; glidekit applies it about the body axes (identical at alpha = beta = 0,
// and zero in every steady glide). The quadratic term omega|omega| is the crossflow drag of a
// rotating body (Prestero 2001, sec. 4.3: K_pp, M_qq, N_rr); unlike the V^2 term it does not
// vanish at rest, so a glider released from rest does not swing freely.
// Rudder (hydro sign delta_r, Prestero 2001 sec. 3.5: positive gives +Y at the stern and turns
// the nose to port): body-axis force and moments (0, K_Y_dr, 0 | K_K_dr, 0, K_N_dr) u|u| delta_r.
// Large angles (stall): with sigma = s(|alpha|) (and s(|beta|), the larger of the two), where
// s rises from 0 at the stall angle to 1 at stall + stall_width by a C1 smoothstep, the force
// and moment are (1 - sigma) (attached model above) + sigma (separated model):
//   separated: X = -K_D0 u|u|, Y = -K_cf_v v|v|, Z = -K_cf_w w|w| (crossflow drag growing as
//   sin^2 of the flow angle; Hoerner 1965 via Prestero 2001 sec. 4.3), moments
//   (0, K_Mcf_w w|w|, K_Ncf_v v|v|) from the crossflow's centre of pressure.
// Beard & McLain use a sigmoid; the compact smoothstep keeps the attached model exact below
// the stall angle (the steady glide and its published check values are unchanged).
// Units: K_L0, K_L, K_D0, K_D, K_beta, K_cf_* in kg/m (per rad, per rad^2 where alpha or beta
// multiplies), K_M0, K_M, K_MR, K_MY, K_*_dr (moments), K_Mcf_w, K_Ncf_v in kg (per rad),
// K_Y_dr in kg/(m rad), K_Omega in kg s, K_Omega2 in kg m^2.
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
  Vector3 K_Omega2 = Vector3::Zero();             // quadratic rotational damping, kg m^2
  double K_Y_dr = 0, K_K_dr = 0, K_N_dr = 0;      // rudder: kg/(m rad), kg/rad, kg/rad
  double stall_rad = kPi;                         // separated flow from here (pi: never)
  double stall_width_rad = 10 * kDegToRad;        // to fully separated at stall + width
  double K_cf_v = 0, K_cf_w = 0;                  // crossflow drag (sway, heave), kg/m
  double K_Mcf_w = 0, K_Ncf_v = 0;                // crossflow pitch and yaw moments, kg
  Vector3 added_mass_kg = Vector3::Zero();        // m_f1, m_f2, m_f3
  Vector3 added_inertia_kg_m2 = Vector3::Zero();  // J_f1, J_f2, J_f3
  double rho_ref_kg_m3 = 1025.0;
};

/// The separated-flow weight sigma in [0, 1] for a flow angle |a| (rad): 0 up to stall,
/// C1 smoothstep 3 s^2 - 2 s^3 to 1 at stall + width (header).
double stall_weight(double abs_angle_rad, double stall_rad, double width_rad) noexcept;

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
