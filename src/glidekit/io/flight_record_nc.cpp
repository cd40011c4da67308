// Flight records from glider trajectory NetCDF (IOOS Glider DAC / OG1 style): variables found
// by their CF standard_name and units (flight_record_csv.hpp), read through the one NetCDF
// wrapper (io/netcdf.hpp: CF unpacking, fill and missing values as NaN).
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/core/error.hpp"
#include "glidekit/io/flight_record_csv.hpp"
#include "glidekit/io/netcdf.hpp"
#include "glidekit/ocean/seawater.hpp"

namespace glidekit::io {

namespace {

std::string text_att(const NcFile& f, int v, const char* att) {
  return f.text_att(v, att).value_or("");
}

std::optional<int> by_standard_name(const NcFile& f, const std::string& sn) {
  for (int v : f.variables())
    if (text_att(f, v, "standard_name") == sn) return v;
  return std::nullopt;
}

/// The length of a 1-D variable.
std::size_t length(const NcFile& f, int v) {
  const std::vector<int> d = f.dims(v);
  if (d.size() != 1) f.fail(fmt::format("variable {}: expected one dimension", f.var_name(v)));
  return f.dim_len(d[0]);
}

/// The values of a 1-D variable of `len` samples (as time), CF-unpacked, missing as NaN.
std::vector<double> values(const NcFile& f, int v, std::size_t len) {
  const std::vector<int> d = f.dims(v);
  if (d.size() != 1 || f.dim_len(d[0]) != len)
    f.fail(fmt::format("variable {}: expected one dimension of {} samples (as time)", f.var_name(v),
                       len));
  return f.read_cf_values(v, len);
}

// Factor to SI from a variable's units, or the error naming the variable and the unit.
double factor(const NcFile& f, int v, const std::string& what,
              const std::vector<std::pair<std::vector<std::string>, double>>& units) {
  const std::string u = text_att(f, v, "units");
  for (const auto& [names, k] : units)
    for (const auto& n : names)
      if (u == n) return k;
  std::string ok;
  for (const auto& [names, k] : units)
    ok += fmt::format("{}'{}'", ok.empty() ? "" : ", ", names[0]);
  f.fail(fmt::format("variable {} ({}): unknown units '{}' (expected {})", f.var_name(v), what, u,
                     ok));
}

}  // namespace

calibration::FlightRecord read_flight_record_nc(const std::filesystem::path& path) {
  const NcFile f(path);
  const auto t = by_standard_name(f, "time");
  if (!t) f.fail("no variable with standard_name 'time'");
  if (text_att(f, *t, "units").rfind("seconds since", 0) != 0)
    f.fail(fmt::format("variable {} (time): unknown units '{}' (expected 'seconds since ...')",
                       f.var_name(*t), text_att(f, *t, "units")));
  const std::size_t n = length(f, *t);
  const std::vector<double> time = values(f, *t, n);

  std::vector<double> p;
  if (auto v = by_standard_name(f, "sea_water_pressure")) {
    const double k =
        factor(f, *v, "pressure", {{{"dbar", "decibar"}, 1e4}, {{"bar"}, 1e5}, {{"Pa"}, 1.0}});
    p = values(f, *v, n);
    for (double& e : p) e *= k;
  }
  std::vector<double> z;
  if (p.empty()) {
    auto v = by_standard_name(f, "depth");
    if (!v) f.fail("no variable with standard_name 'sea_water_pressure' or 'depth'");
    factor(f, *v, "depth", {{{"m", "meters", "metres"}, 1.0}});
    z = values(f, *v, n);
  }
  const auto vp = by_standard_name(f, "platform_pitch_angle");
  if (!vp) f.fail("no variable with standard_name 'platform_pitch_angle' (the pitch)");
  const double kp = factor(f, *vp, "pitch",
                           {{{"degrees", "degree", "deg"}, std::numbers::pi / 180.0},
                            {{"radians", "radian", "rad"}, 1.0}});
  std::vector<double> pitch = values(f, *vp, n);
  for (double& e : pitch) e *= kp;
  // No CF standard name exists for the buoyancy drive: the CSV names and Slocum's own.
  std::optional<int> vb;
  for (const char* name :
       {"buoyancy_drive_cm3", "buoyancy_drive_m3", "m_ballast_pumped", "m_de_oil_vol"})
    if ((vb = f.find_var(name))) break;
  if (!vb)
    f.fail(
        "no buoyancy drive (looked for variables buoyancy_drive_cm3, buoyancy_drive_m3, "
        "m_ballast_pumped, m_de_oil_vol; trajectory files rarely carry it: export it from the "
        "glider's own files, e.g. as a CSV record)");
  const double kb = factor(f, *vb, "buoyancy drive",
                           {{{"cm3", "cc", "cm^3", "mL", "ml"}, 1e-6}, {{"m3", "m^3"}, 1.0}});
  std::vector<double> bd = values(f, *vb, n);
  for (double& e : bd) e *= kb;
  std::vector<double> rho, temp, sal;
  if (auto v = by_standard_name(f, "sea_water_density")) {
    factor(f, *v, "in-situ density", {{{"kg m-3", "kg/m3", "kg m^-3"}, 1.0}});
    rho = values(f, *v, n);
  } else {
    const auto vt = by_standard_name(f, "sea_water_temperature");
    const auto vs = by_standard_name(f, "sea_water_practical_salinity");
    if (!vt || !vs)
      f.fail(
          "no in-situ density (standard_name 'sea_water_density') and no temperature and "
          "practical salinity to compute it");
    factor(f, *vt, "temperature", {{{"Celsius", "degC", "degree_Celsius"}, 1.0}});
    temp = values(f, *vt, n);
    sal = values(f, *vs, n);
  }
  std::vector<double> speed;
  for (const char* name : {"speed_through_water_m_s", "speed_through_water_adcp_m_s"})
    if (auto v = f.find_var(name)) {
      speed = values(f, *v, n);
      break;
    }

  // Samples where every required variable has a value (trajectory files interleave sensors).
  calibration::FlightRecord r;
  r.source = path.string();
  std::vector<double> zz;
  for (std::size_t i = 0; i < n; ++i) {
    const double vert = p.empty() ? z[i] : p[i];
    const double dens = rho.empty() ? ocean::rho_t_exact(ocean::sa_from_sp(sal[i]), temp[i],
                                                         p.empty() ? z[i] : p[i] * 1e-4)
                                    : rho[i];
    if (!std::isfinite(time[i]) || !std::isfinite(vert) || !std::isfinite(pitch[i]) ||
        !std::isfinite(bd[i]) || !std::isfinite(dens))
      continue;
    if (!r.time_s.empty() && !(time[i] > r.time_s.back()))
      f.fail(fmt::format("variable {}: time does not increase at sample {} ({} s after {} s)",
                         f.var_name(*t), i, time[i], r.time_s.back()));
    r.time_s.push_back(time[i]);
    if (p.empty())
      zz.push_back(z[i]);
    else
      r.pressure_pa.push_back(p[i]);
    r.pitch_rad.push_back(pitch[i]);
    r.buoyancy_drive_m3.push_back(bd[i]);
    r.density_kg_m3.push_back(dens);
    const bool has = !speed.empty() && std::isfinite(speed[i]);
    r.speed_m_s.push_back(has ? speed[i] : 0.0);
    r.has_speed.push_back(has ? 1 : 0);
    r.line.push_back(static_cast<int>(i));  // the sample index
  }
  if (r.time_s.size() < 3)
    f.fail(fmt::format("{} sample(s) with every required variable; a flight record needs many",
                       r.time_s.size()));
  if (!zz.empty()) {
    double m = 0.0;
    for (double d : r.density_kg_m3) m += d;
    m /= static_cast<double>(r.density_kg_m3.size());
    for (double d : zz) r.pressure_pa.push_back(m * calibration::kGravity * d);
  }
  return r;
}

}  // namespace glidekit::io
