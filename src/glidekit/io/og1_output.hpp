// An OceanGliders format 1.0 (OG1.0) trajectory NetCDF of a simulated run
// (`glidekit simulate --og1 FILE.nc`, docs/user-guide.md "OG1.0 output") or of a planned
// mission (`glidekit plan --og1 FILE.nc`, docs/missions.md: its track with the surfacings, a GPS
// fix at each, and each underwater segment's depth-averaged current as IOOS Glider DAC v2's
// u, v, time_uv, lat_uv, lon_uv, in OG1's capitals: U, V, TIME_UV, LATITUDE_UV, LONGITUDE_UV).
//
// The layout of the OG1.0 user manual (OceanGlidersCommunity/OG-format-user-manual,
// OG_Format.adoc and its minimal.cdl): NetCDF-4, CF-1.8 trajectory, one dimension
// N_MEASUREMENTS (one per recorded row of the time series), capital variable names:
//   TIME, LATITUDE, LONGITUDE (along-track position), DEPTH, PRES, TEMP, PSAL,
//   TIME_GPS, LATITUDE_GPS, LONGITUDE_GPS (the launch fix, and the surfacing at the end when
//   the run surfaced; fill values elsewhere), PITCH, ROLL, HEADING (the OG1 vocabulary's
//   attitude terms, degrees), PHASE (the OG1 phase vocabulary: 1 ascent, 2 descent,
//   3 surfacing), the scalars TRAJECTORY, PLATFORM_TYPE, PLATFORM_MODEL, WMO_IDENTIFIER,
//   PLATFORM_SERIAL_NUMBER, DEPLOYMENT_TIME, DEPLOYMENT_LATITUDE, DEPLOYMENT_LONGITUDE, and the
//   manual's mandatory global attributes. TIME counts seconds since 1970 from the run's UTC
//   start (mission.start_utc, or a gridded current's start; without one the run starts at
//   2000-01-01T00:00:00Z, as trajectory.nc's time_s does, and the comment says so). The file
//   is written under a temporary name and renamed when complete.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "glidekit/sim/data.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::io {

/// One trajectory to write: the rows of N_MEASUREMENTS, times from the run's start.
struct Og1Series {
  std::vector<double> time_s, latitude_deg, longitude_deg, depth_m;
  std::vector<double> pitch_deg, roll_deg, heading_deg;  // heading clockwise from north
  std::vector<double> temperature_c, salinity_psu;
  std::vector<int> phase;             // actuators::Phase codes: 0 dive, 1 climb, 2 surface
  std::vector<std::size_t> gps_rows;  // rows holding a GPS fix (TIME_GPS, LATITUDE_GPS, ...)
  /// A depth-averaged current, on the row of the surfacing whose fix gave it.
  struct Dac {
    std::size_t row = 0;
    double time_s = 0, latitude_deg = 0, longitude_deg = 0;  // where and when it applies
    double east_m_s = 0, north_m_s = 0;
  };
  std::vector<Dac> dacs;  // none: no U, V, TIME_UV, LATITUDE_UV, LONGITUDE_UV variables
  std::string source;     // the global attribute `source`
};

/// A recorded run's time series as a trajectory (GPS fixes at the launch and at a final
/// surfacing). InputError when the run recorded no time series.
Og1Series og1_series_from_run(const sim::Data& d);

/// Throws RunError on a write failure, InputError when the run recorded no time series.
void write_og1_netcdf(const std::filesystem::path& path, const sim::Model& m, const sim::Data& d);
/// The same for any trajectory (the series' columns of equal length).
void write_og1_netcdf(const std::filesystem::path& path, const sim::Model& m, const Og1Series& s);

}  // namespace glidekit::io
