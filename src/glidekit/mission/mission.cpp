#include "glidekit/mission/mission.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <vector>

#include "glidekit/analysis/steady_glide.hpp"
#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/mission/navigation.hpp"
#include "glidekit/ocean/viscosity.hpp"
#include "glidekit/sim/simulator.hpp"
#include "glidekit/vehicle/hull_volume.hpp"

namespace glidekit::mission {

namespace {

/// What the glider's flight model predicts for its two phases, in the water in the middle of
/// the yo-yo band ([G05] ch. 5 steady glide, as sim::Model::finalize trims with): the glide-path
/// angles dead reckoning divides the depth rate by, and the mean horizontal speed through the
/// water over a yo, U = (cot|xi_d| + cot|xi_c|) / (1/|w_d| + 1/|w_c|) (equal depth excursions).
struct FlightModel {
  double xi_dive_rad = 0, xi_climb_rad = 0;
  double water_speed_m_s = 0;
};

FlightModel flight_model(const sim::Model& m) {
  const auto& y = m.control.yoyo;
  const vehicle::Vehicle& v = *m.vehicle;
  const double z = 0.5 * (y.dive_depth_m + y.climb_depth_m);
  const ocean::WaterProperties w = m.dyn.water.at(z);
  const double V_hull = vehicle::hull_volume_m3(v, w.pressure_dbar, w.temperature_c);
  const analysis::SteadyGlide sg(
      v, m.hydro, w.density_kg_m3,
      ocean::kinematic_viscosity(w.salinity_psu, w.temperature_c, w.density_kg_m3));
  const auto glide = [&](double dv, double theta) {
    return sg.from_net_mass_and_pitch(v.mass_kg() - w.density_kg_m3 * (V_hull + dv), theta);
  };
  const analysis::GlideSolution d = glide(-y.engine_volume_m3, -y.pitch_rad);
  const analysis::GlideSolution c = glide(y.engine_volume_m3, y.pitch_rad);
  FlightModel f;
  // Without a steady glide the pitch stands in for the path angle (no angle of attack).
  f.xi_dive_rad = d.feasible ? d.glide_angle_rad : -y.pitch_rad;
  f.xi_climb_rad = c.feasible ? c.glide_angle_rad : y.pitch_rad;
  if (d.feasible && c.feasible && std::abs(d.vertical_speed_m_s) > 0 &&
      std::abs(c.vertical_speed_m_s) > 0)
    f.water_speed_m_s =
        (1 / std::tan(std::abs(f.xi_dive_rad)) + 1 / std::tan(std::abs(f.xi_climb_rad))) /
        (1 / std::abs(d.vertical_speed_m_s) + 1 / std::abs(c.vertical_speed_m_s));
  return f;
}

double norm2(double a, double b) {
  return std::hypot(a, b);
}

}  // namespace

MissionResult run_mission(const sim::Model& base, const MissionParams& p,
                          const Progress& progress) {
  MissionResult r;
  const FlightModel fm = flight_model(base);
  r.water_speed_model_m_s = fm.water_speed_m_s;
  const actuators::BatteryParams& bat = base.actuators.battery;
  r.battery_usable_j = bat.usable_j();
  r.reserve_j = p.battery_reserve_fraction * r.battery_usable_j;
  const std::size_t n = p.waypoints.size();
  r.waypoints.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double n0 = i == 0 ? 0.0 : p.waypoints[i - 1].north_m;
    const double e0 = i == 0 ? 0.0 : p.waypoints[i - 1].east_m;
    r.waypoints[i].distance_m = norm2(p.waypoints[i].north_m - n0, p.waypoints[i].east_m - e0);
  }

