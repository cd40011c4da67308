#include "glidekit/analysis/trim.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "glidekit/core/error.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit::analysis {

namespace {
// Fixed totals of a vehicle from its components (vehicle_schema.cpp's sums; Fossen 2021,
// eq. 3.37 for the inertia about the origin).
void refresh_fixed_totals(vehicle::Vehicle& v) {
  double m = 0;
  Vector3 s = Vector3::Zero();
  Matrix3 I = Matrix3::Zero();
  for (const auto& c : v.components) {
    m += c.mass_kg;
    s += c.mass_kg * c.r_m;
    I += c.inertia_kg_m2 +
         c.mass_kg * (c.r_m.squaredNorm() * Matrix3::Identity() - c.r_m * c.r_m.transpose());
  }
  v.fixed_mass_kg = m;
  v.r_g_fixed_m = m > 0 ? Vector3(s / m) : Vector3::Zero();
  v.inertia_fixed_kg_m2 = I;
}
}  // namespace

vehicle::Vehicle trimmed_vehicle(const vehicle::Vehicle& v, const TrimResult& t) {
  vehicle::Vehicle out = v;
  vehicle::MassComponent b;
  b.name = v.ballast ? v.ballast->name : "trim ballast";
  b.mass_kg = t.ballast_mass_kg;
  b.r_m = Vector3(t.ballast_x_m, t.ballast_y_m, t.ballast_z_m);
  if (v.ballast) {
    auto it = std::find_if(out.components.begin(), out.components.end(),
                           [&](const vehicle::MassComponent& c) { return c.name == b.name; });
    if (it != out.components.end()) out.components.erase(it);
  }
  out.components.push_back(b);
  out.ballast = b;
  refresh_fixed_totals(out);
  return out;
}

