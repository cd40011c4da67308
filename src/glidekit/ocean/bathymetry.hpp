// Bathymetry: the water depth under a horizontal position, from a latitude/longitude grid of
// elevations (GEBCO's layout: elevation in metres above mean sea level, negative below it).
//
// A vehicle position (local NED, metres from the launch point) is turned into latitude and
// longitude with GeographicLib::LocalCartesian about the launch point (ocean/local_frame.hpp),
// the elevation interpolated bilinearly in (latitude, longitude) within the grid cell (the
// tensor product of two 1-D linear interpolations, Press et al., Numerical Recipes 3rd ed.,
// sec. 3.6: exact for a bottom that is bilinear in latitude and longitude), and the water
// depth is its negative: depth_m = -elevation_m. On land (elevation >= 0) the depth is <= 0,
// so any glider there is aground.
//   Axes may be increasing or decreasing; longitudes in either the [-180, 180) or [0, 360)
//   convention are matched by adding multiples of 360 degrees. Outside the grid, the policy:
//     clamp: the position is clamped to the grid's edge (the edge's depth extends outward);
//     error: covers() is false (the simulator ends the run with outside_reason()).
// Immutable; at() allocates nothing.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "glidekit/core/types.hpp"
#include "glidekit/ocean/local_frame.hpp"
#include "glidekit/ocean/origin.hpp"

namespace glidekit::ocean {

/// A bathymetry grid as read from a file (io/bathymetry_reader.hpp).
struct BathymetryGrid {
  std::vector<double> latitude_deg;        // WGS84 degrees north, strictly monotonic, >= 2 values
  std::vector<double> longitude_deg;       // WGS84 degrees east, strictly monotonic, >= 2 values
  std::vector<double> elevation_m;         // [ilat][ilon], metres above sea level (negative: water)
  std::string source = "bathymetry grid";  // names the data in messages (the file)
};

/// What the bathymetry does outside its grid.
enum class BathymetryOutside { Clamp, Error };
std::string_view to_string(BathymetryOutside p) noexcept;

class Bathymetry {
 public:
  /// Validates the grid (sizes, finite strictly monotonic axes of 2 or more values, finite
  /// elevations) and stores it with increasing axes. Throws InputError naming grid.source.
  Bathymetry(BathymetryGrid grid, const LocalOrigin& origin, BathymetryOutside outside);

  struct Sample {
    double depth_m = 0;  // water depth, metres below sea level (negative over land)
    bool inside = true;  // within the grid's latitude and longitude
  };
  /// The water depth at a geodetic point (depth, and whether the point is inside the grid).
  Sample at_geodetic(double latitude_deg, double longitude_deg) const noexcept;
  /// The water depth under a local NED position (its down coordinate is ignored).
  Sample at(const Vector3& position_ned_m) const noexcept;
  /// False when the position is outside the grid and the policy is error.
  bool covers(const Vector3& position_ned_m) const noexcept;
  /// Why covers() is false: the point and the grid's extent; empty where it is true.
  std::string outside_reason(const Vector3& position_ned_m) const;

  /// The deepest water depth anywhere in the grid, m (the water column a run must sample).
  double deepest_m() const noexcept { return deepest_m_; }
  const BathymetryGrid& grid() const noexcept { return grid_; }
  BathymetryOutside outside() const noexcept { return outside_; }
  const LocalFrame& frame() const noexcept { return frame_; }

 private:
  BathymetryGrid grid_;  // axes increasing
  LocalFrame frame_;
  BathymetryOutside outside_;
  double lon_centre_deg_ = 0;
  double deepest_m_ = 0;
};

}  // namespace glidekit::ocean