  double t = 0, pn = 0, pe = 0, used = 0;  // mission clock, true position, battery drawn
  double cn = 0, ce = 0;                   // the glider's current estimate (none at launch)
  // The speed through water the navigator steers with: the flight model's until a segment's
  // dead reckoning gives its own.
  double U_nav = fm.water_speed_m_s > 0 ? fm.water_speed_m_s : 0.25;
  std::size_t wp = 0;
  int no_progress = 0;
  double last_dist = std::numeric_limits<double>::infinity();
  double next_track_s = 0;
  const ocean::CurrentField* current = base.dyn.current;
  // A surface point of the track (phase surface, level attitude, the last heading steered).
  const auto add_surface = [&r](double ts, double n_, double e_, double yaw, bool gps) {
    TrackPoint q{ts, n_, e_, 0.0};
    q.yaw_rad = yaw;
    q.phase = static_cast<int>(actuators::Phase::surface);
    q.gps_fix = gps;
    r.track.push_back(q);
  };
  add_surface(0, 0, 0, 0, true);  // the launch fix
  // A waypoint reached by dead reckoning waits for the next fix to be confirmed.
  struct PendingDr {
    std::size_t wp;
  };
  // The segment's dead-reckoned water track and true track, a sample per tick (the fix
  // re-reckons the first with the current it gives; the second is the model's truth).
  struct TrackSample {
    double drn, dre, Tu, true_n, true_e;
  };
  const auto reach = [&](std::size_t i, double ts, double used_j, const char* by) {
    WaypointResult& wr = r.waypoints[i];
    wr.reached = true;
    wr.reached_by = by;
    wr.t_s = ts;
    wr.energy_j = used_j;
    wr.battery_left_j = bat.usable_j() - used_j;
  };

