// The summary numbers of a run (`glidekit simulate --json`): the means over its completed
// cycles, the energy, the endurance and range they imply, and how the run ended.
#pragma once

#include "glidekit/sim/data.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::sim {

struct Summary {
  long cycles = 0;
  long cycles_averaged = 0;  // cycles the means are taken over (the first is dropped when >= 2)
  double duration_s = 0;
  double mean_horizontal_speed_m_s = 0;  // through water
  double mean_speed_over_ground_m_s = 0;
  double cycle_duration_s = 0;
  double cycle_distance_m = 0;  // through water
  double cycle_distance_over_ground_m = 0;
  double energy_per_cycle_j = 0;
  actuators::ConsumerArray energy_per_cycle_by_consumer_j{};
  double mean_power_w = 0;
  double endurance_days = 0;
  double range_km = 0;
  double total_energy_j = 0;
  double battery_remaining_j = 0;
  EndCondition end;  // Data::end

  bool failed() const noexcept { return end.failed(); }
};

/// Means over the completed cycles after the first (the start from rest is a transient); over
/// all cycles when only one; over the whole run when none.
Summary summarize(const Model& m, const Data& d);

}  // namespace glidekit::sim
