// Reader of glider flight records for `glidekit calibrate` (docs/calibration.md).
//
// CSV: '#' lines are comments; the first other line is the header; one row per sample. The
// column names carry their units (other columns are ignored):
//   time            time_s                                  (strictly increasing)
//   vertical        pressure_bar | pressure_dbar | pressure_pa | depth_m (the first present;
//                   depth becomes pressure with the record's mean density, p = rho g z)
//   pitch           pitch_rad | pitch_deg                   (positive nose up)
//   buoyancy drive  buoyancy_drive_cm3 | buoyancy_drive_m3  (positive = more buoyant)
//   density         in_situ_density_kg_m3 | density_kg_m3, else temperature_c (ITS-90) and
//                   salinity_psu (PSS-78), in-situ density by TEOS-10 (SA = SR from SP)
//   speed           optional: any speed_through_water[_NAME]_m_s (e.g. the Slocum data set's
//                   speed_through_water_adcp_m_s); NaN or empty where not measured
// A column that names one of these quantities with another unit (pressure_psi, pitch_grad)
// is an error, as are a missing column, a non-number, a NaN or empty value in a required
// column (a gap), time not increasing, and a row with the wrong number of fields: each
// InputError names the file, the line and the column.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "glidekit/calibration/calibration.hpp"

namespace glidekit::io {

calibration::FlightRecord parse_flight_record_csv(std::string_view text, const std::string& source);
/// Glider trajectory NetCDF (IOOS Glider DAC / OG1 style), 1-D variables along time found by
/// CF standard_name and converted by their units: time (seconds since ...),
/// sea_water_pressure (dbar, bar, Pa) or depth (m), platform_pitch_angle (degrees, radians),
/// sea_water_density (in situ) or sea_water_temperature and sea_water_practical_salinity
/// (TEOS-10). The buoyancy drive has no standard name: a variable buoyancy_drive_cm3,
/// buoyancy_drive_m3, m_ballast_pumped or m_de_oil_vol (Slocum's, cc). Optional speed:
/// speed_through_water_m_s or speed_through_water_adcp_m_s. Samples lacking a required value
/// (fill or NaN: trajectory files interleave sensors) are skipped; `line` holds the sample
/// index. Errors name the file and the variable.
calibration::FlightRecord read_flight_record_nc(const std::filesystem::path& path);
/// By extension: .nc is NetCDF, anything else CSV.
calibration::FlightRecord read_flight_record(const std::filesystem::path& path);

}  // namespace glidekit::io
