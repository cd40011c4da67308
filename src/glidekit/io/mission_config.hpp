// The `mission:` keys of a mission flown by `glidekit plan` (mission/mission.hpp), beside the
// yo-yo's (control/yoyo.hpp), which every run reads:
//
//   start_utc                  ISO-8601 UTC of the mission clock's t = 0 (none: times relative)
//   waypoints                  [{name, lat_deg + lon_deg | x_m + y_m, radius_m}], in order;
//                              x_m east and y_m north of the ocean's origin (its latitude_deg,
//                              longitude_deg), lat/lon through ocean::LocalFrame (GeographicLib)
//   surface_every_yos          surface after this many yos (0: not by count)
//   surface_every_h            surface after this long underwater (0: not by time)
//   gps_fix_s, iridium_call_s, iridium_power_w, surfacing_energy_j   the surface interval
//   battery_reserve_fraction   abort when the usable energy left falls below this fraction
//   max_mission_days           mission time limit
//   abort_depth_m              depth limit (none: the flight envelope only)
//   abort_no_progress_surfacings   abort after this many surfacings without getting closer
//   track_interval_s           track sampling of the outputs
// Defaults and their sources: docs/missions.md.
#pragma once

#include <optional>

#include "glidekit/core/config.hpp"
#include "glidekit/mission/mission.hpp"
#include "glidekit/ocean/local_frame.hpp"

namespace glidekit::io {

/// Reads the mission keys above from `mission` (the whole `mission:` section). `start_utc` has
/// one reader, io::read_sim_run (the run's calendar start, which a gridded current follows
/// too): it passes the time in as start_unix_s.
mission::MissionParams read_mission_params(cfg::Reader& mission, const ocean::LocalFrame& frame,
                                           std::optional<double> start_unix_s);

}  // namespace glidekit::io
