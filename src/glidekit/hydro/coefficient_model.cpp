#include "glidekit/hydro/coefficient_model.hpp"

#include <cmath>

namespace glidekit::hydro {

namespace {

// The added masses of a coefficient set in the notation of the header (Fossen 2021, eq. 6.53:
// M_A = -[X_udot ...]); the off-diagonal pairs are averaged so that M_A is symmetric.
struct AddedMasses {
  double m11, m22, m33, m44, m55, m66, m26, m35;
};

AddedMasses added_masses_of(const Coefficients& c) {
  return {-c.X_udot,
          -c.Y_vdot,
          -c.Z_wdot,
          -c.K_pdot,
          -c.M_qdot,
          -c.N_rdot,
          -0.5 * (c.Y_rdot + c.N_vdot),
          -0.5 * (c.Z_qdot + c.M_wdot)};
}

Coefficients scaled(const Coefficients& c, double k) {
  Coefficients s;
  for (const auto& f : kCoefficientFields) s.*f.member = c.*f.member * k;
  return s;
}

}  // namespace

Coefficients added_mass_parts(const Coefficients& c) {
  // Term by term from the expansion of -C_A(nu_r) nu_r (Fossen 2021, eq. 6.43) in the header;
  // these are Prestero's (2001, sec. 4.3) Kirchhoff relations.
  const AddedMasses a = added_masses_of(c);
  Coefficients p;
  p.X_wq = -a.m33;         // X_wq = Z_wdot
  p.X_qq = -a.m35;         // X_qq = Z_qdot
  p.X_vr = a.m22;          // X_vr = -Y_vdot
  p.X_rr = a.m26;          // X_rr = -Y_rdot
  p.Y_wp = a.m33;          // Y_wp = -Z_wdot
  p.Y_pq = a.m35;          // Y_pq = -Z_qdot
  p.Y_ur = -a.m11;         // Y_ura = X_udot
  p.Z_uq = a.m11;          // Z_uqa = -X_udot
  p.Z_vp = -a.m22;         // Z_vp = Y_vdot
  p.Z_rp = -a.m26;         // Z_rp = Y_rdot
  p.M_uw = a.m33 - a.m11;  // Munk moment M_uwa = -(Z_wdot - X_udot)
  p.M_uq = a.m35;          // M_uqa = -Z_qdot
  p.M_vp = a.m26;          // M_vp = -Y_rdot
  p.M_rp = a.m66 - a.m44;  // M_rp = K_pdot - N_rdot
  p.N_uv = a.m11 - a.m22;  // Munk moment N_uva = -(X_udot - Y_vdot)
  p.N_ur = -a.m26;         // N_ura = Y_rdot
  p.N_wp = -a.m35;         // N_wp = Z_qdot
  p.N_pq = a.m44 - a.m55;  // N_pq = -K_pdot + M_qdot
  return p;
}

CoefficientModel::CoefficientModel(std::string name, const Coefficients& totals,
                                   double rho_ref_kg_m3, DragBuildup drag)
    : name_(std::move(name)), totals_(totals), rho_ref_(rho_ref_kg_m3), drag_(std::move(drag)) {
  const Coefficients parts = added_mass_parts(totals);
  for (const auto& f : kCoefficientFields) residual_.*f.member = totals.*f.member - parts.*f.member;
  const AddedMasses a = added_masses_of(totals);
  M_A_ref_.setZero();
  M_A_ref_(0, 0) = a.m11;
  M_A_ref_(1, 1) = a.m22;
  M_A_ref_(2, 2) = a.m33;
  M_A_ref_(3, 3) = a.m44;
  M_A_ref_(4, 4) = a.m55;
  M_A_ref_(5, 5) = a.m66;
  M_A_ref_(1, 5) = M_A_ref_(5, 1) = a.m26;
  M_A_ref_(2, 4) = M_A_ref_(4, 2) = a.m35;
}

Matrix6 CoefficientModel::added_mass(double rho_kg_m3) const {
  return M_A_ref_ * (rho_kg_m3 / rho_ref_);
}

Vector6 CoefficientModel::forces(const Vector6& nu_r, double rho_kg_m3, double nu_m2_s,
                                 const Surfaces& surfaces) const noexcept {
  // Prestero 2001, sec. 3.8 force sums, with the added-mass parts removed (header).
  const Coefficients& c = residual_;
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2);
  const double p = nu_r(3), q = nu_r(4), r = nu_r(5);
  const double dr = surfaces.rudder_rad, ds = surfaces.elevator_rad;
  const double uu = u * std::abs(u);
  Vector6 tau;
  tau(0) = c.X_uu * uu + c.X_wq * w * q + c.X_qq * q * q + c.X_vr * v * r + c.X_rr * r * r;
  tau(1) = c.Y_vv * v * std::abs(v) + c.Y_rr * r * std::abs(r) + c.Y_uv * u * v + c.Y_ur * u * r +
           c.Y_wp * w * p + c.Y_pq * p * q + c.Y_uudr * uu * dr;
  tau(2) = c.Z_ww * w * std::abs(w) + c.Z_qq * q * std::abs(q) + c.Z_uw * u * w + c.Z_uq * u * q +
           c.Z_vp * v * p + c.Z_rp * r * p + c.Z_uuds * uu * ds;
  tau(3) = c.K_pp * p * std::abs(p);
  tau(4) = c.M_ww * w * std::abs(w) + c.M_qq * q * std::abs(q) + c.M_uw * u * w + c.M_uq * u * q +
           c.M_vp * v * p + c.M_rp * r * p + c.M_uuds * uu * ds;
  tau(5) = c.N_vv * v * std::abs(v) + c.N_rr * r * std::abs(r) + c.N_uv * u * v + c.N_ur * u * r +
           c.N_wp * w * p + c.N_pq * p * q + c.N_uudr * uu * dr;
  tau *= rho_kg_m3 / rho_ref_;
  // The drag build-up at the local speed, density and viscosity (drag_buildup.hpp).
  if (!drag_.empty()) tau += drag_.forces(nu_r, rho_kg_m3, nu_m2_s);
  return tau;
}

std::vector<std::pair<std::string, double>> CoefficientModel::report(double rho_kg_m3) const {
  const Coefficients s = scaled(totals_, rho_kg_m3 / rho_ref_);
  std::vector<std::pair<std::string, double>> out;
  out.reserve(kCoefficientFields.size());
  for (const auto& f : kCoefficientFields) out.emplace_back(std::string(f.name), s.*f.member);
  return out;
}

}  // namespace glidekit::hydro
