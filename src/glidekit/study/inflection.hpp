// The shallow inflection flown by the 6-DOF (the optimisation's `engine_reverses` constraint):
// does the engine make the glider heavy, and the moving mass pitch it over, before the climb
// carries it through the surface?
//
// The run is flown as `glidekit simulate` flies it (sim::init/tick: the yo-yo, pitch and
// heading controllers, the actuators' rates, the engine's depth-dependent return rate), from
// the launch through one dive and one climb, so the climb arrives at the shallow inflection in
// its own steady glide, and on until, after that inflection, the vertical speed turns down
// (the glider is heavy and diving); then through the next cycles' shallow inflections, as many
// as asked, and the worst counts (the first climb follows a dive from rest, the later ones a
// periodic cycle; on the seed study a design 0.3 m under at the first broached at the second).
// What it measures, per inflection:
//   rise   = z_inf - z_min, the height the glider climbs above the inflection depth z_inf;
//   margin = z_min, the least depth after the inflection (> 0: it stayed under water).
// Past the surface the flight goes on in the surface water held upward (dynamics::WaterTable
// holds the surface values above z = 0; the envelope's broach is noted and the flight
// continued), so a design that broaches gets margin = z_min < 0, the height above the surface
// its climb would carry it to: continuous across the surface and falling with the stroke near
// it, as a search's constraint must be (an extrapolation from the broach instead jumped by tens
// of metres between neighbouring strokes; metres above the surface the held-up water is no
// physics and the margin is no longer monotone, docs/optimisation.md).
// The quasi-steady estimate this replaces ((2/3) w E / q, the engine's return alone) left the
// pitch-over out: the moving mass goes to the dive's trim while the engine still holds the
// climb's volume, so a nose-mounted engine keeps the nose up until its oil is back. It
// flagged the seed's design, which flies, and passed designs that broach.
#pragma once

#include <string>

#include "glidekit/sim/model.hpp"

namespace glidekit::study {

struct ShallowInflection {
  bool flown = false;     // every inflection asked for was flown to its turn
  std::string reason;     // why not, when not flown (the run's own end)
  bool broached = false;  // it came out of the water (z < 0)
  double inflection_time_s = 0;
  double inflection_depth_m = 0;            // z_inf, where the climb was when it inflected
  double rise_speed_at_inflection_m_s = 0;  // w_inf, up positive
  double margin_m = 0;                      // z_min, the least depth (< 0: above the surface)
  double rise_m = 0;                        // z_inf - margin
  double turn_time_s = 0;                   // inflection to the vertical speed turning down
  int inflections = 0;                      // shallow inflections flown (this the worst)
};

/// Fly m (its yo-yo, controllers and actuators; the time series not recorded) through its
/// first `inflections` shallow inflections; the one with the least margin. Never throws for a
/// flight that fails: `flown` is false with the reason (also when the vertical speed has not
/// turned down `max_turn_s` after an inflection).
/// `max_time_s` bounds the whole flight (a design that never completes its cycles).
ShallowInflection fly_shallow_inflection(const sim::Model& m, int inflections, double max_time_s,
                                         double max_turn_s = 900.0);

}  // namespace glidekit::study
