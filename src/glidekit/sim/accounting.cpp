// Stage: the run's books (sim/stages.hpp): energy per consumer, the track through the water,
// and the per-cycle records.
#include <algorithm>
#include <cmath>

#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/sim/stages.hpp"

namespace glidekit::sim {

void account(const Model& m, Data& d, double t0_s, const Vector3& v_w0) noexcept {
  actuators::ConsumerArray dE{};
  actuators::energy_between(m.actuators, d.act, t0_s, d.t_s, dE);
  actuators::charge(d.energy, d.battery, dE);
  d.water_track_ned += 0.5 * (d.t_s - t0_s) * (v_w0 + water_velocity_ned(d.dyn));
  d.cycle_max_depth_m = std::max(d.cycle_max_depth_m, d.x[dynamics::kPos + 2]);
}

void start_cycle(Data& d) noexcept {
  d.cycle_start_s = d.t_s;
  d.cycle_start_ground = dynamics::position(d.x);
  d.cycle_start_water = d.water_track_ned;
  d.cycle_start_energy = d.energy.energy_j;
  d.cycle_max_depth_m = d.x[dynamics::kPos + 2];
}

void close_cycle(Data& d) {
  CycleRecord c;
  c.index = static_cast<int>(d.cycles.size()) + 1;
  c.t_start_s = d.cycle_start_s;
  c.t_end_s = d.t_s;
  const Vector3 dg = dynamics::position(d.x) - d.cycle_start_ground;
  const Vector3 dw = d.water_track_ned - d.cycle_start_water;
  c.distance_over_ground_m = std::hypot(dg.x(), dg.y());
  c.distance_through_water_m = std::hypot(dw.x(), dw.y());
  c.max_depth_m = d.cycle_max_depth_m;
  for (std::size_t i = 0; i < actuators::kConsumerCount; ++i)
    c.energy_j[i] = d.energy.energy_j[i] - d.cycle_start_energy[i];
  d.cycles.push_back(c);
  start_cycle(d);
}

void note_inflection(Data& d) noexcept {
  d.inflection_depth_m = d.x[dynamics::kPos + 2];
  d.inflection_rise_m_s = -d.dyn.p_dot.z();  // p_dot = R(q) v, NED: down positive
}

}  // namespace glidekit::sim
