// sim::summarize(): a run's summary numbers from its cycles (sim/summary.hpp).
#include "glidekit/sim/summary.hpp"

#include <cmath>

namespace glidekit::sim {

using actuators::ConsumerArray;

Summary summarize(const Model& m, const Data& d) {
  Summary s;
  s.cycles = static_cast<long>(d.cycles.size());
  s.duration_s = d.t_s;
  s.end = d.end;
  s.total_energy_j = d.energy.total_j();
  s.battery_remaining_j = actuators::remaining_j(m.actuators.battery, d.battery);
  // Means over the completed cycles after the first (the start from rest is a transient);
  // over all cycles when only one; over the whole run when none.
  double T = 0, dw = 0, dg = 0, E = 0;
  ConsumerArray Ec{};
  std::size_t first = d.cycles.size() >= 2 ? 1 : 0;
  for (std::size_t i = first; i < d.cycles.size(); ++i) {
    const CycleRecord& c = d.cycles[i];
    T += c.duration_s();
    dw += c.distance_through_water_m;
    dg += c.distance_over_ground_m;
    E += c.energy_j_total();
    for (std::size_t k = 0; k < actuators::kConsumerCount; ++k) Ec[k] += c.energy_j[k];
  }
  const auto n = static_cast<double>(d.cycles.size() - first);
  s.cycles_averaged = static_cast<long>(d.cycles.size() - first);
  if (d.cycles.empty()) {
    T = d.t_s;
    const Vector3 p = dynamics::position(d.x);
    dg = std::hypot(p.x(), p.y());
    dw = std::hypot(d.water_track_ned.x(), d.water_track_ned.y());
    E = d.energy.total_j();
  } else {
    s.cycle_duration_s = T / n;
    s.cycle_distance_m = dw / n;
    s.cycle_distance_over_ground_m = dg / n;
    s.energy_per_cycle_j = E / n;
    for (std::size_t k = 0; k < actuators::kConsumerCount; ++k)
      s.energy_per_cycle_by_consumer_j[k] = Ec[k] / n;
  }
  if (T > 0) {
    s.mean_horizontal_speed_m_s = dw / T;
    s.mean_speed_over_ground_m_s = dg / T;
    s.mean_power_w = E / T;
  }
  if (s.mean_power_w > 0) {
    const double endurance_s = m.actuators.battery.usable_j() / s.mean_power_w;
    s.endurance_days = endurance_s / 86400.0;
    s.range_km = endurance_s * s.mean_speed_over_ground_m_s / 1000.0;
  }
  return s;
}

}  // namespace glidekit::sim