  sim::Data d;
  while (true) {
    if (wp >= n) {
      r.reached_all = true;
      r.end_reason = fmt::format("reached all {} waypoints", n);
      break;
    }
    if (t >= p.max_mission_s) {
      r.end_reason = fmt::format("abort: mission time limit ({:.1f} days) reached at the surface",
                                 p.max_mission_s / 86400.0);
      break;
    }
    const Steer st =
        steer(p.waypoints[wp].north_m - pn, p.waypoints[wp].east_m - pe, U_nav, cn, ce);

    sim::Model m = base;
    m.control.heading.heading_rad = st.heading_rad;
    m.settings.initial_heading_rad = st.heading_rad;
    m.settings.initial_north_m = pn;
    m.settings.initial_east_m = pe;
    m.settings.start_time_s = t;
    m.settings.initial_battery_used_j = used;
    m.settings.record = false;
    m.settings.duration_s.reset();
    m.settings.max_duration_s = p.max_mission_s;
    m.control.yoyo.cycles = 0;
    sim::init(m, d);

    DiveRecord rec;
    rec.number = static_cast<int>(r.dives.size()) + 1;
    rec.waypoint = static_cast<int>(wp);
    rec.t_start_s = t;
    rec.start_north_m = pn;
    rec.start_east_m = pe;
    rec.heading_rad = st.heading_rad;
    rec.current_too_strong = st.current_too_strong;
    double drn = pn, dre = pe;  // dead reckoning through the water from the last fix
    double dr_dist = 0;
    // The active waypoint's distance when it became active and the yos flown by then (the
    // advance per yo of the overshoot rule is counted from there).
    double dist0 = norm2(p.waypoints[wp].north_m - pn, p.waypoints[wp].east_m - pe);
    long yos0 = 0;
    std::vector<PendingDr> pending;
    std::vector<TrackSample> segment;
    std::string stop;         // an abort or the end of the flight
    std::string surface_for;  // a waypoint reached in this yo asks to surface at its end
    bool ended = false;
    double t_prev = d.t_s;
    while (true) {
      const bool go = sim::tick(m, d);
      const double dt = d.t_s - t_prev;
      t_prev = d.t_s;
      const Vector3 pos = dynamics::position(d.x);
      // Dead reckoning over the tick from the glider's own sensors (depth rate, compass) and
      // its flight model's glide angle for the phase.
      const Vector3 eul = dynamics::euler_from_quaternion(dynamics::attitude(d.x));
      const double psi = eul[2];
      const double xi = d.act.phase == actuators::Phase::dive ? fm.xi_dive_rad : fm.xi_climb_rad;
      const double U = dead_reckoned_speed(d.dyn.p_dot.z(), xi);
      drn += U * std::cos(psi) * dt;
      dre += U * std::sin(psi) * dt;
      dr_dist += U * dt;
      rec.max_depth_m = std::max(rec.max_depth_m, pos.z());
      if (d.t_s + 1e-9 >= next_track_s) {
        TrackPoint q{d.t_s, pos.x(), pos.y(), pos.z()};
        q.roll_rad = eul[0];
        q.pitch_rad = eul[1];
        q.yaw_rad = psi;
        q.phase = static_cast<int>(d.act.phase);
        r.track.push_back(q);
        next_track_s = d.t_s + p.track_interval_s;
      }
      if (!go) {
        // The flight's own end (a code: its words are study::end_text's, the caller's).
        stop = sim::end_code_name(d.end.code);
        r.flight_end = d.end;
        r.failed = d.failed();
        ended = true;
        break;
      }
      if (p.abort_depth_m && pos.z() > *p.abort_depth_m) {
        stop = fmt::format("abort: depth {:.1f} m below the depth limit {:.1f} m at t = {:.0f} s",
                           pos.z(), *p.abort_depth_m, d.t_s);
        ended = true;
        break;
      }
      if (bat.usable_j() - d.battery.used_j < r.reserve_j) {
        stop = fmt::format(
            "abort: battery reserve ({:.0f} % of the usable energy) reached at t = {:.2f} days",
            100 * p.battery_reserve_fraction, d.t_s / 86400.0);
        ended = true;
        break;
      }
      if (d.t_s >= p.max_mission_s) {
        stop = fmt::format("abort: mission time limit ({:.1f} days) reached underwater",
                           p.max_mission_s / 86400.0);
        ended = true;
        break;
      }
      // Where the glider thinks it is: the water track plus the current it last estimated.
      const double Tu = d.t_s - rec.t_start_s;
      const double en = drn + cn * Tu, ee = dre + ce * Tu;
      segment.push_back({drn, dre, Tu, pos.x(), pos.y()});
      // Waypoint switching by dead reckoning, every tick (a Slocum's behaviour: the waypoint
      // counts as reached when the dead-reckoned position is inside its radius); the glider
      // re-aims underwater at the next one from where it thinks it is.
      if (wp < n && norm2(p.waypoints[wp].north_m - en, p.waypoints[wp].east_m - ee) <=
                        p.waypoints[wp].radius_m) {
        reach(wp, d.t_s, d.battery.used_j, "dead reckoning");
        pending.push_back({wp});
        if (p.surface_at_waypoints && wp + 1 < n)
          surface_for =
              fmt::format("waypoint {} (dead reckoning inside its radius)", p.waypoints[wp].name);
        ++wp;
        last_dist = std::numeric_limits<double>::infinity();
        no_progress = 0;
        if (wp < n) {
          const Steer s2 =
              steer(p.waypoints[wp].north_m - en, p.waypoints[wp].east_m - ee, U_nav, cn, ce);
          m.control.heading.heading_rad = s2.heading_rad;
          rec.reaim_heading_rad.push_back(s2.heading_rad);
          dist0 = norm2(p.waypoints[wp].north_m - en, p.waypoints[wp].east_m - ee);
          yos0 = static_cast<long>(d.cycles.size());
        }
      }
      const auto yos = static_cast<long>(d.cycles.size());
      if (yos > rec.yos) {
        rec.yos = yos;
        if (progress) progress(d.t_s, rec.number, static_cast<int>(std::min(wp, n - 1)));
        if (wp >= n) {
          rec.surfaced_for = "last waypoint (dead reckoning inside its radius)";
        } else if (!surface_for.empty()) {
          rec.surfaced_for = surface_for;  // an intermediate waypoint reached in this yo
        } else {
          const Waypoint& w = p.waypoints[wp];
          const double dist = norm2(w.north_m - en, w.east_m - ee);
          const double advance =
              yos > yos0 ? (dist0 - dist) / static_cast<double>(yos - yos0) : 0.0;
          if ((wp + 1 == n || p.surface_at_waypoints) && advance > 0 && dist < 0.5 * advance)
            rec.surfaced_for =
                fmt::format("{} (dead reckoning would pass it on the next yo)",
                            wp + 1 == n ? std::string("last waypoint") : "waypoint " + w.name);
          else if (p.surface_every_yos > 0 && yos >= p.surface_every_yos)
            rec.surfaced_for = fmt::format("every {} yos", p.surface_every_yos);
          else if (p.surface_every_s > 0 && Tu >= p.surface_every_s)
            rec.surfaced_for = fmt::format("every {:g} h", p.surface_every_s / 3600.0);
        }
        if (!rec.surfaced_for.empty()) break;
      }
    }

    // The segment's account: the GPS fix against the dead reckoning ([E01]).
    const Vector3 pos = dynamics::position(d.x);
    rec.t_end_s = d.t_s;
    rec.end_north_m = pos.x();
    rec.end_east_m = pos.y();
    const double Tu = rec.t_end_s - rec.t_start_s;
    if (Tu > 0) {
      rec.dac_est_north_m_s = (pos.x() - drn) / Tu;
      rec.dac_est_east_m_s = (pos.y() - dre) / Tu;
      rec.dac_true_north_m_s = (pos.x() - rec.start_north_m - d.water_track_ned.x()) / Tu;
      rec.dac_true_east_m_s = (pos.y() - rec.start_east_m - d.water_track_ned.y()) / Tu;
      rec.water_speed_est_m_s = dr_dist / Tu;
    }
    rec.dr_north_m = drn + cn * Tu;
    rec.dr_east_m = dre + ce * Tu;
    rec.energy_j = d.battery.used_j - used;
    used = d.battery.used_j;
    const double last_heading = m.control.heading.heading_rad;
    // The underwater time, the heading and the currents count for the waypoint steered to at
    // the segment's start (a switch underwater does not split the segment).
    WaypointResult& wr0 = r.waypoints[static_cast<std::size_t>(rec.waypoint)];
    wr0.heading_sum_rad_sin += Tu * std::sin(rec.heading_rad);
    wr0.heading_sum_rad_cos += Tu * std::cos(rec.heading_rad);
    wr0.dac_est_north_sum += Tu * rec.dac_est_north_m_s;
    wr0.dac_est_east_sum += Tu * rec.dac_est_east_m_s;
    wr0.dac_true_north_sum += Tu * rec.dac_true_north_m_s;
    wr0.dac_true_east_sum += Tu * rec.dac_true_east_m_s;
    wr0.time_on_leg_s += Tu;
    ++wr0.dives;
    t = d.t_s;
    pn = pos.x();
    pe = pos.y();
    if (ended) {
      for (const PendingDr& q : pending) {  // no fix follows: only the truth is known
        WaypointResult& wr = r.waypoints[q.wp];
        double best_true = std::numeric_limits<double>::infinity();
        for (const TrackSample& k : segment)
          best_true = std::min(best_true, norm2(p.waypoints[q.wp].north_m - k.true_n,
                                                p.waypoints[q.wp].east_m - k.true_e));
        wr.true_miss_m = best_true;
      }
      TrackPoint q{d.t_s, pos.x(), pos.y(), pos.z()};
      q.yaw_rad = last_heading;
      q.phase = static_cast<int>(d.act.phase);
      r.track.push_back(q);
      rec.surfaced_for = stop;
      r.dives.push_back(rec);
      r.end_reason = stop;
      break;
    }
    add_surface(t, pn, pe, last_heading, true);  // the surfacing's fix

    // At the surface: the fix confirms the arrivals made by dead reckoning on this segment
    // (the segment's track re-reckoned with the current this fix gives, as a pilot re-plots
    // the dive: p(t) = p_dr,water(t) + c_est t; confirmed when its closest approach is inside
    // the radius), and a fix inside the active waypoint's radius is an arrival itself.
    for (const PendingDr& q : pending) {
      const Waypoint& w = p.waypoints[q.wp];
      WaypointResult& wr = r.waypoints[q.wp];
      double best = std::numeric_limits<double>::infinity(), best_true = best;
      for (const TrackSample& k : segment) {
        best = std::min(best, norm2(w.north_m - (k.drn + rec.dac_est_north_m_s * k.Tu),
                                    w.east_m - (k.dre + rec.dac_est_east_m_s * k.Tu)));
        best_true = std::min(best_true, norm2(w.north_m - k.true_n, w.east_m - k.true_e));
      }
      wr.confirm_error_m = best;
      wr.true_miss_m = best_true;
      wr.confirmed_by_fix = best <= w.radius_m;
    }
    if (wp < n) {
      const Waypoint& w = p.waypoints[wp];
      const double dist = norm2(w.north_m - pn, w.east_m - pe);
      if (dist <= w.radius_m) {
        reach(wp, t, used, "GPS fix");
        WaypointResult& wr = r.waypoints[wp];
        wr.true_miss_m = dist;
        wr.confirm_error_m = dist;
        wr.confirmed_by_fix = true;
        ++wp;
        last_dist = std::numeric_limits<double>::infinity();
        no_progress = 0;
      }
    }
    cn = rec.dac_est_north_m_s;
    ce = rec.dac_est_east_m_s;
    if (rec.water_speed_est_m_s > 0) U_nav = rec.water_speed_est_m_s;
    // The surface interval: fix, call, drift with the surface current (kinematic, midpoint).
    rec.surface_s = p.gps_fix_s + p.iridium_call_s;
    const double e_surf = p.surfacing_energy_j + p.iridium_power_w * p.iridium_call_s;
    if (current != nullptr) {
      const Vector3 v0 = current->velocity_ned(Vector3(pn, pe, 0), t);
      const Vector3 vm = current->velocity_ned(
          Vector3(pn + 0.5 * rec.surface_s * v0.x(), pe + 0.5 * rec.surface_s * v0.y(), 0),
          t + 0.5 * rec.surface_s);
      rec.drift_north_m = vm.x() * rec.surface_s;
      rec.drift_east_m = vm.y() * rec.surface_s;
    }
    pn += rec.drift_north_m;
    pe += rec.drift_east_m;
    t += rec.surface_s;
    used += e_surf;
    rec.energy_j += e_surf;
    // The energy at an arrival by fix includes its surfacing (as before the dead reckoning).
    for (std::size_t i = 0; i < n; ++i)
      if (r.waypoints[i].reached && r.waypoints[i].reached_by == "GPS fix" &&
          r.waypoints[i].t_s == rec.t_end_s) {
        r.waypoints[i].energy_j = used;
        r.waypoints[i].battery_left_j = bat.usable_j() - used;
      }
    add_surface(t, pn, pe, last_heading, true);  // the fix before diving again
    r.dives.push_back(rec);
    if (bat.usable_j() - used < r.reserve_j) {
      r.end_reason = fmt::format(
          "abort: battery reserve ({:.0f} % of the usable energy) reached at the surface",
          100 * p.battery_reserve_fraction);
      break;
    }
    if (wp < n && p.abort_no_progress_surfacings > 0) {
      const Waypoint& w = p.waypoints[wp];
      const double d_now = norm2(w.north_m - pn, w.east_m - pe);
      no_progress = d_now >= last_dist - 1.0 ? no_progress + 1 : 0;
      last_dist = std::min(last_dist, d_now);
      if (no_progress >= p.abort_no_progress_surfacings) {
        r.end_reason = fmt::format(
            "abort: no progress towards waypoint '{}' over {} surfacings ({:.0f} m to go; "
            "estimated current {:.2f} m/s against a speed through water of {:.2f} m/s)",
            w.name, no_progress, d_now, norm2(cn, ce), U_nav);
        break;
      }
    }
  }
  r.t_end_s = t;
  r.energy_used_j = used;
  r.battery_left_j = bat.usable_j() - used;
  return r;
}

}  // namespace glidekit::mission
