// The simulation loop: controllers at their rate (zero-order hold), integration between
// ticks, accounting, the end checks and recording (sim/stages.hpp, one file per stage).
//
//   init(M, D)           D at t = 0: at rest, level, at the initial depth, actuators neutral;
//                        the pre-flight buoyancy check (sim/preflight.hpp).
//   tick(M, D)           one controller period [t_k, t_k+1]: sensors, controllers, actuators,
//                        integration, accounting, end checks, recording. False when the run
//                        ends (D.end says how: sim/end.hpp).
//   finish(M, D)         the final time-series row, after the last controller update.
//   run(M, D)            init, tick until the end, finish; returns D.end.code.
//   summarize(M, D)      the summary numbers of `glidekit simulate --json` (sim/summary.hpp).
#pragma once

#include <string>
#include <vector>

#include "glidekit/sim/data.hpp"
#include "glidekit/sim/end.hpp"
#include "glidekit/sim/model.hpp"
#include "glidekit/sim/summary.hpp"

namespace glidekit::sim {

void init(const Model& m, Data& d);
bool tick(const Model& m, Data& d);
/// After the last tick: end the recorded time series at the final time and state.
void finish(const Model& m, Data& d);
EndCode run(const Model& m, Data& d);

/// The dynamics inputs at t from the actuators' closed-form positions (inside a tick).
dynamics::Inputs inputs_at(const Model& m, const Data& d, double t_s) noexcept;
/// Names of the time-series columns (with units), in row order.
std::vector<std::string> time_series_columns();

}  // namespace glidekit::sim
