// Hull profiles, integrated hull properties, lifting-surface geometry and mass properties.
//
// References:
//   Myring, D. F. (1976), "A theoretical study of body drag in subcritical axisymmetric flow",
//     Aeronautical Quarterly 27(3), 186-194.
//   Prestero, T. (2001), "Verification of a six-degree of freedom simulation model for the
//     REMUS autonomous underwater vehicle", MSc thesis, MIT/WHOI (eqs. 2.1-2.3, ch. 4).
//   Merckelbach, L. et al. (2019), J. Atmos. Oceanic Technol. 36 (wing lift slope).
//   Fossen, T. I. (2021), Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed.
//     (parallel-axis theorem, eq. 3.37).
#include "glidekit/vehicle/vehicle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "glidekit/core/error.hpp"
#include "glidekit/core/fast_math.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit::vehicle {

namespace {
// Samples of a Myring profile used for the integrals (the profile is smooth except at the
// joins, which are included as knots): the integration error is far below 0.01 %.
constexpr int kMyringSegments = 8000;
}  // namespace

HullProfile HullProfile::myring(const MyringParams& p) {
  if (!(p.a_m > 0) || !(p.b_m >= 0) || !(p.c_m > 0) || !(p.d_m > 0) || !(p.n > 0))
    throw InputError("Myring hull: a, c, d and n must be positive and b >= 0");
  if (!(p.a_offset_m >= 0 && p.a_offset_m < p.a_m) || !(p.c_offset_m >= 0 && p.c_offset_m < p.c_m))
    throw InputError("Myring hull: the offsets must be >= 0 and shorter than their section");
  HullProfile h;
  h.myring_ = p;
  // Prestero 2001, Table 2.1: l = a + b + c - a_offset - c_offset.
  h.length_ = p.a_m + p.b_m + p.c_m - p.a_offset_m - p.c_offset_m;
  return h;
}

HullProfile HullProfile::table(std::vector<double> station_m, std::vector<double> radius_m) {
  if (station_m.size() != radius_m.size() || station_m.size() < 2)
    throw InputError("hull table: station_m and radius_m need the same length, at least 2");
  if (station_m.front() != 0.0) throw InputError("hull table: the first station must be 0");
  for (std::size_t i = 0; i < station_m.size(); ++i) {
    if (i > 0 && !(station_m[i] > station_m[i - 1]))
      throw InputError(fmt::format("hull table: stations must increase strictly (entry {})", i));
    if (!(radius_m[i] >= 0))
      throw InputError(fmt::format("hull table: radius must be >= 0 (entry {})", i));
  }
  HullProfile h;
  h.length_ = station_m.back();
  h.station_ = std::move(station_m);
  h.radius_ = std::move(radius_m);
  return h;
}

double HullProfile::radius(double s) const {
  if (!(s >= 0.0) || !(s <= length_)) return 0.0;
  if (myring_) {
    const MyringParams& p = *myring_;
    const double r_max = 0.5 * p.d_m;
    const double nose_end = p.a_m - p.a_offset_m;
    const double l_f = p.a_m + p.b_m - p.a_offset_m;
    if (s < nose_end) {
      // Prestero 2001, eq. 2.1: r = d/2 [1 - ((s + a_off - a)/a)^2]^(1/n).
      const double xi = (s + p.a_offset_m - p.a_m) / p.a_m;
      return r_max * std::pow(std::max(0.0, 1.0 - xi * xi), 1.0 / p.n);
    }
    if (s <= l_f) return r_max;  // eq. 2.2
    // Eq. 2.3 with (s - l_f) in both terms (validation.md sec. 2: the thesis prints (s - l)).
    const double t = s - l_f;
    const double tan_t = std::tan(p.theta_rad);
    const double c = p.c_m;
    return r_max - (3.0 * p.d_m / (2.0 * c * c) - tan_t / c) * t * t +
           (p.d_m / (c * c * c) - tan_t / (c * c)) * t * t * t;
  }
  auto it = std::upper_bound(station_.begin(), station_.end(), s);
  if (it == station_.end()) return radius_.back();
  const std::size_t i = static_cast<std::size_t>(it - station_.begin());
  const double f = (s - station_[i - 1]) / (station_[i] - station_[i - 1]);
  return radius_[i - 1] + f * (radius_[i] - radius_[i - 1]);
}

