#include "glidekit/sim/envelope.hpp"

#include <cmath>

#include "glidekit/dynamics/dynamics.hpp"

namespace glidekit::sim {

namespace {

EndCondition ended(const Data& d, EndCode code, double value = 0, double limit = 0) {
  EndCondition e;
  e.code = code;
  e.t_s = d.t_s;
  e.cycles = static_cast<long>(d.cycles.size());
  e.value = value;
  e.limit = limit;
  return e;
}

}  // namespace

EndCondition check_end(const Model& m, const Data& d) {
  const Settings& s = m.settings;
  const double t = d.t_s;
  if (!d.x.allFinite()) return ended(d, EndCode::non_finite_state);
  const Vector3 p = dynamics::position(d.x);
  // Out of the water first: above the surface no check of the flight model means anything,
  // and a glider that broaches leaves its envelope on the way (tail first, pitched the wrong
  // way): checked after them, the envelope was reported instead of the broach.
  if (p.z() < 0) {
    if (d.act.phase == actuators::Phase::surface) return ended(d, EndCode::surfaced);
    // A broach: the glider came out of the water while diving or climbing. Diving after an
    // inflection, the engine could not make it heavy before it got there.
    EndCondition c = ended(d, EndCode::broached, p.z());
    c.phase = d.act.phase;
    c.after_inflection = d.ctl.yoyo.inflections > 0 && d.act.phase == actuators::Phase::dive;
    c.since_inflection_s = t - d.ctl.yoyo.phase_start_s;
    c.inflection_depth_m = d.inflection_depth_m;
    c.inflection_rise_m_s = d.inflection_rise_m_s;
    return c;
  }
  const Vector3 e = dynamics::euler_from_quaternion(dynamics::attitude(d.x));
  if (std::abs(e[1]) > s.max_abs_pitch_rad)
    return ended(d, EndCode::pitch_envelope, e[1], s.max_abs_pitch_rad);
  if (std::abs(e[0]) > s.max_abs_roll_rad)
    return ended(d, EndCode::roll_envelope, e[0], s.max_abs_roll_rad);
  // Angle of attack, once the glider flies (from its first inflection on, and above a speed:
  // the launch from rest may slide tail first, and at rest the flow angle means nothing):
  // beyond the limit the glider flies tail first, outside what the flight model describes.
  // Not while it is being carried to the surface: diving after an inflection, still light
  // (buoyancy above weight) and rising, it slides up tail first because the engine has not
  // yet made it heavy; that ends as a broach (above) or, once the engine catches up, as a
  // dive, and the broach is the cause to report, not the flow angle on the way.
  const double speed = d.dyn.nu_r.head<3>().norm();
  const double aoa = std::atan2(d.dyn.nu_r[2], d.dyn.nu_r[0]);
  const bool carried_up = d.act.phase == actuators::Phase::dive && d.dyn.B_n > d.dyn.W_n &&
                          d.dyn.p_dot.z() < 0;  // NED: rising
  if (d.ctl.yoyo.inflections > 0 && !carried_up && speed > s.min_speed_for_aoa_m_s &&
      std::abs(aoa) > s.max_abs_angle_of_attack_rad) {
    EndCondition c =
        ended(d, EndCode::angle_of_attack_envelope, aoa, s.max_abs_angle_of_attack_rad);
    c.speed_m_s = speed;
    return c;
  }
  if (speed > s.max_speed_m_s) return ended(d, EndCode::speed_envelope, speed, s.max_speed_m_s);
  // Grounding: at or below the bottom under the glider (a bathymetry's, or the constant).
  if (const std::optional<double> bottom = m.ocean->bottom_depth_at(p);
      bottom && p.z() >= *bottom) {
    EndCondition c = ended(d, EndCode::hit_bottom, p.z(), *bottom);
    c.north_m = p.x();
    c.east_m = p.y();
    return c;
  }
  if (!m.ocean->covers_bottom(p)) {
    EndCondition o = ended(d, EndCode::outside_bathymetry);
    o.detail = m.ocean->bathymetry()->outside_reason(p);
    return o;
  }
  if (!m.dyn.water.covers(p.z()) || !m.ocean->covers_depth(p.z()))
    return ended(d, EndCode::outside_water_column, p.z(), m.max_depth_m);
  // A current field whose data end (a gridded current with outside: error, ocean/current.hpp).
  if (const ocean::CurrentField* c = m.dyn.current; c != nullptr && !c->covers(p, t)) {
    EndCondition o = ended(d, EndCode::outside_current);
    o.detail = c->outside_reason(p, t);
    return o;
  }
  if (actuators::empty(m.actuators.battery, d.battery)) return ended(d, EndCode::battery_empty);
  if (s.duration_s && t + 1e-9 >= *s.duration_s)
    return ended(d, EndCode::duration, t, *s.duration_s);
  if (t >= s.max_duration_s) return ended(d, EndCode::max_duration, t, s.max_duration_s);
  return {};
}

}  // namespace glidekit::sim
