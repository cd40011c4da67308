#include "glidekit/hydro/lift_drag_model.hpp"

#include <algorithm>
#include <cmath>

#include "glidekit/core/fast_math.hpp"

namespace glidekit::hydro {

LiftDragModel::LiftDragModel(const LiftDragParams& p) : p_(p) {}

Matrix6 LiftDragModel::added_mass(double rho_kg_m3) const {
  // Leonard & Graver 2001, sec. II: M_f = diag(m_f1..3), J_f = diag(J_f1..3).
  Vector6 d;
  d << p_.added_mass_kg, p_.added_inertia_kg_m2;
  return Matrix6(d.asDiagonal()) * (rho_kg_m3 / p_.rho_ref_kg_m3);
}

double stall_weight(double abs_angle_rad, double stall_rad, double width_rad) noexcept {
  // C1 smoothstep from attached (0) to separated (1) flow (header; after Beard & McLain 2012,
  // eq. 4.9, whose sigmoid this replaces so that attached flow stays exact below stall).
  if (abs_angle_rad <= stall_rad) return 0.0;
  if (abs_angle_rad >= stall_rad + width_rad) return 1.0;
  const double s = (abs_angle_rad - stall_rad) / width_rad;
  return s * s * (3.0 - 2.0 * s);
}

Vector6 LiftDragModel::forces(const Vector6& nu_r, double rho_kg_m3, double /*nu_m2_s*/,
                              const Surfaces& surfaces) const noexcept {
  const Vector3 v = nu_r.head<3>();
  const Vector3 omega = nu_r.tail<3>();
  const double V2 = v.squaredNorm();
  Vector6 tau = Vector6::Zero();
  // Crossflow drag of the rotating body, present at any speed (Prestero 2001, sec. 4.3).
  tau.tail<3>() = p_.K_Omega2.cwiseProduct(omega.cwiseProduct(omega.cwiseAbs()));
  if (!(V2 > 0.0)) return tau * (rho_kg_m3 / p_.rho_ref_kg_m3);
  const double V = std::sqrt(V2);
  // Angles of attack and sideslip (Graver 2005, ch. 2): alpha = atan2(w, u),
  // beta = asin(v / V) = atan2(v, h) with h = |(u, w)|; their sines and cosines are the
  // velocity's direction cosines (no trigonometric calls): cos alpha = u/h, sin alpha = w/h,
  // cos beta = h/V, sin beta = v/V.
  const double h = std::sqrt(v(0) * v(0) + v(2) * v(2));  // |(u, w)| (no hypot: no overflow
                                                          // at a glider's speeds)
  // atan2 by its series near the axis (core/fast_math.hpp: within two ulps of std::atan2 for
  // angles up to 14 deg, std::atan2 beyond).
  const double alpha = atan2_near_axis(v(2), v(0));
  const double beta = atan2_near_axis(v(1), h);
  const double ca = h > 0 ? v(0) / h : 1.0, sa = h > 0 ? v(2) / h : 0.0;
  const double cb = h / V, sb = v(1) / V;
  // Separated-flow weight (header): the larger of the angle-of-attack and sideslip weights.
  const double sigma = std::max(stall_weight(std::abs(alpha), p_.stall_rad, p_.stall_width_rad),
                                stall_weight(std::abs(beta), p_.stall_rad, p_.stall_width_rad));
  Vector6 attached = Vector6::Zero();
  if (sigma < 1.0) {
    // Wind-frame forces and moments (Leonard & Graver 2001, sec. II).
    const double L = (p_.K_L0 + p_.K_L * alpha) * V2;
    const double D = (p_.K_D0 + p_.K_D * alpha * alpha) * V2;
    const double SF = p_.K_beta * beta * V2;
    const double T1 = p_.K_MR * beta * V2;
    const double T2 = (p_.K_M0 + p_.K_M * alpha) * V2;
    const double T3 = p_.K_MY * beta * V2;
    // R_BW columns: the wind axes in body coordinates.
    const Vector3 e1(ca * cb, sb, sa * cb);
    const Vector3 e2(-ca * sb, cb, -sa * sb);
    const Vector3 e3(-sa, 0.0, ca);
    attached.head<3>() = -D * e1 + SF * e2 - L * e3;
    attached.tail<3>() = T1 * e1 + T2 * e2 + T3 * e3;
  }
  Vector6 separated = Vector6::Zero();
  if (sigma > 0.0) {
    // Crossflow drag along each body axis (header; Prestero 2001, sec. 4.3).
    const double vv = v(1) * std::abs(v(1)), ww = v(2) * std::abs(v(2));
    separated(0) = -p_.K_D0 * v(0) * std::abs(v(0));
    separated(1) = -p_.K_cf_v * vv;
    separated(2) = -p_.K_cf_w * ww;
    separated(4) = p_.K_Mcf_w * ww;
    separated(5) = p_.K_Ncf_v * vv;
  }
  tau += (1.0 - sigma) * attached + sigma * separated;
  // Rotational damping proportional to V^2 (Leonard & Graver 2001, sec. II), body axes.
  tau.tail<3>() += p_.K_Omega.cwiseProduct(omega) * V2;
  // Rudder (Prestero 2001, sec. 4.6 form: Y_uudr u|u| delta_r and its moments).
  const double uu_dr = v(0) * std::abs(v(0)) * surfaces.rudder_rad;
  tau(1) += p_.K_Y_dr * uu_dr;
  tau(3) += p_.K_K_dr * uu_dr;
  tau(5) += p_.K_N_dr * uu_dr;
  return tau * (rho_kg_m3 / p_.rho_ref_kg_m3);
}

std::vector<std::pair<std::string, double>> LiftDragModel::report(double rho_kg_m3) const {
  const double k = rho_kg_m3 / p_.rho_ref_kg_m3;
  return {{"K_L0", p_.K_L0 * k},
          {"K_L", p_.K_L * k},
          {"K_D0", p_.K_D0 * k},
          {"K_D", p_.K_D * k},
          {"K_beta", p_.K_beta * k},
          {"K_M0", p_.K_M0 * k},
          {"K_M", p_.K_M * k},
          {"K_MR", p_.K_MR * k},
          {"K_MY", p_.K_MY * k},
          {"K_Omega_p", p_.K_Omega(0) * k},
          {"K_Omega_q", p_.K_Omega(1) * k},
          {"K_Omega_r", p_.K_Omega(2) * k},
          {"K_Omega2_p", p_.K_Omega2(0) * k},
          {"K_Omega2_q", p_.K_Omega2(1) * k},
          {"K_Omega2_r", p_.K_Omega2(2) * k},
          {"K_Y_dr", p_.K_Y_dr * k},
          {"K_K_dr", p_.K_K_dr * k},
          {"K_N_dr", p_.K_N_dr * k},
          {"stall_deg", p_.stall_rad * kRadToDeg},
          {"stall_width_deg", p_.stall_width_rad * kRadToDeg},
          {"K_cf_v", p_.K_cf_v * k},
          {"K_cf_w", p_.K_cf_w * k},
          {"K_Mcf_w", p_.K_Mcf_w * k},
          {"K_Ncf_v", p_.K_Ncf_v * k},
          {"m_f1", p_.added_mass_kg(0) * k},
          {"m_f2", p_.added_mass_kg(1) * k},
          {"m_f3", p_.added_mass_kg(2) * k},
          {"J_f1", p_.added_inertia_kg_m2(0) * k},
          {"J_f2", p_.added_inertia_kg_m2(1) * k},
          {"J_f3", p_.added_inertia_kg_m2(2) * k}};
}

}  // namespace glidekit::hydro
