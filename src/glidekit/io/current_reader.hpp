// Reading current fields: the `ocean.current` config section, CSV profiles, CF NetCDF grids.
//
// Config (keys carry their units; docs/ocean-currents.md):
//   type: none | uniform | profile | gridded                       (required)
//   uniform:  speed_m_s | speed_kn, direction_deg (toward, degrees true)   or
//             east_m_s, north_m_s;   optional up_m_s (default 0)
//   profile:  file: PATH.csv (columns depth_m, east_m_s, north_m_s, optional up_m_s)   or
//             inline lists depth_m, east_m_s, north_m_s (optional up_m_s)
//   gridded:  file: PATH.nc; optional east_variable, north_variable, up_variable ("none" to
//             ignore a vertical velocity in the file); start_time (ISO-8601 UTC, the file time
//             of the run's t = 0; default: mission.start_utc when the run gives it (then
//             start_time is an error: one owner), else the first time in the file);
//             outside: hold | zero | error (default error)
//
// NetCDF (CF conventions 1.x, as CMEMS and HYCOM distribute currents):
//   Velocity variables: the names given, else the variable whose standard_name is
//     eastward_sea_water_velocity (also surface_... and ..._assuming_no_tide), else the first
//     of uo, water_u, u; likewise northward_.../vo, water_v, v; vertical velocity from
//     standard_name upward_sea_water_velocity or the name wo (optional). North (and up) must
//     have the dimensions of east.
//   Dimensions: each is classified as time, depth, latitude or longitude by its coordinate
//     variable's standard_name, then its `axis` attribute (T/Z/Y/X), then its units
//     ("... since ...", degrees_north, degrees_east), then its name (time, t, time_counter;
//     depth, deptht, lev, z; lat, latitude; lon, longitude). Any order is accepted; latitude
//     and longitude are required, time and depth optional; other dimensions only with length 1.
//   Coordinates: 1-D; depth positive down (negated when `positive = "up"`), in metres;
//     time units "seconds|minutes|hours|days since YYYY-MM-DD[ hh:mm[:ss[.f]]][Z|UTC|+hh:mm]"
//     on the standard / gregorian / proleptic_gregorian calendar (treated as proleptic
//     Gregorian; other calendars are errors).
//   Values: packed data unpacked as raw * scale_factor + add_offset; raw values equal to
//     _FillValue or any missing_value (or the netCDF default fill of the type when there is no
//     _FillValue), outside valid_min/valid_max/valid_range, or NaN are missing (land): the
//     field's `outside` policy applies there. Units m s-1 (any spelling) or cm s-1.
// Errors are InputError naming the file, the variable and what is wrong.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glidekit/core/config.hpp"
#include "glidekit/io/utc_time.hpp"  // parse_utc_time, format_utc_time (the start_time key)
#include "glidekit/ocean/current.hpp"
#include "glidekit/ocean/current_fields.hpp"
#include "glidekit/ocean/origin.hpp"

namespace glidekit::io {

/// The run's start in UTC when the run states it (`mission.start_utc`, the one owner of the
/// run's calendar start): seconds since 1970, and where it was given ("run.yaml:4:3:
/// mission.start_utc"), for messages.
struct RunStart {
  double unix_s = 0;
  std::string where;
};

/// The `ocean.current` section (r is that section's reader) => a current field. With a run
/// start, a gridded current's run time 0 is that start, and its own start_time is refused.
std::shared_ptr<const ocean::CurrentField> read_current(
    cfg::Reader& r, const ocean::LocalOrigin& origin,
    const std::optional<RunStart>& run_start = std::nullopt);
/// The `ocean` section: its optional `current` subsection, NoCurrent when absent.
std::shared_ptr<const ocean::CurrentField> read_ocean_current(
    cfg::Reader& ocean, const ocean::LocalOrigin& origin,
    const std::optional<RunStart>& run_start = std::nullopt);

/// A current profile as read from CSV (before DepthProfileCurrent validates it).
struct CurrentProfileTable {
  std::vector<double> depth_m, east_m_s, north_m_s, up_m_s;  // up_m_s empty when absent
};
/// CSV with a header naming depth_m, east_m_s, north_m_s (optional up_m_s), in any order;
/// '#' lines and blank lines are skipped; other columns are ignored.
CurrentProfileTable read_current_profile_csv(const std::filesystem::path& path);
CurrentProfileTable parse_current_profile_csv(std::string_view text, const std::string& source);

/// Which variables to read; empty = auto-detect, up_variable "none" = ignore vertical velocity.
struct NetcdfCurrentNames {
  std::string east_variable, north_variable, up_variable;
};
/// A gridded current as read from NetCDF. grid.time_s holds the file's times in seconds since
/// time_reference_unix_s (the "since" epoch of the time units); the caller shifts them to the
/// run's t = 0.
struct CurrentGridFile {
  ocean::CurrentGrid grid;
  double time_reference_unix_s = 0.0;
  std::string east_variable, north_variable, up_variable;  // the variables read (up: may be "")
};
CurrentGridFile read_current_netcdf(const std::filesystem::path& path,
                                    const NetcdfCurrentNames& names = {});

}  // namespace glidekit::io
