#include "glidekit/sim/simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/sim/preflight.hpp"
#include "glidekit/sim/time_series.hpp"
#include "glidekit/sim/yaw_dynamics.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit::sim {

namespace {

using actuators::ConsumerArray;

double tick_period(const Model& m) {
  return 1.0 / m.control.rate_hz;
}

/// Velocity through the water in NED, m/s, from the dynamics scratch after kinematics().
Vector3 water_velocity_ned(const dynamics::Data& dd) {
  return dd.R * dd.nu_r.head<3>();
}

void evaluate(const Model& m, Data& d, double t, const dynamics::StateVector& x) {
  dynamics::StateVector xdot;
  dynamics::rhs(m.dyn, d.dyn, t, x, inputs_at(m, d, t), xdot);
}

void record(const Model& m, Data& d) {
  evaluate(m, d, d.t_s, d.x);
  append_time_series_row(m, d);
}

void start_cycle(Data& d) {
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

bool end(Data& d, std::string reason, bool failed, std::string advice = {}) {
  d.end_reason = std::move(reason);
  d.end_advice = std::move(advice);
  d.failed = failed;
  return false;
}

}  // namespace

namespace {

/// The steady glides of the two phases at the target pitch with the engine at either end of
/// its range, in the water in the middle of the yo-yo band (analysis/steady_glide, [G05]
/// ch. 5): the pitch feed-forward and the point where the heading gains are placed.
struct PhaseGlides {
  analysis::GlideSolution dive, climb;
  double depth_m = 0;
};

PhaseGlides phase_glides(const vehicle::Vehicle& v,
                         const std::shared_ptr<const hydro::HydroModel>& h,
                         const dynamics::WaterTable& water, const control::YoyoParams& y) {
  PhaseGlides g;
  g.depth_m = 0.5 * (y.dive_depth_m + y.climb_depth_m);
  const ocean::WaterProperties w = water.at(g.depth_m);
  const double V_hull = vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
  const analysis::SteadyGlide sg(
      v, h, w.density_kg_m3,
      ocean::kinematic_viscosity(w.salinity_psu, w.temperature_c, w.density_kg_m3));
  const auto glide = [&](double dv, double theta) {
    return sg.from_net_mass_and_pitch(v.mass_kg() - w.density_kg_m3 * (V_hull + dv), theta);
  };
  g.dive = glide(-y.engine_volume_m3, -y.pitch_rad);
  g.climb = glide(y.engine_volume_m3, y.pitch_rad);
  return g;
}

/// Pitch feed-forward per phase: the steady-glide moving-mass trim at the target pitch.
control::TrimFeedForward steady_trim(const vehicle::Vehicle& v, const PhaseGlides& g) {
  const double centre = 0.5 * (v.moving_mass.x_min_m + v.moving_mass.x_max_m);
  const auto trim = [&](const analysis::GlideSolution& s) {
    if (!s.feasible || !s.moving_mass_position_m) return centre;
    return std::clamp(*s.moving_mass_position_m, v.moving_mass.x_min_m, v.moving_mass.x_max_m);
  };
  control::TrimFeedForward t;
  t.dive_m = trim(g.dive);
  t.climb_m = trim(g.climb);
  t.surface_m = t.climb_m;
  return t;
}

/// Heading gains per phase placed on the vehicle's own yaw dynamics at the phase's steady
/// glide (control/heading.hpp, sim/yaw_dynamics.hpp). A phase without a steady glide keeps
/// zero gains (its run cannot fly that phase anyway).
void derive_heading_gains(const dynamics::Model& dm, const PhaseGlides& g,
                          vehicle::Steering steering, double rudder_to_hydro, double rate_rad_s,
                          double period_s, control::HeadingParams& hp) {
  const auto one = [&](const analysis::GlideSolution& s, control::Nomoto& yaw,
                       control::HeadingGains& gains) {
    const std::optional<SteadyPoint> p = steady_point(s, g.depth_m);
    if (!p) return;
    const HeadingDesign d = design_heading_gains(
        linearize_lateral(dm, *p, steering, rudder_to_hydro), hp, rate_rad_s, period_s);
    yaw = d.yaw;
    gains = d.gains;
  };
  one(g.dive, hp.dive_yaw, hp.dive);
  one(g.climb, hp.climb_yaw, hp.climb);
}

}  // namespace

void Model::finalize() {
  if (!vehicle || !hydro || !ocean)
    throw InputError(
        "simulation model: a vehicle, a hydrodynamic model and an ocean are required.");
  if (!(settings.step_s > 0) || !(control.rate_hz > 0) || !(settings.output_interval_s > 0))
    throw InputError(
        "simulation model: step_s, controller rate and output interval must be positive.");
  const auto& y = control.yoyo;
  const double start = settings.initial_depth_m.value_or(y.climb_depth_m);
  if (ocean->bottom_depth_m())
    max_depth_m = *ocean->bottom_depth_m() + 1.0;
  else
    max_depth_m = std::max({1.5 * y.dive_depth_m, y.dive_depth_m + 50.0, start + 50.0});
  dyn.vehicle = vehicle.get();
  dyn.hydro = hydro.get();
  dyn.current = ocean->current().get();
  dyn.gravity_m_s2 = kGravity;
  if (water_override) {
    dyn.water = *water_override;
  } else {
    const ocean::Ocean& o = *ocean;
    dyn.water = dynamics::WaterTable::sample([&o](double z) { return o.water_at(z); }, max_depth_m,
                                             settings.water_table_step_m);
  }
  max_depth_m = std::min(max_depth_m, dyn.water.max_depth_m());
  dyn.finalize();
  frame.emplace(ocean->origin());
  // Pitch feed-forward from the water the dynamics will fly in (so that a water override, a
  // test's uniform ocean or the Python module's, trims for the water it actually gets), and
  // the heading gains from the vehicle's yaw dynamics at the same glides.
  const PhaseGlides glides = phase_glides(*vehicle, hydro, dyn.water, control.yoyo);
  control.trim = steady_trim(*vehicle, glides);
  if (control.steering != vehicle::Steering::none && control.heading.derive_gains)
    derive_heading_gains(dyn, glides, control.steering, rudder_to_hydro,
                         control.steering == vehicle::Steering::rudder && actuators.rudder
                             ? actuators.rudder->rate_rad_s
                             : actuators.moving_mass.roll_rate_rad_s,
                         tick_period(*this), control.heading);
  // The RK4 step within its stability region for the vehicle's fastest mode at either glide
  // (|lambda h| <= 2.5 of RK4's ~2.8; sim/yaw_dynamics.hpp): a stiff roll damping, for one,
  // would otherwise grow without bound once the roll is excited.
  if (settings.step_auto && settings.integrator == IntegratorKind::rk4) {
    double rate = 0;
    for (const analysis::GlideSolution* gs : {&glides.dive, &glides.climb})
      if (const std::optional<SteadyPoint> p = steady_point(*gs, glides.depth_m))
        rate = std::max(rate, fastest_mode_rate(dyn, *p));
    const double period = tick_period(*this);
    if (rate > 0 && 2.5 / rate < settings.step_s)
      settings.step_s = period / std::ceil(period / (2.5 / rate));
  }
}

dynamics::Inputs inputs_at(const Model& m, const Data& d, double t_s) noexcept {
  dynamics::Inputs u;
  u.engine_volume_m3 = actuators::volume_at(d.act.engine, t_s);
  u.moving_mass_x_m = actuators::x_at(d.act.moving_mass, t_s);
  u.moving_mass_roll_rad = actuators::roll_at(d.act.moving_mass, t_s);
  u.rudder_rad = m.rudder_to_hydro * actuators::angle_at(d.act.rudder, t_s);
  u.thrust_n =
      m.actuators.thruster ? actuators::thrust_n(*m.actuators.thruster, d.act.thruster) : 0;
  return u;
}

void init(const Model& m, Data& d) {
  d = Data{};
  const double depth = m.settings.initial_depth_m.value_or(m.control.yoyo.climb_depth_m);
  const double t0 = m.settings.start_time_s;  // 0 unless a mission segment
  d.t_s = t0;
  d.battery.used_j = m.settings.initial_battery_used_j;
  dynamics::set_position(d.x,
                         Vector3(m.settings.initial_north_m, m.settings.initial_east_m, depth));
  dynamics::set_attitude(d.x,
                         dynamics::quaternion_from_euler(0, 0, m.settings.initial_heading_rad));
  // At rest relative to the water: nu = nu_c = [R^T v_c^n(p0, 0); 0].
  Vector6 nu0 = Vector6::Zero();
  if (m.dyn.current != nullptr)
    nu0.head<3>() = dynamics::attitude(d.x).toRotationMatrix().transpose() *
                    m.dyn.current->velocity_ned(dynamics::position(d.x), t0);
  dynamics::set_velocity(d.x, nu0);
  d.act.engine = actuators::initial_buoyancy_engine(m.vehicle->buoyancy_engine.range_m3, 0.0, t0);
  d.act.moving_mass =
      actuators::initial_moving_mass(m.actuators.moving_mass, m.control.trim.dive_m, 0.0, t0);
  if (m.actuators.rudder)
    d.act.rudder = actuators::initial_rudder(*m.actuators.rudder, 0.0, t0);
  else
    d.act.rudder.angle = actuators::hold(t0, 0.0);
  d.ctl.yoyo = control::initial_yoyo(t0, actuators::Phase::dive);
  d.columns = time_series_columns();
  if (m.settings.record) {
    const double n = m.settings.duration_s.value_or(86400.0) / m.settings.output_interval_s;
    d.rows.reserve(static_cast<std::size_t>(std::min(n + 2, 2.0e6)) * d.columns.size());
  }
  start_cycle(d);
  if (m.settings.record) {
    record(m, d);
    d.next_record_s = t0 + m.settings.output_interval_s;
  }
  // Can it dive and climb at all with the mission's engine volume (sim/preflight.hpp)? If
  // not, the run ends here, at t = 0, as a failure; the first tick() returns false.
  const control::YoyoParams& y = m.control.yoyo;
  const double start = m.settings.initial_depth_m.value_or(y.climb_depth_m);
  const PreflightResult pf =
      check_buoyancy_budget(*m.vehicle, m.dyn.water, y.engine_volume_m3,
                            std::min(start, y.climb_depth_m), y.dive_depth_m);
  if (!pf.failure.empty()) end(d, pf.failure, true, pf.advice);
}

bool tick(const Model& m, Data& d) {
  if (d.ticks == 0 && d.failed) return false;  // init found that it cannot fly
  const double t0 = d.t_s;
  const double t1 = m.settings.start_time_s + static_cast<double>(d.ticks + 1) * tick_period(m);
  const Vector3 p = dynamics::position(d.x);
  const Vector3 e = dynamics::euler_from_quaternion(dynamics::attitude(d.x));

  // 1. Measure and run the controllers (their commands are held until t1).
  evaluate(m, d, t0, d.x);
  control::Measurements meas;
  meas.depth_m = p.z();
  if (m.ocean->bottom_depth_m()) meas.altitude_m = *m.ocean->bottom_depth_m() - p.z();
  meas.pitch_rad = e[1];
  meas.yaw_rad = e[2];
  // Heading rate from the body rates, as a glider's attitude sensor gives it (Fossen 2021,
  // eq. 2.29): psi_dot = (q sin phi + r cos phi) / cos theta.
  meas.yaw_rate_rad_s = (d.dyn.nu[4] * std::sin(e[0]) + d.dyn.nu[5] * std::cos(e[0])) /
                        std::max(std::cos(e[1]), 1e-3);
  meas.v_north_m_s = d.dyn.p_dot.x();
  meas.v_east_m_s = d.dyn.p_dot.y();
  const Vector3 v_w0 = water_velocity_ned(d.dyn);
  const double pressure = d.dyn.water.pressure_dbar;
  d.cmd = control::update(m.control, d.ctl, meas, t0);
  if (d.cmd.inflected) {
    d.inflection_depth_m = p.z();
    d.inflection_rise_m_s = -d.dyn.p_dot.z();  // p_dot = R(q) v, NED: down positive
  }
  if (d.cmd.cycle_completed) close_cycle(d);
  if (d.cmd.done) return end(d, fmt::format("completed {} cycles", d.cycles.size()), false);

  // 2. Command the actuators at t0 (zero-order hold: rates at the t0 pressure).
  actuators::command(m.actuators.engine, m.vehicle->buoyancy_engine.range_m3, d.act.engine, t0,
                     d.cmd.engine_volume_m3, pressure);
  actuators::command(m.actuators.moving_mass, d.act.moving_mass, t0, d.cmd.moving_mass_x_m,
                     d.cmd.battery_roll_rad);
  if (m.actuators.rudder)
    actuators::command(*m.actuators.rudder, d.act.rudder, t0, d.cmd.rudder_rad);
  if (m.actuators.thruster)
    actuators::command(*m.actuators.thruster, d.act.thruster, d.cmd.thruster_u_v);
  d.act.phase = d.cmd.phase;

  // 3. Integrate to the next tick (the step never crosses it).
  auto f = [&m, &d](double t, const dynamics::StateVector& x, dynamics::StateVector& xdot) {
    dynamics::rhs(m.dyn, d.dyn, t, x, inputs_at(m, d, t), xdot);
  };
  if (m.settings.integrator == IntegratorKind::rk4) {
    d.steps += rk4_integrate_to(f, t0, t1, d.x, m.settings.step_s, d.rk4);
  } else {
    if (!d.dopri) d.dopri.emplace(m.settings.abs_tol, m.settings.rel_tol, m.settings.step_s);
    d.steps += d.dopri->integrate_to(f, t0, t1, d.x);
  }
  d.t_s = t1;
  ++d.ticks;

  // 4. Energy over the tick, and the track through the water (trapezoid at the ticks).
  ConsumerArray dE{};
  actuators::energy_between(m.actuators, d.act, t0, t1, dE);
  actuators::charge(d.energy, d.battery, dE);
  evaluate(m, d, t1, d.x);
  d.water_track_ned += 0.5 * (t1 - t0) * (v_w0 + water_velocity_ned(d.dyn));

  // 5. Envelope and end conditions.
  const Vector3 p1 = dynamics::position(d.x);
  const Vector3 e1 = dynamics::euler_from_quaternion(dynamics::attitude(d.x));
  d.cycle_max_depth_m = std::max(d.cycle_max_depth_m, p1.z());
  if (!d.x.allFinite())
    return end(d, fmt::format("the state became NaN or infinite at t = {:.1f} s", t1), true);
  if (m.settings.record && d.t_s + 1e-9 >= d.next_record_s) {
    record(m, d);
    d.next_record_s += m.settings.output_interval_s;
    if (d.next_record_s <= d.t_s) d.next_record_s = d.t_s + m.settings.output_interval_s;
  }
  const double speed = d.dyn.nu_r.head<3>().norm();
  if (std::abs(e1[1]) > m.settings.max_abs_pitch_rad)
    return end(d,
               fmt::format("pitch {:.1f} deg at t = {:.1f} s is outside the envelope (+/-{:.0f} "
                           "deg)",
                           e1[1] * kRadToDeg, t1, m.settings.max_abs_pitch_rad * kRadToDeg),
               true);
  if (std::abs(e1[0]) > m.settings.max_abs_roll_rad)
    return end(d,
               fmt::format("roll {:.1f} deg at t = {:.1f} s is outside the envelope (+/-{:.0f} "
                           "deg)",
                           e1[0] * kRadToDeg, t1, m.settings.max_abs_roll_rad * kRadToDeg),
               true);
  // Angle of attack, once the glider flies (from its first inflection on, and above a speed:
  // the launch from rest may slide tail first, and at rest the flow angle means nothing):
  // beyond the limit the glider flies tail first, outside what the flight model describes.
  const double aoa = std::atan2(d.dyn.nu_r[2], d.dyn.nu_r[0]);
  if (d.ctl.yoyo.inflections > 0 && speed > m.settings.min_speed_for_aoa_m_s &&
      std::abs(aoa) > m.settings.max_abs_angle_of_attack_rad)
    return end(
        d,
        fmt::format("angle of attack {:.1f} deg at t = {:.1f} s (speed {:.2f} m/s) is "
                    "outside the envelope (+/-{:.0f} deg)",
                    aoa * kRadToDeg, t1, speed, m.settings.max_abs_angle_of_attack_rad * kRadToDeg),
        true);
  if (speed > m.settings.max_speed_m_s)
    return end(d,
               fmt::format("speed through the water {:.2f} m/s at t = {:.1f} s is above the "
                           "envelope ({:.2f} m/s)",
                           speed, t1, m.settings.max_speed_m_s),
               true);
  if (p1.z() < 0) {
    if (d.act.phase == actuators::Phase::surface)
      return end(d, fmt::format("surfaced after {} cycles", d.cycles.size()), false);
    std::string why =
        fmt::format("broached the surface while {} at t = {:.1f} s",
                    d.act.phase == actuators::Phase::dive ? "diving" : "climbing", t1);
    if (d.ctl.yoyo.inflections == 0 || d.act.phase != actuators::Phase::dive)
      return end(d, why, true);
    why += fmt::format(", {:.0f} s after inflecting at {:.1f} m while rising at {:.2f} m/s",
                       t1 - d.ctl.yoyo.phase_start_s, d.inflection_depth_m, d.inflection_rise_m_s);
    return end(d, why, true,
               "the engine could not make the glider heavy before it reached the surface: try a "
               "deeper mission.yoyo.climb_depth_m, a smaller buoyancy_fraction or a shallower "
               "pitch_deg");
  }
  if (m.ocean->bottom_depth_m() && p1.z() >= *m.ocean->bottom_depth_m())
    return end(
        d, fmt::format("hit the bottom ({:.1f} m) at t = {:.1f} s", *m.ocean->bottom_depth_m(), t1),
        true);
  if (!m.dyn.water.covers(p1.z()) || !m.ocean->covers_depth(p1.z()))
    return end(d,
               fmt::format("depth {:.1f} m at t = {:.1f} s is outside the water column the run "
                           "was built for (to {:.1f} m)",
                           p1.z(), t1, m.max_depth_m),
               true);
  // A current field whose data end (a gridded current with outside: error, ocean/current.hpp).
  if (const ocean::CurrentField* c = m.dyn.current; c != nullptr && !c->covers(p1, t1))
    return end(d, c->outside_reason(p1, t1), true);
  if (actuators::empty(m.actuators.battery, d.battery))
    return end(d, fmt::format("battery empty at t = {:.1f} s ({:.2f} days)", t1, t1 / 86400.0),
               false);
  if (m.settings.duration_s && d.t_s + 1e-9 >= *m.settings.duration_s)
    return end(d, fmt::format("reached the duration ({:.0f} s)", *m.settings.duration_s), false);
  if (d.t_s >= m.settings.max_duration_s)
    return end(d, fmt::format("reached the maximum duration ({:.0f} s)", m.settings.max_duration_s),
               false);
  return true;
}

void finish(const Model& m, Data& d) {
  if (!m.settings.record || !d.x.allFinite() || d.rows.size() < d.columns.size()) return;
  // The time series ends at the last time, recorded after the last controller update (so the
  // final row carries the cycle the run ended on): replace a row already taken at that time.
  if (d.rows[d.rows.size() - d.columns.size()] >= d.t_s)
    d.rows.resize(d.rows.size() - d.columns.size());
  record(m, d);
}

const std::string& run(const Model& m, Data& d) {
  init(m, d);
  while (tick(m, d)) {
  }
  finish(m, d);
  return d.end_reason;
}

Summary summarize(const Model& m, const Data& d) {
  Summary s;
  s.cycles = static_cast<long>(d.cycles.size());
  s.duration_s = d.t_s;
  s.end_reason = d.end_reason;
  s.end_advice = d.end_advice;
  s.failed = d.failed;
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

std::string failure_message(const Summary& s) {
  return s.end_advice.empty() ? s.end_reason : s.end_reason + "\n  " + s.end_advice;
}

}  // namespace glidekit::sim
