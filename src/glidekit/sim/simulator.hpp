// The simulation loop: controllers at their rate (zero-order hold), integration between
// ticks, recording, per-cycle accounting, envelope checks; and the run's summary.
//
//   init(M, D)           D at t = 0: at rest, level, at the initial depth, actuators neutral.
//   tick(M, D)           one controller period [t_k, t_k+1]: measure, command, integrate,
//                        account energy, check the envelope, record. False when the run ends.
//   finish(M, D)         the final time-series row, after the last controller update.
//   run(M, D)            init, tick until the end, finish; returns D.end_reason.
//   summarize(M, D)      the summary numbers of `glidekit simulate --json`.
#pragma once

#include <string>

#include "glidekit/sim/data.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::sim {

void init(const Model& m, Data& d);
bool tick(const Model& m, Data& d);
/// After the last tick: end the recorded time series at the final time and state.
void finish(const Model& m, Data& d);
const std::string& run(const Model& m, Data& d);

/// The dynamics inputs at t from the actuators' closed-form positions (inside a tick).
dynamics::Inputs inputs_at(const Model& m, const Data& d, double t_s) noexcept;
/// Names of the time-series columns (with units), in row order.
std::vector<std::string> time_series_columns();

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
  std::string end_reason;
  std::string end_advice;  // Data::end_advice
  bool failed = false;
};
Summary summarize(const Model& m, const Data& d);
/// A failed run's message: the end reason, and on a second line the advice if there is one.
std::string failure_message(const Summary& s);

}  // namespace glidekit::sim
