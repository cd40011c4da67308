// Missions as gliders fly them: a sequence of segments over the 6-DOF run (sim/simulator.hpp).
//
//   underwater   sim::init / sim::tick / sim::finish fly the yo-yo from rest at the shallow
//                inflection depth, on the heading the navigator chose at the last surfacing.
//                When the dead-reckoned position comes within the active waypoint's radius
//                (checked every tick) the waypoint is reached by dead reckoning and the glider
//                re-aims underwater at the next one (a Slocum's waypoint switching); the next
//                fix confirms it or not. A surfacing rule fires at the end of a yo (dive +
//                climb): a waypoint reached by dead reckoning in the yo (every waypoint with
//                `surface_at_waypoints`, else the last one) or the last about to be passed on
//                the next yo, every `surface_every_yos` yos, every `surface_every_s`. The yo-yo's
//                climb ends at the shallow inflection (mission.yoyo.climb_depth_m): the last metres
//                to the surface are not flown.
//   at the surface  a GPS fix (the true position), the depth-averaged current estimated from it
//                (navigation.hpp), a satellite call; the glider drifts with the surface current
//                for gps_fix_s + iridium_call_s (kinematic: x += v_c(x, 0, t) dt, midpoint
//                rule; a glider at the surface moves with the water), and the surfacing's
//                energy is drawn from the battery.
//   aborts       battery below its reserve, mission time limit, depth limit, no progress
//                towards the waypoint over several surfacings; each with its reason.
//
// The navigator knows only what a glider knows: its depth rate, pitch phase and compass
// heading underwater, its flight model's glide angle, and GPS fixes at the surface; never the
// true current. The run is a pure function of (sim::Model, MissionParams).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/core/types.hpp"
#include "glidekit/sim/data.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::mission {

struct Waypoint {
  std::string name;
  double north_m = 0, east_m = 0;  // local NED frame of the ocean's origin
  double radius_m = 500;           // arrival radius
};

/// The `mission:` keys beyond the yo-yo (io/mission_config.hpp reads them; defaults and
/// their sources in docs/missions.md).
struct MissionParams {
  std::optional<double> start_unix_s;  // start_utc
  std::vector<Waypoint> waypoints;
  long surface_every_yos = 0;             // 0: not by count
  double surface_every_s = 0;             // 0: not by time
  bool surface_at_waypoints = true;       // surface at the end of the yo a waypoint is reached in
  double gps_fix_s = 60;                  // time to a GPS fix at the surface
  double iridium_call_s = 600;            // satellite call
  double iridium_power_w = 5.5498;        // during the call (glider-facts: Slocum budget)
  double surfacing_energy_j = 389.37;     // per surfacing (glider-facts: Slocum budget)
  double battery_reserve_fraction = 0.1;  // of the usable energy: abort below it
  double max_mission_s = 30 * 86400.0;    // mission time limit
  std::optional<double> abort_depth_m;    // depth limit
  long abort_no_progress_surfacings = 3;  // 0: never
  double track_interval_s = 30;           // track sampling for the outputs
};

/// One underwater segment and the surfacing that ends it (a "dive" in the Seaglider sense:
/// surfacing to surfacing; it holds `yos` dive-climb cycles).
struct DiveRecord {
  int number = 0;
  int waypoint = -1;  // index of the waypoint steered to
  long yos = 0;
  double t_start_s = 0, t_end_s = 0;  // underwater: leaving the surface, surfacing
  double start_north_m = 0, start_east_m = 0, end_north_m = 0, end_east_m = 0;  // true (GPS)
  double dr_north_m = 0, dr_east_m = 0;  // dead-reckoned position at surfacing (with c_est)
  double heading_rad = 0;                // steered
  bool current_too_strong = false;       // |c_est| >= the glider's speed: heading into it
  double dac_est_north_m_s = 0, dac_est_east_m_s = 0;    // estimated at this surfacing
  double dac_true_north_m_s = 0, dac_true_east_m_s = 0;  // true mean over the segment
  double max_depth_m = 0;
  double energy_j = 0;                         // underwater and this surfacing
  double surface_s = 0;                        // time at the surface after it
  double drift_north_m = 0, drift_east_m = 0;  // at the surface
  double water_speed_est_m_s = 0;              // dead-reckoned speed through water
  std::string surfaced_for;                    // the rule that fired
  std::vector<double> reaim_heading_rad;       // headings steered after underwater switches
};

struct WaypointResult {
  bool reached = false;
  std::string reached_by;  // "dead reckoning" (underwater, inside the radius) or "GPS fix"
  double t_s = 0;          // arrival: the tick the dead reckoning entered the radius, or the fix
  // The next fix's word on it: the segment's track re-reckoned with the current that fix
  // gives, its closest approach inside the radius: confirmed (for an arrival by fix, the fix
  // itself); unset when no fix followed.
  std::optional<bool> confirmed_by_fix;
  double confirm_error_m = 0;  // that closest approach's distance from the waypoint
  double true_miss_m = 0;      // the true track's closest approach on that segment (the truth)
  double distance_m = 0;       // from the previous waypoint (or the start), straight line
  double energy_j = 0;         // used since the mission's start
  double battery_left_j = 0;
  double heading_sum_rad_sin = 0, heading_sum_rad_cos = 0;  // for the mean heading
  double dac_est_north_sum = 0, dac_est_east_sum = 0, dac_true_north_sum = 0, dac_true_east_sum = 0;
  double time_on_leg_s = 0;  // underwater time steering to it
  int dives = 0;
};

struct TrackPoint {
  double t_s, north_m, east_m, depth_m;
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  int phase = 2;         // actuators::Phase: 0 dive, 1 climb, 2 surface
  bool gps_fix = false;  // a GPS fix here (launch, each surfacing and before each dive)
};

struct MissionResult {
  std::vector<DiveRecord> dives;
  std::vector<WaypointResult> waypoints;
  std::vector<TrackPoint> track;  // true positions, every track_interval_s and at each event
  bool reached_all = false;
  bool failed = false;  // the flight left its envelope (a sim failure)
  std::string end_reason;
  // When a segment's flight ended the mission (a failure, the battery): how. end_reason then
  // holds only its code's name; the caller puts study::end_text's words there.
  sim::EndCondition flight_end;
  double t_end_s = 0;
  double energy_used_j = 0;   // over the mission
  double battery_left_j = 0;  // usable energy left
  double battery_usable_j = 0;
  double reserve_j = 0;
  double water_speed_model_m_s = 0;  // the flight model's estimate the first leg steers with
};

/// Progress: (mission time s, dives so far, waypoint index steered to).
using Progress = std::function<void(double, int, int)>;

/// Fly the mission. `base` is a finalize()d model; its yo-yo, vehicle and ocean are used, its
/// heading, start, duration and cycles are set per segment.
MissionResult run_mission(const sim::Model& base, const MissionParams& p,
                          const Progress& progress = {});

}  // namespace glidekit::mission
