#include "glidekit/io/bathymetry_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "glidekit/core/error.hpp"
#include "glidekit/io/netcdf.hpp"
#include "glidekit/io/run_file.hpp"

namespace glidekit::io {

namespace fs = std::filesystem;

// The reader's helpers, in a named namespace: the unity build puts this file in one
// translation unit with io/current_reader.cpp, whose file-local helpers share these names.
namespace bathymetry_nc {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool one_of(const std::string& s, std::initializer_list<const char*> list) {
  return std::any_of(list.begin(), list.end(), [&](const char* c) { return s == c; });
}

std::string all_variables(const NcFile& f) {
  std::string out;
  for (int v : f.variables()) out += (out.empty() ? "" : ", ") + f.var_name(v);
  return out;
}

bool metres(const std::string& units) {
  return one_of(lower(units), {"m", "metre", "metres", "meter", "meters"});
}

enum class Axis { Lat, Lon, Unknown };

Axis classify(const NcFile& f, const std::string& dim, std::optional<int> coord) {
  if (coord) {
    const std::string sn = lower(f.text_att(*coord, "standard_name").value_or(""));
    if (sn == "latitude") return Axis::Lat;
    if (sn == "longitude") return Axis::Lon;
    const std::string u = lower(f.text_att(*coord, "units").value_or(""));
    if (one_of(u, {"degrees_north", "degree_north", "degrees_n", "degree_n"})) return Axis::Lat;
    if (one_of(u, {"degrees_east", "degree_east", "degrees_e", "degree_e"})) return Axis::Lon;
  }
  const std::string n = lower(dim);
  if (one_of(n, {"lat", "latitude", "y"})) return Axis::Lat;
  if (one_of(n, {"lon", "longitude", "x"})) return Axis::Lon;
  return Axis::Unknown;
}

// The bathymetry variable and whether it holds depths (positive down) rather than elevations.
std::pair<int, bool> find_variable(const NcFile& f, const std::string& given) {
  const auto is_depth = [&](int v) {
    const std::string sn = lower(f.text_att(v, "standard_name").value_or(""));
    return sn == "sea_floor_depth_below_sea_level" ||
           sn == "sea_floor_depth_below_mean_sea_level" ||
           (sn.empty() && lower(f.var_name(v)) == "depth");
  };
  if (!given.empty()) {
    if (const auto v = f.find_var(given)) return {*v, is_depth(*v)};
    f.fail(fmt::format("ocean.bathymetry.variable: no variable '{}' in the file (variables: {})",
                       given, all_variables(f)));
  }
  for (int v : f.variables()) {
    const std::string sn = lower(f.text_att(v, "standard_name").value_or(""));
    if (one_of(sn, {"height_above_mean_sea_level", "height_above_reference_ellipsoid", "altitude",
                    "sea_floor_depth_below_sea_level", "sea_floor_depth_below_mean_sea_level"}))
      return {v, is_depth(v)};
  }
  for (const char* n : {"elevation", "z", "Band1"})
    if (const auto v = f.find_var(n)) return {*v, false};
  if (const auto v = f.find_var("depth"); v && f.dims(*v).size() == 2) return {*v, true};
  f.fail(fmt::format(
      "found no bathymetry variable 'elevation' (GEBCO: metres, negative below sea level; or a "
      "variable with standard_name height_above_mean_sea_level or "
      "sea_floor_depth_below_sea_level); name it with ocean.bathymetry.variable (variables: {})",
      all_variables(f)));
}

}  // namespace bathymetry_nc

ocean::BathymetryGrid read_bathymetry_netcdf(const fs::path& path, const std::string& variable) {
  const NcFile f(path);
  f.check_not_truncated();
  ocean::BathymetryGrid g;
  g.source = path.string();
  const auto [var, depth_positive_down] = bathymetry_nc::find_variable(f, variable);
  const std::string vname = f.var_name(var);

  const std::vector<int> dims = f.dims(var);
  std::string dims_text;
  for (int d : dims) dims_text += (dims_text.empty() ? "" : ", ") + f.dim_name(d);
  if (dims.size() != 2)
    f.fail(
        fmt::format("variable '{}': expected dimensions (lat, lon), got ({})", vname, dims_text));
  int lat_k = -1, lon_k = -1;
  std::optional<int> coord[2];
  for (int k = 0; k < 2; ++k) {
    const std::string dn = f.dim_name(dims[static_cast<std::size_t>(k)]);
    std::optional<int> c = f.find_var(dn);
    if (c && (f.dims(*c).size() != 1 || f.dims(*c)[0] != dims[static_cast<std::size_t>(k)]))
      c.reset();
    const bathymetry_nc::Axis a = bathymetry_nc::classify(f, dn, c);
    if (a == bathymetry_nc::Axis::Lat && lat_k < 0)
      lat_k = k;
    else if (a == bathymetry_nc::Axis::Lon && lon_k < 0)
      lon_k = k;
    else
      f.fail(fmt::format(
          "variable '{}': expected dimensions (lat, lon), got ({}); dimension '{}' "
          "is not {}",
          vname, dims_text, dn,
          a == bathymetry_nc::Axis::Unknown ? "a latitude or a longitude" : "the other axis"));
    if (!c)
      f.fail(fmt::format("dimension '{}' has no coordinate variable '{}' (its values in degrees)",
                         dn, dn));
    coord[k] = c;
  }
  const auto axis = [&](int k, const char* expected_units) {
    const int c = *coord[k];
    const std::string cn = f.var_name(c);
    const std::string u = f.text_att(c, "units").value_or("");
    if (!u.empty() && bathymetry_nc::lower(u).rfind("degree", 0) != 0)
      f.fail(fmt::format("variable '{}': expected units {}, got '{}'", cn, expected_units, u));
    std::vector<double> v = f.read_cf_values(c, f.dim_len(dims[static_cast<std::size_t>(k)]));
    for (std::size_t i = 0; i < v.size(); ++i)
      if (std::isnan(v[i]))
        f.fail(fmt::format("variable '{}': value {} is missing or not finite", cn, i));
    return v;
  };
  g.latitude_deg = axis(lat_k, "degrees_north");
  g.longitude_deg = axis(lon_k, "degrees_east");

  const std::optional<std::string> units = f.text_att(var, "units");
  if (!units)
    f.fail(fmt::format("variable '{}': expected a units attribute (m), found none", vname));
  if (!bathymetry_nc::metres(*units))
    f.fail(fmt::format("variable '{}': expected units m ({} in metres), got '{}'", vname,
                       depth_positive_down ? "depth" : "elevation", *units));
  const std::size_t ny = g.latitude_deg.size(), nx = g.longitude_deg.size();
  constexpr std::size_t kMaxValues = std::size_t{1} << 26;
  if (ny * nx > kMaxValues)
    f.fail(
        fmt::format("variable '{}' has {} values, more than the {} glidekit reads; cut the "
                    "region out first (e.g. ncks -d lat,...,... -d lon,...,...)",
                    vname, ny * nx, kMaxValues));
  const std::vector<double> raw = f.read_cf_values(var, ny * nx);
  g.elevation_m.resize(ny * nx);
  const std::size_t lat_stride = lat_k == 0 ? nx : 1, lon_stride = lat_k == 0 ? 1 : ny;
  for (std::size_t iy = 0; iy < ny; ++iy)
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const double v = raw[iy * lat_stride + ix * lon_stride];
      if (std::isnan(v))
        f.fail(
            fmt::format("variable '{}': the value at lat {}, lon {} is missing (_FillValue) "
                        "or not finite; a bathymetry must cover its grid",
                        vname, g.latitude_deg[iy], g.longitude_deg[ix]));
      g.elevation_m[iy * nx + ix] = depth_positive_down ? -v : v;
    }
  return g;
}

std::shared_ptr<const ocean::Bathymetry> read_bathymetry(cfg::Reader& r,
                                                         const ocean::LocalOrigin& origin) {
  const fs::path p = resolve_file(r, "file");
  const std::string variable = r.string_or("variable", "");
  const std::string outside = r.choice_or("outside", {"error", "clamp"}, "error");
  return std::make_shared<const ocean::Bathymetry>(
      read_bathymetry_netcdf(p, variable), origin,
      outside == "clamp" ? ocean::BathymetryOutside::Clamp : ocean::BathymetryOutside::Error);
}

}  // namespace glidekit::io