HullProperties hull_properties(const HullProfile& hull) {
  // Knots of a polyline approximating the profile: the table itself, or dense Myring samples
  // with the section joins included.
  std::vector<double> s;
  if (hull.is_myring()) {
    const MyringParams& p = *hull.myring_params();
    s.reserve(kMyringSegments + 3);
    for (int i = 0; i <= kMyringSegments; ++i)
      s.push_back(hull.length() * static_cast<double>(i) / kMyringSegments);
    s.push_back(p.a_m - p.a_offset_m);
    s.push_back(p.a_m + p.b_m - p.a_offset_m);
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    while (!s.empty() && s.back() > hull.length()) s.pop_back();
  } else {
    // Tables are piecewise linear: their knots make the integrals below exact.
    s = hull.table_stations();
  }
  HullProperties out;
  out.length_m = hull.length();
  double vol = 0, moment = 0, wet = 0, proj = 0, r_max = 0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double s0 = s[i], s1 = s[i + 1], h = s1 - s0;
    const double r0 = hull.radius(s0), r1 = hull.radius(s1);
    const double rm = 0.5 * (r0 + r1), sm = 0.5 * (s0 + s1);
    // Volume integral(pi r^2 ds) and its first moment by Simpson's rule, exact for a linear
    // radius within the segment (a frustum).
    vol += kPi * h / 6.0 * (r0 * r0 + 4.0 * rm * rm + r1 * r1);
    moment += kPi * h / 6.0 * (s0 * r0 * r0 + 4.0 * sm * rm * rm + s1 * r1 * r1);
    // Wetted area integral(2 pi r sqrt(1 + r'^2) ds): frustum lateral areas.
    wet += kPi * (r0 + r1) * std::hypot(h, r1 - r0);
    proj += h * (r0 + r1);  // integral(2 r ds), trapezoid (exact for linear r)
    r_max = std::max({r_max, r0, r1});
  }
  out.max_diameter_m = 2.0 * r_max;
  out.volume_m3 = vol;
  out.wetted_area_m2 = wet;
  out.frontal_area_m2 = kPi * r_max * r_max;
  out.projected_area_m2 = proj;
  out.center_of_buoyancy_station_m = vol > 0 ? moment / vol : 0.0;
  return out;
}

double helmbold_lift_slope(double aspect_ratio, double sweep_rad) noexcept {
  const double t = std::tan(sweep_rad);
  const double ar = aspect_ratio;
  return 2.0 * kPi * ar / (2.0 + std::sqrt(ar * ar * (1.0 + t * t) + 4.0));
}

double prestero_fin_lift_slope(double effective_aspect_ratio) noexcept {
  constexpr double a0 = 0.9;  // Prestero 2001, sec. 4.6: section lift-slope factor
  return 1.0 / (1.0 / (2.0 * a0 * kPi) + 1.0 / (kPi * effective_aspect_ratio));
}

LiftingSurface make_lifting_surface(const SurfaceSpec& spec, const HullProfile& hull,
                                    double origin_station_m) {
  LiftingSurface out;
  out.name = spec.name;
  out.is_wing = spec.is_wing;
  out.vertical = spec.vertical;
  out.panels = spec.panels;
  out.span_m = spec.span_m;
  out.root_chord_m = spec.root_chord_m;
  out.tip_chord_m = spec.tip_chord_m;
  out.sweep_rad = spec.sweep_rad;
  out.movable = spec.movable;
  out.max_deflection_rad = spec.max_deflection_rad;
  out.semispan_m = spec.panels == 2 ? 0.5 * spec.span_m : spec.span_m;
  // Root at the hull surface, at the root quarter-chord station.
  const double s_root_qc = spec.station_le_m + 0.25 * spec.root_chord_m;
  const double r_root = std::abs(spec.z_m) < out.semispan_m ? hull.radius(s_root_qc) : 0.0;
  out.root_radius_m = r_root;
  out.exposed_span_m = std::max(0.0, out.semispan_m - r_root);
  const double b = out.exposed_span_m;
  const double cr = spec.root_chord_m, ct = spec.tip_chord_m;
  const double panel_area = 0.5 * (cr + ct) * b;  // trapezoid
  out.planform_area_m2 = spec.panels * panel_area;
  out.mean_chord_m = 0.5 * (cr + ct);
  // Effective aspect ratio of the exposed panels joined at the root (a single fin with its
  // image in the hull): AR_e = (2 b)^2 / (2 S_panel) (Prestero 2001, sec. 4.6).
  out.aspect_ratio = out.mean_chord_m > 0 ? 2.0 * b / out.mean_chord_m : 0.0;
  if (spec.lift_slope_per_rad)
    out.lift_slope_per_rad = *spec.lift_slope_per_rad;
  else if (spec.is_wing)
    out.lift_slope_per_rad = helmbold_lift_slope(out.aspect_ratio, spec.sweep_rad);
  else
    out.lift_slope_per_rad = prestero_fin_lift_slope(out.aspect_ratio);
  // Mean aerodynamic chord of a trapezoid, its spanwise position, and its quarter-chord point
  // along the straight quarter-chord line (standard planform geometry, e.g. Raymer 2018,
  // eqs. 7.7-7.8).
  const double lambda = cr > 0 ? ct / cr : 1.0;
  const double y_mac = b / 6.0 * (1.0 + 2.0 * lambda) / (1.0 + lambda);
  const double s_qc = s_root_qc + y_mac * std::tan(spec.sweep_rad);
  const double x_qc = origin_station_m - s_qc;
  out.x_leading_m = x_qc + 0.25 * out.mean_chord_m;
  out.x_trailing_m = x_qc - 0.75 * out.mean_chord_m;
  double y = 0, z = spec.z_m;
  if (spec.panels == 1 && spec.vertical) z = spec.z_m - (r_root + y_mac);  // a fin on top
  if (spec.panels == 1 && !spec.vertical) y = r_root + y_mac;
  out.r_m = Vector3(x_qc, y, z);
  return out;
}

