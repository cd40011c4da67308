// Pitch controller: moving-mass position = steady-glide trim (feed-forward) + PI on pitch error.
//
// Capture: after a (re)start (each inflection) the command is x_ff - Kp e with the integrator
// at rest until the pitch first comes within capture_deg of the new target (or
// capture_timeout_s has passed); the PI then takes over. A PI acting on the whole 2x35 deg step of
// an inflection winds up (e of ~70 deg for tens of seconds) and the glider overshoots its new pitch
// by 7-23 deg; moving the mass towards the trim and servoing once near the target is what gliders
// do (the Slocum moves its battery to the position for the commanded pitch, then servos). The
// proportional term stays: the feed-forward alone pitches over too slowly at a 10 m inflection
// (docs/actuators-control.md, "Pitch").
//
//   e = theta_target - theta;  x = x_ff - (Kp e + Ki integral(e) dt)
// (moving the mass aft, x decreasing, raises the nose, so positive gains enter with a minus).
// Inside the deadband (|e| <= deadband) the previous command is held and the integrator is
// frozen: no motion, no energy, as on real gliders. Anti-windup: the integrator is not
// advanced when the output is saturated at a travel limit and the error would push further.
// The feed-forward x_ff is supplied by the caller each tick (e.g. the steady-glide trim for
// the phase, analysis/steady_glide).
#pragma once

#include "glidekit/core/config.hpp"

namespace glidekit::control {

struct PitchParams {
  double kp_m_per_rad = 0;    // proportional gain
  double ki_m_per_rad_s = 0;  // integral gain
  double deadband_rad = 0;
  double capture_rad = 0;           // integrator at rest until |e| first falls within this (0: off)
  double capture_timeout_s = 0;     // ... or until this long after the (re)start
  double x_min_m = 0, x_max_m = 0;  // moving-mass travel limits
};

/// Keys (mission.pitch_control): kp_m_per_deg (0.0008), ki_m_per_deg_s (0.0001),
/// deadband_deg (1), capture_deg (5), capture_timeout_s (120). Limits from the vehicle's moving
/// mass.
PitchParams read_pitch(cfg::Reader& r, double x_min_m, double x_max_m);

struct PitchState {
  double integral_rad_s = 0;  // integral of e
  double last_t_s = 0;
  double start_t_s = 0;  // time of the first update since the (re)start
  double last_command_m = 0;
  bool started = false;
  bool captured = false;  // |e| has been within capture_rad since the (re)start
};

/// (params, state, target, measured pitch, feed-forward, t) => moving-mass position [m].
double update(const PitchParams& p, PitchState& s, double pitch_target_rad, double pitch_rad,
              double feed_forward_m, double t_s) noexcept;

}  // namespace glidekit::control
