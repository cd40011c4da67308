#include "glidekit/io/mission_config.hpp"

#include <fmt/format.h>

#include "glidekit/core/config_ranges.hpp"
#include "glidekit/io/utc_time.hpp"

namespace glidekit::io {

mission::MissionParams read_mission_params(cfg::Reader& r, const ocean::LocalFrame& frame,
                                           std::optional<double> start_unix_s) {
  mission::MissionParams p;
  p.start_unix_s = start_unix_s;  // mission.start_utc, read once by io::read_sim_run
  if (r.has("waypoints")) {
    int i = 0;
    for (cfg::Reader w : r.list("waypoints")) {
      ++i;
      mission::Waypoint wp;
      wp.name = w.string_or("name", fmt::format("WP{}", i));
      // Three ways to place a waypoint, exactly one per waypoint: lat_deg/lon_deg, north_m/
      // east_m (the local NED frame every output uses: x north, y east), or x_m/y_m (a map's
      // x east, y north; kept for existing files).
      const bool geo = w.has("lat_deg") || w.has("lon_deg");
      const bool ne = w.has("north_m") || w.has("east_m");
      const bool xy = w.has("x_m") || w.has("y_m");
      if (int(geo) + int(ne) + int(xy) != 1)
        w.fail_here(
            "give one of: lat_deg and lon_deg; north_m and east_m (of the ocean's origin); or "
            "x_m (east) and y_m (north)");
      // Within a glider's reach of the origin: 20 000 km is half the Earth round.
      const cfg::Num reach = cfg::range(-2.0e7, 2.0e7);
      if (geo) {
        const double lat = w.number("lat_deg", cfg::range(-90, 90));
        const double lon = w.number("lon_deg", cfg::range(-360, 360));
        const Vector3 ned = frame.to_ned({lat, lon, 0.0});
        wp.north_m = ned.x();
        wp.east_m = ned.y();
      } else if (ne) {
        wp.north_m = w.number("north_m", reach);
        wp.east_m = w.number("east_m", reach);
      } else {
        wp.east_m = w.number("x_m", reach);
        wp.north_m = w.number("y_m", reach);
      }
      wp.radius_m = w.number_or("radius_m", 500.0, cfg::range_open_low(0, 1.0e5));
      p.waypoints.push_back(wp);
    }
    if (p.waypoints.empty()) r.fail("waypoints", "the list is empty");
  }
  p.surface_every_yos = r.integer_or("surface_every_yos", 0, 0, 100000);
  p.surface_every_s = r.number_or("surface_every_h", 3.0, cfg::range(0, 24 * 365)) * 3600.0;
  p.surface_at_waypoints = r.boolean_or("surface_at_waypoints", true);
  p.gps_fix_s = r.number_or("gps_fix_s", 60.0, cfg::range(0, 3600));
  p.iridium_call_s = r.number_or("iridium_call_s", 600.0, cfg::range(0, 86400));
  p.iridium_power_w = r.number_or("iridium_power_w", 5.5498, cfg::range(0, 100));
  p.surfacing_energy_j = r.number_or("surfacing_energy_j", 389.37, cfg::range(0, 1.0e6));
  p.battery_reserve_fraction = r.number_or("battery_reserve_fraction", 0.1, cfg::range(0, 0.99));
  p.max_mission_s =
      r.number_or("max_mission_days", 30.0, cfg::range_open_low(0, cfg::kMaxDurationS / 86400)) *
      86400.0;
  p.abort_depth_m =
      r.optional_number("abort_depth_m", cfg::range_open_low(0, cfg::kMaxOceanDepthM));
  p.abort_no_progress_surfacings = r.integer_or("abort_no_progress_surfacings", 3, 0, 100000);
  p.track_interval_s = r.number_or("track_interval_s", 30.0, cfg::range_open_low(0, 86400));
  return p;
}

}  // namespace glidekit::io