Matrix3 box_inertia(double mass_kg, const Vector3& sides_m) noexcept {
  const double a2 = sides_m.x() * sides_m.x(), b2 = sides_m.y() * sides_m.y(),
               c2 = sides_m.z() * sides_m.z();
  return (mass_kg / 12.0 * Vector3(b2 + c2, a2 + c2, a2 + b2)).asDiagonal();
}

Vector3 moving_mass_position(const MovingMass& mm, double x_m, double roll_rad) noexcept {
  const double R = mm.roll_radius_m;
  if (R <= 0) return Vector3(x_m, mm.y_m, mm.z_m);
  return Vector3(x_m, mm.y_m + R * std::sin(roll_rad), mm.z_m - R * (1.0 - std::cos(roll_rad)));
}

Vector3 center_of_gravity(const Vehicle& v, const Vector3& r_mm) noexcept {
  const double m = v.mass_kg();
  if (!(m > 0)) return Vector3::Zero();
  return (v.fixed_mass_kg * v.r_g_fixed_m + v.moving_mass.mass_kg * r_mm) / m;
}

namespace {
// Parallel-axis term m (|r|^2 I - r r^T) (Fossen 2021, eq. 3.37).
Matrix3 point_inertia(double m, const Vector3& r) noexcept {
  return m * (r.squaredNorm() * Matrix3::Identity() - r * r.transpose());
}
}  // namespace

Matrix3 inertia_about_origin(const Vehicle& v, const Vector3& r_mm) noexcept {
  return v.inertia_fixed_kg_m2 + point_inertia(v.moving_mass.mass_kg, r_mm);
}

double hull_volume_ratio(double compressibility_per_dbar, double thermal_expansion_per_c,
                         double dp_dbar, double dt_c) noexcept {
  // V / V_ref = exp(-kappa dp + alpha_T dT) [E01]; the exponent is ~1e-3, where exp is its
  // series to within two ulps (core/fast_math.hpp; the dynamics calls this at every evaluation).
  return exp_near_zero(-compressibility_per_dbar * dp_dbar + thermal_expansion_per_c * dt_c);
}

double hull_volume_m3(const Vehicle& v, double pressure_dbar, double temperature_c) noexcept {
  return v.displaced_volume_m3 * hull_volume_ratio(v.hull_compressibility_per_dbar,
                                                   v.thermal_expansion_per_c, pressure_dbar,
                                                   temperature_c - v.reference_temperature_c);
}

double mass_excess_kg(const Vehicle& v, double rho_kg_m3) noexcept {
  return v.mass_kg() - rho_kg_m3 * v.displaced_volume_m3;
}

double neutral_moving_mass_x(const Vehicle& v) noexcept {
  const MovingMass& mm = v.moving_mass;
  if (!(mm.mass_kg > 0)) return 0.0;
  // fixed_mass x_g,fixed + m_mm x = 0.
  const double x = -v.fixed_mass_kg * v.r_g_fixed_m.x() / mm.mass_kg;
  return std::clamp(x, mm.x_min_m, mm.x_max_m);
}

}  // namespace glidekit::vehicle