TrimResult trim(const vehicle::Vehicle& v, std::shared_ptr<const hydro::HydroModel> hydro,
                const ocean::Ocean& ocean, const TrimRequest& req) {
  if (!ocean.covers_depth(req.deep_depth_m))
    throw RunError(fmt::format("trim: the ocean profile does not reach {} m", req.deep_depth_m));
  TrimResult t;
  // The rest of the vehicle: everything but the ballast, the moving mass at mid-travel.
  const vehicle::MovingMass& mm = v.moving_mass;
  t.moving_mass_mid_x_m = 0.5 * (mm.x_min_m + mm.x_max_m);
  const Vector3 r_mm = vehicle::moving_mass_position(mm, t.moving_mass_mid_x_m, 0.0);
  double m_r = v.fixed_mass_kg + mm.mass_kg;
  Vector3 S_r = v.fixed_mass_kg * v.r_g_fixed_m + mm.mass_kg * r_mm;
  t.ballast_z_m = req.ballast_z_m;
  if (v.ballast) {
    t.ballast_y_m = v.ballast->r_m.y();
    m_r -= v.ballast->mass_kg;
    S_r -= v.ballast->mass_kg * v.ballast->r_m;
    t.ballast_z_m = v.ballast->r_m.z();
  }
  t.rest_mass_kg = m_r;

  // Neutral mass over the band, m_n(z) = rho(z) V(p(z), T(z)).
  const int n = std::max(1, static_cast<int>(std::ceil(req.deep_depth_m - req.shallow_depth_m)));
  double mn_min = 0, mn_max = 0, rho_min = 0, rho_max = 0;
  for (int i = 0; i <= n; ++i) {
    const double z = req.shallow_depth_m + (req.deep_depth_m - req.shallow_depth_m) * i / n;
    const auto w = ocean.water_at(z);
    const double mn =
        w.density_kg_m3 * vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
    if (i == 0) {
      mn_min = mn_max = mn;
      rho_min = rho_max = w.density_kg_m3;
    }
    mn_min = std::min(mn_min, mn);
    mn_max = std::max(mn_max, mn);
    rho_min = std::min(rho_min, w.density_kg_m3);
    rho_max = std::max(rho_max, w.density_kg_m3);
  }
  t.density_span_kg_m3 = rho_max - rho_min;
  t.neutral_mass_span_kg = mn_max - mn_min;

  // The trim point.
  switch (req.point) {
    case TrimPoint::mid_band:
      t.neutral_mass_kg = 0.5 * (mn_min + mn_max);
      t.density_kg_m3 = t.neutral_mass_kg / v.displaced_volume_m3;  // equivalent, at V0
      break;
    case TrimPoint::depth: {
      const auto w = ocean.water_at(req.depth_m);
      t.depth_m = req.depth_m;
      t.density_kg_m3 = w.density_kg_m3;
      t.neutral_mass_kg =
          w.density_kg_m3 * vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
      break;
    }
    case TrimPoint::launch: {
      const auto w0 = ocean.water_at(0.0);
      t.depth_m = 0.0;
      t.density_kg_m3 = req.launch_density_kg_m3;
      t.neutral_mass_kg =
          req.launch_density_kg_m3 * vehicle::hull_volume_m3(v, 0.0, w0.temperature_c);
      break;
    }
  }

  // Neutral: m_b = m_n - m_r. Level: x_b = (m_n x_B - S_r,x) / m_b.
  t.ballast_mass_kg = t.neutral_mass_kg - m_r;
  if (!(t.ballast_mass_kg > 0)) {
    t.reason = fmt::format(
        "the vehicle without ballast ({:.3f} kg) is {:.3f} kg heavier than neutral ({:.3f} kg "
        "at {:.3f} kg/m3): no ballast can trim it; it needs more displaced volume or less mass",
        m_r, -t.ballast_mass_kg, t.neutral_mass_kg, t.density_kg_m3);
    return t;
  }
  t.ballast_x_m = (t.neutral_mass_kg * v.r_b_m.x() - S_r.x()) / t.ballast_mass_kg;
  t.ballast_station_m = v.origin_station_m - t.ballast_x_m;
  t.mass_kg = m_r + t.ballast_mass_kg;
  const Vector3 r_b(t.ballast_x_m, t.ballast_y_m, t.ballast_z_m);
  t.center_of_gravity_m = (S_r + t.ballast_mass_kg * r_b) / t.mass_kg;
  const double L = v.hull_properties.length_m;
  const double s = t.ballast_station_m;
  if (s <= 0 || s >= L || std::hypot(r_b.y(), r_b.z()) >= v.hull.radius(s)) {
    t.reason = fmt::format(
        "{:.3f} kg of ballast must sit at station {:.3f} m ({:.0f} mm below the axis) to put the "
        "CG under the CB, outside the hull (length {:.3f} m): move the fixed masses or the "
        "moving mass's travel",
        t.ballast_mass_kg, s, t.ballast_z_m * 1e3, L);
    return t;
  }
  if (!(t.center_of_gravity_m.z() > v.r_b_m.z())) {
    t.reason = fmt::format("the trimmed CG is {:.1f} mm above the CB: no righting moment",
                           (v.r_b_m.z() - t.center_of_gravity_m.z()) * 1e3);
    return t;
  }

  // Engine against the band: h >= max_z |m_n(z) - m| + m_c (the budget's margin).
  const ocean::WaterProperties w0 = ocean.water_at(0.0);
  const double range = req.engine_range_m3 > 0 ? req.engine_range_m3 : v.buoyancy_engine.range_m3;
  t.available_half_range_kg = w0.density_kg_m3 * range;
  const double worst = std::max(mn_max - t.mass_kg, t.mass_kg - mn_min);
  const vehicle::Vehicle tv = trimmed_vehicle(v, t);
  BudgetRequest q;
  q.shallow_depth_m = req.shallow_depth_m;
  q.deep_depth_m = req.deep_depth_m;
  q.pitch_rad = req.pitch_rad;
  q.min_horizontal_speed_m_s = req.min_horizontal_speed_m_s;
  q.candidate_half_range_kg = {std::max(t.available_half_range_kg, 1e-6)};
  q.depth_step_m = std::max(1.0, (req.deep_depth_m - req.shallow_depth_m) / 50.0);
  try {
    const BudgetResult b =
        buoyancy_budget(tv, std::move(hydro), ocean, actuators::default_buoyancy_engine(range), q);
    t.control_margin_kg = b.margin_kg;
  } catch (const RunError& e) {
    t.reason = fmt::format("no control margin: {}", e.what());
    return t;
  }
  t.required_half_range_kg = worst + t.control_margin_kg;
  t.engine_covers_band = t.available_half_range_kg >= t.required_half_range_kg;
  t.feasible = true;
  return t;
}

}  // namespace glidekit::analysis
