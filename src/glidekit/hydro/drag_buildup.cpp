// Drag build-up (sources in the header).
#include "glidekit/hydro/drag_buildup.hpp"

#include <algorithm>
#include <cmath>

namespace glidekit::hydro {

double ittc1957_cf(double reynolds) noexcept {
  const double a = std::log10(reynolds) - 2.0;
  return 0.075 / (a * a);
}

double hoerner_form_factor(double dl) noexcept {
  return 1.0 + 1.5 * dl * std::sqrt(dl) + 7.0 * dl * dl * dl;
}

DragBuildup::DragBuildup(const vehicle::Vehicle& v, const DragOptions& opt)
    : opt_(opt),
      frontal_area_m2_(v.hull_properties.frontal_area_m2),
      log10_min_re_(std::log10(opt.min_reynolds)) {
  const vehicle::HullProperties& hp = v.hull_properties;
  if (opt.hull_and_profile) {
    Part h;
    h.name = "hull (friction and form)";
    h.kind = Kind::hull;
    h.area_m2 = hp.wetted_area_m2;
    h.length_m = hp.length_m;
    h.factor = hoerner_form_factor(hp.max_diameter_m / hp.length_m);
    parts_.push_back(h);
  }
  const double tc = opt.thickness_ratio;
  for (const vehicle::LiftingSurface& s : v.surfaces) {
    if (opt.hull_and_profile) {
      Part p;
      p.name = s.name + " (profile)";
      p.kind = Kind::profile;
      p.area_m2 = s.planform_area_m2;
      p.length_m = s.mean_chord_m;
      p.factor = 2.0 * (1.0 + 2.0 * tc + 60.0 * tc * tc * tc * tc);
      p.r_m = s.r_m;
      parts_.push_back(p);
    }
    if (s.aspect_ratio > 0 && opt.span_efficiency > 0) {
      Part p;
      p.name = s.name + " (induced)";
      p.kind = Kind::induced;
      p.area_m2 = s.planform_area_m2;
      p.induced_k = s.lift_slope_per_rad * s.lift_slope_per_rad /
                    (kPi * opt.span_efficiency * s.aspect_ratio);
      p.vertical = s.vertical;
      p.r_m = s.r_m;
      parts_.push_back(p);
    }
  }
  for (const vehicle::Appendage& a : v.appendages) {
    Part p;
    p.name = a.name;
    p.kind = Kind::appendage;
    p.area_m2 = a.cd_area_m2;
    p.r_m = a.r_m;
    parts_.push_back(p);
  }
  for (Part& p : parts_) {
    p.log10_length = p.length_m > 0 ? std::log10(p.length_m) : 0.0;
    Term t;
    t.kind = p.kind;
    t.vertical = p.vertical;
    t.log10_length_m2 = p.log10_length - 2.0;
    t.coefficient = p.kind == Kind::induced     ? p.area_m2 * p.induced_k
                    : p.kind == Kind::appendage ? p.area_m2
                                                : p.factor * p.area_m2;
    t.x_m = p.r_m.x();
    t.y_m = p.r_m.y();
    t.z_m = p.r_m.z();
    terms_.push_back(t);
  }
}

Vector6 DragBuildup::forces(const Vector6& nu_r, double rho, double nu,
                            double* part_x_n) const noexcept {
  Vector6 tau = Vector6::Zero();
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2), q = nu_r(4), r = nu_r(5);
  const double V2 = u * u + v * v + w * w;
  if (!(V2 > 0.0) || parts_.empty()) {
    if (part_x_n) std::fill(part_x_n, part_x_n + parts_.size(), 0.0);
    return tau;
  }
  const double half_rho_uu = 0.5 * rho * u * std::abs(u);
  const double inv_V2 = 1.0 / V2;
  // log10 Re = log10(V / nu) + log10 L = 0.5 log10(V^2 / nu^2) + log10 L: one logarithm per
  // call, no sqrt, whatever the part count (log10 x = ln x / ln 10: glibc's log is the faster).
  constexpr double kHalfInvLn10 = 0.5 / 2.302585092994045684;
  const double lg_v_over_nu = kHalfInvLn10 * std::log(V2 / (nu * nu));
  const double floor_m2 = log10_min_re_ - 2.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const Term& p = terms_[i];
    double fx;
    if (p.kind == Kind::induced) {
      // D_i = 1/2 rho S k_i u^2 w_s^2 / V^2 along -x sign(u) (header).
      const double ws = p.vertical ? v + p.x_m * r : w - p.x_m * q;
      fx = -half_rho_uu * p.coefficient * ws * ws * inv_V2;
    } else if (p.kind == Kind::appendage) {
      fx = -half_rho_uu * p.coefficient;
    } else {
      // Hull and profile: ITTC-1957 at the part's Reynolds number, held below Re_min.
      const double a = std::max(lg_v_over_nu + p.log10_length_m2, floor_m2);
      fx = -half_rho_uu * p.coefficient * (0.075 / (a * a));
    }
    tau(0) += fx;
    // Moment of a surge force at r: r x (fx, 0, 0) = (0, z fx, -y fx).
    tau(4) += p.z_m * fx;
    tau(5) -= p.y_m * fx;
    if (part_x_n) part_x_n[i] = fx;
  }
  return tau;
}

DragBreakdown drag_breakdown(const DragBuildup& d, double U, double rho, double nu,
                             double alpha_rad) {
  DragBreakdown b;
  b.speed_m_s = U;
  b.density_kg_m3 = rho;
  b.kinematic_viscosity_m2_s = nu;
  b.frontal_area_m2 = d.frontal_area_m2();
  for (const auto& p : d.parts())
    if (p.kind == DragBuildup::Kind::hull) b.hull_reynolds = U * p.length_m / nu;
  Vector6 nu_r = Vector6::Zero();
  nu_r(0) = U;
  nu_r(2) = U * std::tan(alpha_rad);
  std::vector<double> fx(d.parts().size());
  const Vector6 tau = d.forces(nu_r, rho, nu, fx.data());
  const double qd = 0.5 * rho * U * U;
  b.total_n = -tau(0);
  for (std::size_t i = 0; i < fx.size(); ++i) {
    DragLine l;
    l.name = d.parts()[i].name;
    l.drag_n = -fx[i];
    l.cd_area_m2 = qd > 0 ? l.drag_n / qd : 0.0;
    l.cd_on_frontal_area = qd > 0 && b.frontal_area_m2 > 0 ? l.cd_area_m2 / b.frontal_area_m2 : 0.0;
    l.share = b.total_n > 0 ? l.drag_n / b.total_n : 0.0;
    b.lines.push_back(l);
  }
  b.cd_on_frontal_area =
      qd > 0 && b.frontal_area_m2 > 0 ? b.total_n / (qd * b.frontal_area_m2) : 0.0;
  return b;
}

}  // namespace glidekit::hydro
