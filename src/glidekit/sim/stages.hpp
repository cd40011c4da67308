// The stages of one controller tick (sim::tick, sim/simulator.cpp), one file each, in the
// order tick() calls them (MuJoCo's mj_step: one stage per file):
//
//   measure()            sim/sensors.cpp     what the glider's sensors read at t0
//   (control::update)    control/            the controllers' commands, held until t1
//   command_actuators()  sim/actuation.cpp   the actuators start moving toward the commands
//   integrate()          sim/integrate.cpp   the state from t0 to t1 (no step crosses a tick)
//   evaluate()           sim/integrate.cpp   the right-hand side at (t1, x): Data::dyn
//   account()            sim/accounting.cpp  energy per consumer, track through the water,
//                                            the cycle's deepest point
//   check_end()          sim/envelope.cpp    the envelope and the end conditions at t1
//   record_if_due()      sim/time_series.cpp a time-series row at the output interval
#pragma once

#include "glidekit/control/controller.hpp"
#include "glidekit/sim/data.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::sim {

/// The sensors at (d.t_s, d.x), from d.dyn evaluated there: depth, altitude, attitude, heading
/// rate, velocity over ground.
control::Measurements measure(const Model& m, const Data& d) noexcept;

/// Command the actuators at t0 with d.cmd (zero-order hold; the engine's rate at the t0
/// pressure), and select the hotel load of the commanded phase.
void command_actuators(const Model& m, Data& d, double t0_s, double pressure_dbar);

/// Integrate d.x from d.t_s to t1 with the model's integrator; d.t_s becomes t1.
void integrate(const Model& m, Data& d, double t1_s);

/// Evaluate the right-hand side at (d.t_s, d.x) into d.dyn (the scratch the sensors, the end
/// checks and the recorder read).
void evaluate(const Model& m, Data& d) noexcept;

/// Velocity through the water in NED, m/s, from d.dyn (after evaluate()).
Vector3 water_velocity_ned(const dynamics::Data& dd) noexcept;

/// Book the tick [t0, d.t_s]: the energy each consumer drew, the track through the water
/// (trapezoid between v_w0 at t0 and the velocity in d.dyn at t1), the cycle's deepest point.
void account(const Model& m, Data& d, double t0_s, const Vector3& v_w0) noexcept;

/// Begin a yo-yo cycle at d.t_s (init) / close the running one and begin the next.
void start_cycle(Data& d) noexcept;
void close_cycle(Data& d);
/// Note the depth and vertical speed at an inflection (to explain a broach).
void note_inflection(Data& d) noexcept;

/// Append a time-series row (sim/time_series.hpp) when one is due at the output interval.
void record_if_due(const Model& m, Data& d);

}  // namespace glidekit::sim
