#include "glidekit/ocean/bathymetry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "glidekit/core/error.hpp"

namespace glidekit::ocean {

std::string_view to_string(BathymetryOutside p) noexcept {
  return p == BathymetryOutside::Clamp ? "clamp" : "error";
}

namespace {

// Checks an axis (finite, strictly monotonic, >= 2 values); returns true when decreasing.
bool check_axis(const std::vector<double>& a, const std::string& source, const char* name) {
  if (a.size() < 2)
    throw InputError(fmt::format("{}: variable '{}': expected at least 2 values, got {}", source,
                                 name, a.size()));
  for (double v : a)
    if (!std::isfinite(v))
      throw InputError(
          fmt::format("{}: variable '{}': a value is missing or not finite", source, name));
  const bool decreasing = a[1] < a[0];
  for (std::size_t i = 1; i < a.size(); ++i)
    if (decreasing ? !(a[i] < a[i - 1]) : !(a[i] > a[i - 1]))
      throw InputError(fmt::format(
          "{}: variable '{}': expected strictly increasing or decreasing values, got {} then {}",
          source, name, a[i - 1], a[i]));
  return decreasing;
}

struct GridBracket {
  std::size_t i = 0;  // lower index
  double w = 0;       // weight of i + 1
  bool inside = true;
};

// The cell of x in the increasing axis a, clamped to its ends.
GridBracket bracket_of(const std::vector<double>& a, double x) noexcept {
  GridBracket b;
  const std::size_t n = a.size();
  if (!(x >= a.front())) {
    b.inside = x == a.front();
    return b;  // i = 0, w = 0: the first value
  }
  if (x >= a.back()) {
    b.inside = x == a.back();
    b.i = n - 2;
    b.w = 1.0;
    return b;
  }
  const auto it = std::upper_bound(a.begin(), a.end(), x);
  b.i = static_cast<std::size_t>(it - a.begin()) - 1;
  b.w = (x - a[b.i]) / (a[b.i + 1] - a[b.i]);
  return b;
}

}  // namespace

Bathymetry::Bathymetry(BathymetryGrid grid, const LocalOrigin& origin, BathymetryOutside outside)
    : grid_(std::move(grid)), frame_(origin), outside_(outside) {
  const std::string& src = grid_.source;
  const bool lat_dec = check_axis(grid_.latitude_deg, src, "lat");
  const bool lon_dec = check_axis(grid_.longitude_deg, src, "lon");
  const std::size_t ny = grid_.latitude_deg.size(), nx = grid_.longitude_deg.size();
  if (grid_.elevation_m.size() != ny * nx)
    throw InputError(fmt::format("{}: variable 'elevation': expected {} x {} = {} values, got {}",
                                 src, ny, nx, ny * nx, grid_.elevation_m.size()));
  for (double v : grid_.elevation_m)
    if (!std::isfinite(v))
      throw InputError(
          fmt::format("{}: variable 'elevation': a value is missing (_FillValue) or not finite; a "
                      "bathymetry grid must cover every cell",
                      src));
  // Store with increasing axes.
  if (lat_dec || lon_dec) {
    std::vector<double> e(grid_.elevation_m.size());
    for (std::size_t iy = 0; iy < ny; ++iy)
      for (std::size_t ix = 0; ix < nx; ++ix)
        e[iy * nx + ix] =
            grid_.elevation_m[(lat_dec ? ny - 1 - iy : iy) * nx + (lon_dec ? nx - 1 - ix : ix)];
    grid_.elevation_m = std::move(e);
    if (lat_dec) std::reverse(grid_.latitude_deg.begin(), grid_.latitude_deg.end());
    if (lon_dec) std::reverse(grid_.longitude_deg.begin(), grid_.longitude_deg.end());
  }
  lon_centre_deg_ = 0.5 * (grid_.longitude_deg.front() + grid_.longitude_deg.back());
  deepest_m_ = -*std::min_element(grid_.elevation_m.begin(), grid_.elevation_m.end());
}

Bathymetry::Sample Bathymetry::at_geodetic(double latitude_deg,
                                           double longitude_deg) const noexcept {
  // The longitude's representative nearest the grid's centre (either convention).
  const double lon = lon_centre_deg_ + std::remainder(longitude_deg - lon_centre_deg_, 360.0);
  const GridBracket y = bracket_of(grid_.latitude_deg, latitude_deg);
  const GridBracket x = bracket_of(grid_.longitude_deg, lon);
  const std::size_t nx = grid_.longitude_deg.size();
  const auto e = [&](std::size_t iy, std::size_t ix) { return grid_.elevation_m[iy * nx + ix]; };
  // Bilinear interpolation in the cell (Numerical Recipes 3rd ed., sec. 3.6, eq. 3.6.5).
  const double elevation = (1 - y.w) * ((1 - x.w) * e(y.i, x.i) + x.w * e(y.i, x.i + 1)) +
                           y.w * ((1 - x.w) * e(y.i + 1, x.i) + x.w * e(y.i + 1, x.i + 1));
  Sample s;
  s.depth_m = -elevation;  // GEBCO: elevation negative below sea level
  s.inside = y.inside && x.inside;
  return s;
}

Bathymetry::Sample Bathymetry::at(const Vector3& position_ned_m) const noexcept {
  const Geodetic g = frame_.to_geodetic(Vector3(position_ned_m.x(), position_ned_m.y(), 0.0));
  return at_geodetic(g.latitude_deg, g.longitude_deg);
}

bool Bathymetry::covers(const Vector3& position_ned_m) const noexcept {
  return outside_ != BathymetryOutside::Error || at(position_ned_m).inside;
}

std::string Bathymetry::outside_reason(const Vector3& position_ned_m) const {
  if (covers(position_ned_m)) return {};
  const Geodetic g = frame_.to_geodetic(Vector3(position_ned_m.x(), position_ned_m.y(), 0.0));
  const auto hemi = [](double v, char pos, char neg) {
    return fmt::format("{:.4f} {}", std::abs(v), v < 0 ? neg : pos);
  };
  return fmt::format(
      "position {} {} ({:.0f} m north, {:.0f} m east of the launch point) is outside the "
      "bathymetry grid of {} (latitude {:g} to {:g} deg N, longitude {:g} to {:g} deg E) and "
      "ocean.bathymetry.outside is error (use clamp to extend the edge's depth beyond it)",
      hemi(g.latitude_deg, 'N', 'S'), hemi(g.longitude_deg, 'E', 'W'), position_ned_m.x(),
      position_ned_m.y(), grid_.source, grid_.latitude_deg.front(), grid_.latitude_deg.back(),
      grid_.longitude_deg.front(), grid_.longitude_deg.back());
}

}  // namespace glidekit::ocean
