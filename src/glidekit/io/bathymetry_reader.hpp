// Reading bathymetry: the `ocean.bathymetry` config section and GEBCO-format NetCDF grids.
//
// Config (docs/bathymetry.md):
//   bathymetry:
//     file: gebco.nc        # relative to the YAML that names it
//     variable: elevation   # optional; default: found as below
//     outside: error        # error | clamp (default error)
//
// NetCDF (GEBCO's layout, CF conventions): a 2-D variable on (lat, lon) in either order:
//   the variable named `variable`, else the one whose standard_name is
//   height_above_mean_sea_level (or height_above_reference_ellipsoid, altitude), else one
//   named elevation, z or Band1: elevation in metres, negative below sea level; or one whose
//   standard_name is sea_floor_depth_below_sea_level (or named depth): depth, positive down.
//   Units m (metre, meters, ...); anything else is an error naming the file and the variable.
//   Dimensions classified as latitude / longitude by their coordinate variable's standard_name,
//   then units (degrees_north / degrees_east), then name (lat, latitude, y / lon, longitude, x).
//   Coordinates must be in degrees. Values CF-unpacked (scale_factor, add_offset); missing
//   values (_FillValue) are an error: a bathymetry must cover its grid.
// Errors are InputError naming the file and the variable.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "glidekit/core/config.hpp"
#include "glidekit/ocean/bathymetry.hpp"
#include "glidekit/ocean/origin.hpp"

namespace glidekit::io {

/// A GEBCO-format NetCDF file => the grid (elevations; depths converted to elevations).
/// `variable` empty = find it as the file comment says.
ocean::BathymetryGrid read_bathymetry_netcdf(const std::filesystem::path& path,
                                             const std::string& variable = {});

/// The `ocean.bathymetry` section => the bathymetry (reads the file it names).
std::shared_ptr<const ocean::Bathymetry> read_bathymetry(cfg::Reader& r,
                                                         const ocean::LocalOrigin& origin);

}  // namespace glidekit::io
