#include "glidekit/sim/preflight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glidekit/dynamics/dynamics.hpp"

namespace glidekit::sim {

PreflightResult check_buoyancy_budget(const vehicle::Vehicle& v, const dynamics::WaterTable& water,
                                      double engine_volume_m3, double shallow_m, double deep_m) {
  PreflightResult r;
  const double m = v.mass_kg();
  const double E = engine_volume_m3;
  const double top = std::clamp(shallow_m, 0.0, water.max_depth_m());
  const double bottom = std::clamp(deep_m, top, water.max_depth_m());
  double dive = std::numeric_limits<double>::infinity(), climb = dive;
  double dive_z = top, climb_z = bottom, rho_at_dive = 0, rho_at_climb = 0;
  const int n = std::max(1, static_cast<int>(std::ceil((bottom - top) / water.step_m())));
  for (int i = 0; i <= n; ++i) {
    const double z = top + (bottom - top) * i / n;
    const ocean::WaterProperties w = water.at(z);
    const double V = dynamics::hull_volume(v, w.pressure_dbar, w.temperature_c);
    const double heavy = m - w.density_kg_m3 * (V - E);  // m_net(z, -E)
    const double light = w.density_kg_m3 * (V + E) - m;  // -m_net(z, +E)
    if (heavy < dive) dive = heavy, dive_z = z, rho_at_dive = w.density_kg_m3;
    if (light < climb) climb = light, climb_z = z, rho_at_climb = w.density_kg_m3;
  }
  r.dive_margin_kg = dive;
  r.climb_margin_kg = climb;
  EndCondition& e = r.end;
  e.engine_volume_m3 = E;
  e.band_top_m = top;
  e.band_bottom_m = bottom;
  if (!(dive > 0)) {
    e.code = EndCode::too_light_to_dive;
    e.depth_m = dive_z;
    e.value = dive;  // net mass, kg (< 0: buoyant)
    e.engine_buoyancy_kg = rho_at_dive * E;
  } else if (!(climb > 0)) {
    e.code = EndCode::too_heavy_to_climb;
    e.depth_m = climb_z;
    e.value = climb;  // -net mass, kg (< 0: heavy)
    e.engine_buoyancy_kg = rho_at_climb * E;
  }
  return r;
}

}  // namespace glidekit::sim
