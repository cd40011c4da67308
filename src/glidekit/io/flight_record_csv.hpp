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
/// By extension: .csv (and anything else that is not NetCDF). NetCDF (.nc) is not read yet
/// (an InputError says so).
calibration::FlightRecord read_flight_record(const std::filesystem::path& path);

}  // namespace glidekit::io
