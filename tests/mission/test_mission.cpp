// mission/mission: short missions through the 6-DOF (a few km, a few hours of flight), on and
// off the easy axis, and the aborts.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glidekit/io/mission_output.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/mission/mission.hpp"

namespace glidekit {
namespace {

struct Flown {
  io::SimRun run;
  mission::MissionResult r;
};

/// east-sea-60kg in east-sea-summer, 10-200 m at 35 deg, with `current` and `mission` keys.
Flown fly(const std::string& current, const std::string& mission_keys) {
  const std::string yaml =
      "vehicle: {builtin: east-sea-60kg}\n"
      "ocean: {builtin: east-sea-summer, latitude_deg: 37.5, longitude_deg: 130.9, current: " +
      current +
      "}\n"
      "mission:\n"
      "  yoyo: {climb_depth_m: 10, dive_depth_m: 200, pitch_deg: 35, cycles: 1}\n"
      "  start_utc: 2026-06-01T00:00:00Z\n" +
      mission_keys;
  Flown f{io::read_sim_run(io::load_run_text(yaml, "<test>")), {}};
  f.r = mission::run_mission(f.run.model, f.run.mission);
  return f;
}

double heading_deg(const mission::MissionResult& r, std::size_t wp) {
  const auto& w = r.waypoints[wp];
  double h = std::atan2(w.heading_sum_rad_sin, w.heading_sum_rad_cos) * 180 / kPi;
  return h < 0 ? h + 360 : h;
}

TEST(Mission, EastAgainstACurrentFromTheNorth) {
  // The pilot's case, shortened to 4 km: arrives, crabbing north of east, at an ETA close to
  // distance over the speed made good the flight model predicts.
  const Flown f = fly("{type: uniform, speed_m_s: 0.3, direction_deg: 180}",
                      "  surface_every_h: 1\n"
                      "  waypoints: [{name: E4, x_m: 4000, y_m: 0, radius_m: 500}]\n");
  const auto& r = f.r;
  ASSERT_TRUE(r.reached_all) << r.end_reason;
  EXPECT_FALSE(r.failed);
  const auto& w = r.waypoints[0];
  EXPECT_TRUE(w.reached);
  // Steering north of east (into the current), and not absurdly so.
  const double h = heading_deg(r, 0);
  EXPECT_LT(h, 90.0);
  EXPECT_GT(h, 20.0);
  // Each dive after the first steers with a current estimate: north of east by the crab angle.
  for (std::size_t i = 1; i < r.dives.size(); ++i)
    EXPECT_LT(r.dives[i].heading_rad * 180 / kPi, 80.0) << "dive " << i + 1;
  // ETA against distance / speed made good. The first dive steers the bearing without a
  // current estimate and is set south; from the second on, the glider knows the current, and
  // its time underwater is the distance left over the speed made good of the navigation
  // triangle, computed here from the true current (0.3 m/s south) and the glider's speed.
  ASSERT_GE(r.dives.size(), 2u);
  const auto& d2 = r.dives[1];
  const double U = d2.water_speed_est_m_s;
  ASSERT_GT(U, 0.3);
  const double tn = -d2.start_north_m, te = 4000.0 - d2.start_east_m;
  const double D = std::hypot(tn, te);
  const double c_a = -0.3 * tn / D, c_x = 0.3 * te / D;  // along the bearing, to starboard
  const double Vg = std::sqrt(U * U - c_x * c_x) + c_a;
  ASSERT_GT(Vg, 0.05);
  double underwater = 0;
  for (std::size_t i = 1; i < r.dives.size(); ++i)
    underwater += r.dives[i].t_end_s - r.dives[i].t_start_s;
  EXPECT_NEAR(underwater, (D - 500.0) / Vg, 0.25 * D / Vg);
  // The estimate of the current after the first dive is the true one to within 0.05 m/s.
  for (const auto& d : r.dives) {
    EXPECT_NEAR(d.dac_true_north_m_s, -0.3, 0.01);
    EXPECT_NEAR(d.dac_est_north_m_s, d.dac_true_north_m_s, 0.05) << "dive " << d.number;
    EXPECT_NEAR(d.dac_est_east_m_s, d.dac_true_east_m_s, 0.05) << "dive " << d.number;
  }
  // Energy carried across the segments: the mission's energy is the sum of the dives'; the
  // waypoint's, at its arrival, is that of the dives before the one it was reached on, plus a
  // part of that one (all of it, surfacing included, when reached by the fix).
  double e = 0, before = 0;
  for (const auto& d : r.dives) {
    if (d.t_end_s < w.t_s) before += d.energy_j;
    e += d.energy_j;
  }
  EXPECT_GT(w.energy_j, before);
  EXPECT_LE(w.energy_j, e * (1 + 1e-9));
  if (w.reached_by == "GPS fix") {
    EXPECT_NEAR(w.energy_j, e, 1e-6 * e);
  }
  EXPECT_NEAR(r.energy_used_j, e, 1e-6 * e);
  EXPECT_NEAR(r.battery_left_j, r.battery_usable_j - e, 1e-6 * e);
}

TEST(Mission, SouthWestWithACurrentFromTheSide) {
  // Two waypoints given in latitude/longitude, the first to the south-west, a 0.15 m/s current
  // flowing north-west (across the first leg).
  const Flown f = fly("{type: uniform, speed_m_s: 0.15, direction_deg: 315}",
                      "  surface_every_h: 1\n"
                      "  waypoints:\n"
                      "    - {name: SW, lat_deg: 37.48, lon_deg: 130.875, radius_m: 400}\n"
                      "    - {name: back, x_m: 0, y_m: 0, radius_m: 400}\n");
  const auto& r = f.r;
  ASSERT_TRUE(r.reached_all) << r.end_reason;
  const auto& p = f.run.mission.waypoints;
  EXPECT_LT(p[0].north_m, -2000);
  EXPECT_LT(p[0].east_m, -2000);
  // Each arrival has the next fix's word on it: a fix inside the radius, or (reached by dead
  // reckoning underwater) the segment's track re-reckoned with the fix's current, whose
  // closest approach is at the radius (the switch happens on the circle) within what dead
  // reckoning misses by, and agrees with the true track's closest approach.
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& wr = r.waypoints[i];
    ASSERT_TRUE(wr.reached);
    ASSERT_TRUE(wr.confirmed_by_fix.has_value()) << i;
    EXPECT_EQ(*wr.confirmed_by_fix, wr.confirm_error_m <= p[i].radius_m) << i;
    EXPECT_LT(wr.confirm_error_m, p[i].radius_m + 100.0) << i;
    EXPECT_NEAR(wr.confirm_error_m, wr.true_miss_m, 100.0) << i;
  }
  // The current comes from the glider's left on the first leg (bearing ~223 deg): it steers
  // left of the bearing, i.e. a heading below it, and the second leg right of its bearing.
  const double b0 = std::atan2(p[0].east_m, p[0].north_m) * 180 / kPi + 360;
  EXPECT_LT(heading_deg(r, 0), b0 - 5);
  EXPECT_GT(heading_deg(r, 1), b0 - 180 + 5);
}

TEST(Mission, DogLegSwitchesUnderwaterAndReAims) {
  // A dog-leg off the easy axis: north-east 2.8 km, then south-east 2.8 km, with a 0.15 m/s
  // current flowing west (from the glider's left on the first leg, its right on the second).
  // The first waypoint is reached by dead reckoning underwater and the glider re-aims there,
  // without surfacing (surface_at_waypoints: false); the next fix confirms the arrival.
  const Flown f = fly("{type: uniform, speed_m_s: 0.15, direction_deg: 270}",
                      "  surface_every_h: 1\n"
                      "  surface_at_waypoints: false\n"
                      "  waypoints:\n"
                      "    - {name: NE, x_m: 2000, y_m: 2000, radius_m: 300}\n"
                      "    - {name: SE, x_m: 4000, y_m: 0, radius_m: 300}\n");
  const auto& r = f.r;
  ASSERT_TRUE(r.reached_all) << r.end_reason;
  const auto& p = f.run.mission.waypoints;
  const auto& ne = r.waypoints[0];
  ASSERT_TRUE(ne.reached);
  EXPECT_EQ(ne.reached_by, "dead reckoning");
  // Underwater: the arrival falls strictly inside a dive, and that dive re-aimed once.
  const mission::DiveRecord* at = nullptr;
  for (const auto& d : r.dives)
    if (d.t_start_s < ne.t_s && ne.t_s < d.t_end_s) at = &d;
  ASSERT_NE(at, nullptr) << "NE reached at a surfacing, not underwater";
  ASSERT_EQ(at->reaim_heading_rad.size(), 1U);
  // Re-aimed at SE from NE (bearing 135 deg); the current from the left (east) on this leg
  // makes it crab east of the bearing, into the current: a heading below 135 deg.
  const double h = at->reaim_heading_rad[0] * 180 / kPi;
  EXPECT_GT(h, 95.0);
  EXPECT_LT(h, 135.0);
  // And it turned there, underwater: five minutes after the switch and until that dive's
  // surfacing, the track's heading is the re-aimed one (the heading controller holds it).
  int after = 0;
  for (const auto& q : r.track) {
    if (q.t_s < ne.t_s + 300 || q.t_s >= at->t_end_s) continue;
    ++after;
    EXPECT_NEAR(std::remainder(q.yaw_rad * 180 / kPi - h, 360.0), 0.0, 10.0) << q.t_s;
  }
  EXPECT_GT(after, 5);
  // The glider was where it thought: the true track passed the waypoint at about the radius
  // (the switch happens on the circle; dead reckoning errs by tens of metres), and the track
  // re-reckoned with the next fix's current agrees with the truth within 60 m.
  EXPECT_LT(ne.true_miss_m, p[0].radius_m + 100.0);
  ASSERT_TRUE(ne.confirmed_by_fix.has_value());
  EXPECT_EQ(*ne.confirmed_by_fix, ne.confirm_error_m <= p[0].radius_m);
  EXPECT_NEAR(ne.confirm_error_m, ne.true_miss_m, 60.0);
  // SE last: reached (by dead reckoning or by the fix), with a fix's word on it.
  const auto& se = r.waypoints[1];
  ASSERT_TRUE(se.reached);
  EXPECT_GT(se.t_s, ne.t_s);
  ASSERT_TRUE(se.confirmed_by_fix.has_value());
  EXPECT_LT(se.confirm_error_m, p[1].radius_m + 100.0);
  // Two legs of 2.83 km at the speed made good (~0.45 m/s) and the surfacings: under 6 h.
  EXPECT_LT(r.t_end_s, 6 * 3600.0);
}

TEST(Mission, DogLegSurfacesAtTheIntermediateWaypointByDefault) {
  // The same dog-leg with the default surface_at_waypoints: the glider re-aims at SE the tick
  // it reaches NE by dead reckoning, and surfaces for a fix at the end of that yo.
  const Flown f = fly("{type: uniform, speed_m_s: 0.15, direction_deg: 270}",
                      "  surface_every_h: 1\n"
                      "  waypoints:\n"
                      "    - {name: NE, x_m: 2000, y_m: 2000, radius_m: 300}\n"
                      "    - {name: SE, x_m: 4000, y_m: 0, radius_m: 300}\n");
  const auto& r = f.r;
  ASSERT_TRUE(r.reached_all) << r.end_reason;
  const auto& ne = r.waypoints[0];
  ASSERT_EQ(ne.reached_by, "dead reckoning");
  const mission::DiveRecord* at = nullptr;
  for (const auto& d : r.dives)
    if (d.t_start_s < ne.t_s && ne.t_s < d.t_end_s) at = &d;
  ASSERT_NE(at, nullptr);
  EXPECT_EQ(at->surfaced_for, "waypoint NE (dead reckoning inside its radius)");
  ASSERT_EQ(at->reaim_heading_rad.size(), 1U);
  // Within the yo of the arrival: one 10-200 m yo of east-sea-60kg takes about 12 minutes.
  EXPECT_LT(at->t_end_s - ne.t_s, 900.0);
  // That surfacing's fix confirms the arrival, and the next segment steers for SE.
  ASSERT_TRUE(ne.confirmed_by_fix.has_value());
  EXPECT_TRUE(*ne.confirmed_by_fix);
  EXPECT_TRUE(r.waypoints[1].reached);
}

TEST(Mission, CurrentStrongerThanTheGliderEndsWithAVerdict) {
  const Flown f = fly("{type: uniform, speed_m_s: 0.8, direction_deg: 270}",
                      "  surface_every_h: 1\n"
                      "  abort_no_progress_surfacings: 2\n"
                      "  waypoints: [{name: E3, x_m: 3000, y_m: 0}]\n");
  const auto& r = f.r;
  EXPECT_FALSE(r.reached_all);
  EXPECT_FALSE(r.waypoints[0].reached);
  EXPECT_NE(r.end_reason.find("no progress"), std::string::npos) << r.end_reason;
  EXPECT_TRUE(r.dives.back().current_too_strong);
  const std::string v = io::plan_verdict(f.run.mission, r);
  EXPECT_NE(v.find("NOT REACHED"), std::string::npos) << v;
  EXPECT_LT(r.t_end_s, 12 * 3600.0);
}

TEST(Mission, BatteryReserveAborts) {
  // 60 Wh usable (216 kJ: 1.27 % of the 400 cells' 4736 Wh) with a 50 % reserve: a few dives
  // at ~6 kJ per yo.
  const std::string yaml =
      "vehicle: {builtin: east-sea-60kg, battery: {usable_fraction: 0.01267}}\n"
      "ocean: {builtin: east-sea-summer}\n"
      "mission:\n"
      "  yoyo: {cycles: 1}\n"
      "  battery_reserve_fraction: 0.5\n"
      "  waypoints: [{x_m: 50000, y_m: 0}]\n";
  const io::SimRun run = io::read_sim_run(io::load_run_text(yaml, "<test>"));
  const mission::MissionResult r = mission::run_mission(run.model, run.mission);
  EXPECT_FALSE(r.reached_all);
  EXPECT_NE(r.end_reason.find("battery reserve"), std::string::npos) << r.end_reason;
  EXPECT_LE(r.battery_left_j, r.reserve_j + 1.0);
  EXPECT_GT(r.battery_left_j, 0.4 * r.battery_usable_j);
}

TEST(Mission, DepthLimitAborts) {
  const std::string yaml =
      "vehicle: {builtin: east-sea-60kg}\nocean: {builtin: east-sea-summer}\n"
      "mission: {yoyo: {cycles: 1}, abort_depth_m: 150, waypoints: [{x_m: 5000, y_m: 0}]}\n";
  const io::SimRun run = io::read_sim_run(io::load_run_text(yaml, "<test>"));
  const mission::MissionResult r = mission::run_mission(run.model, run.mission);
  EXPECT_NE(r.end_reason.find("depth limit"), std::string::npos) << r.end_reason;
  EXPECT_LT(r.t_end_s, 1200);
}

TEST(MissionConfig, BadWaypointsNameTheKey) {
  const auto read = [](const std::string& m) {
    return io::read_sim_run(io::load_run_text("mission: " + m + "\n", "<t>"));
  };
  try {
    read("{yoyo: {cycles: 1}, waypoints: [{lat_deg: 37, x_m: 10}]}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mission.waypoints[0]"), std::string::npos) << e.what();
  }
  try {
    read("{yoyo: {cycles: 1}, start_utc: yesterday, waypoints: [{x_m: 1, y_m: 1}]}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("start_utc"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read("{yoyo: {cycles: 1}, waypoints: [{x_m: 1, y_m: 1, radius_m: -5}]}"),
               InputError);
}

// A waypoint by north_m/east_m is the same point as by x_m (east)/y_m (north); one form per
// waypoint (swapping north and east in the reader fails the first check).
TEST(Mission, WaypointFormsNorthEastAndXYAgree) {
  const auto waypoint = [](const std::string& wp) {
    const std::string yaml = "mission:\n  builtin: default\n  waypoints: [" + wp + "]\n";
    return io::read_sim_run(io::load_run_text(yaml, "<test>")).mission.waypoints.at(0);
  };
  const mission::Waypoint ne = waypoint("{north_m: 1000, east_m: 3000}");
  EXPECT_DOUBLE_EQ(ne.north_m, 1000.0);
  EXPECT_DOUBLE_EQ(ne.east_m, 3000.0);
  const mission::Waypoint xy = waypoint("{x_m: 3000, y_m: 1000}");
  EXPECT_DOUBLE_EQ(xy.north_m, ne.north_m);
  EXPECT_DOUBLE_EQ(xy.east_m, ne.east_m);
  EXPECT_THROW(waypoint("{north_m: 1000, x_m: 3000}"), InputError);
  EXPECT_THROW(waypoint("{north_m: 1000, east_m: 0, lat_deg: 37.6, lon_deg: 131}"), InputError);
}

}  // namespace
}  // namespace glidekit
