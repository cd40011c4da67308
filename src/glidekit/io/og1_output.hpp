// An OceanGliders format 1.0 (OG1.0) trajectory NetCDF of a simulated run
// (`glidekit simulate --og1 FILE.nc`, docs/user-guide.md "OG1.0 output").
//
// The layout of the OG1.0 user manual (OceanGlidersCommunity/OG-format-user-manual,
// OG_Format.adoc and its minimal.cdl): NetCDF-4, CF-1.8 trajectory, one dimension
// N_MEASUREMENTS (one per recorded row of the time series), capital variable names:
//   TIME, LATITUDE, LONGITUDE (along-track position), DEPTH, PRES, TEMP, PSAL,
//   TIME_GPS, LATITUDE_GPS, LONGITUDE_GPS (the launch fix, and the surfacing at the end when
//   the run surfaced; fill values elsewhere), GLIDER_PITCH, GLIDER_ROLL, GLIDER_HEADING
//   (engineering variables, degrees), PHASE (the OG1 phase vocabulary: 1 ascent, 2 descent,
//   3 surfacing), the scalars TRAJECTORY, PLATFORM_TYPE, PLATFORM_MODEL, WMO_IDENTIFIER,
//   PLATFORM_SERIAL_NUMBER, DEPLOYMENT_TIME, DEPLOYMENT_LATITUDE, DEPLOYMENT_LONGITUDE, and the
//   manual's mandatory global attributes. TIME counts seconds since 1970 from the run's UTC
//   start (mission.start_utc, or a gridded current's start; without one the run starts at
//   2000-01-01T00:00:00Z, as trajectory.nc's time_s does, and the comment says so). The file
//   is written under a temporary name and renamed when complete.
#pragma once

#include <filesystem>

#include "glidekit/sim/data.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::io {

/// Throws RunError on a write failure, InputError when the run recorded no time series.
void write_og1_netcdf(const std::filesystem::path& path, const sim::Model& m, const sim::Data& d);

}  // namespace glidekit::io
