// Flight records from glider trajectory NetCDF (IOOS Glider DAC / OG1 style): variables found
// by their CF standard_name and units (flight_record_csv.hpp).
#include <fmt/format.h>
#include <netcdf.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/core/error.hpp"
#include "glidekit/io/flight_record_csv.hpp"
#include "glidekit/ocean/seawater.hpp"

namespace glidekit::io {

namespace {

class Nc {
 public:
  explicit Nc(const std::string& path) : path_(path) {
    const int rc = nc_open(path.c_str(), NC_NOWRITE, &id_);
    if (rc != NC_NOERR)
      throw InputError(fmt::format("{}: cannot open as NetCDF: {}", path, nc_strerror(rc)));
  }
  ~Nc() { nc_close(id_); }
  Nc(const Nc&) = delete;
  Nc& operator=(const Nc&) = delete;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(fmt::format("{}: {}", path_, what));
  }
  std::string text_att(int v, const char* att) const {
    std::size_t len = 0;
    if (nc_inq_attlen(id_, v, att, &len) != NC_NOERR) return {};
    std::string s(len, '\0');
    if (nc_get_att_text(id_, v, att, s.data()) != NC_NOERR) return {};
    while (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  std::string name(int v) const {
    char buf[NC_MAX_NAME + 1] = {};
    nc_inq_varname(id_, v, buf);
    return buf;
  }
  std::optional<int> by_name(const std::string& n) const {
    int v = 0;
    if (nc_inq_varid(id_, n.c_str(), &v) != NC_NOERR) return std::nullopt;
    return v;
  }
  std::optional<int> by_standard_name(const std::string& sn) const {
    int n = 0;
    nc_inq_nvars(id_, &n);
    for (int v = 0; v < n; ++v)
      if (text_att(v, "standard_name") == sn) return v;
    return std::nullopt;
  }
  // The values of a 1-D variable of length `len`, fill values as NaN.
  std::vector<double> values(int v, std::size_t len) const {
    int ndims = 0;
    nc_inq_varndims(id_, v, &ndims);
    std::size_t n = 0;
    if (ndims == 1) {
      int dim = 0;
      nc_inq_vardimid(id_, v, &dim);
      nc_inq_dimlen(id_, dim, &n);
    }
    if (ndims != 1 || n != len)
      fail(
          fmt::format("variable {}: expected one dimension of {} samples (as time)", name(v), len));
    std::vector<double> x(len);
    if (const int rc = nc_get_var_double(id_, v, x.data()); rc != NC_NOERR)
      fail(fmt::format("variable {}: {}", name(v), nc_strerror(rc)));
    double fill = 0.0;
    if (nc_get_att_double(id_, v, "_FillValue", &fill) == NC_NOERR)
      for (double& e : x)
        if (e == fill) e = NAN;
    return x;
  }
  std::size_t length(int v) const {
    int ndims = 0, dim = 0;
    nc_inq_varndims(id_, v, &ndims);
    if (ndims != 1) fail(fmt::format("variable {}: expected one dimension", name(v)));
    nc_inq_vardimid(id_, v, &dim);
    std::size_t n = 0;
    nc_inq_dimlen(id_, dim, &n);
    return n;
  }

 private:
  std::string path_;
  int id_ = -1;
};

// Factor to SI from a variable's units, or the error naming the variable and the unit.
double factor(const Nc& f, int v, const std::string& what,
              const std::vector<std::pair<std::vector<std::string>, double>>& units) {
  const std::string u = f.text_att(v, "units");
  for (const auto& [names, k] : units)
    for (const auto& n : names)
      if (u == n) return k;
  std::string ok;
  for (const auto& [names, k] : units)
    ok += fmt::format("{}'{}'", ok.empty() ? "" : ", ", names[0]);
  f.fail(fmt::format("variable {} ({}): unknown units '{}' (expected {})", f.name(v), what, u, ok));
}

}  // namespace

calibration::FlightRecord read_flight_record_nc(const std::filesystem::path& path) {
  const Nc f(path.string());
  const auto t = f.by_standard_name("time");
  if (!t) f.fail("no variable with standard_name 'time'");
  if (f.text_att(*t, "units").rfind("seconds since", 0) != 0)
    f.fail(fmt::format("variable {} (time): unknown units '{}' (expected 'seconds since ...')",
                       f.name(*t), f.text_att(*t, "units")));
  const std::size_t n = f.length(*t);
  const std::vector<double> time = f.values(*t, n);

  std::vector<double> p;
  if (auto v = f.by_standard_name("sea_water_pressure")) {
    const double k =
        factor(f, *v, "pressure", {{{"dbar", "decibar"}, 1e4}, {{"bar"}, 1e5}, {{"Pa"}, 1.0}});
    p = f.values(*v, n);
    for (double& e : p) e *= k;
  }
  std::vector<double> z;
  if (p.empty()) {
    auto v = f.by_standard_name("depth");
    if (!v) f.fail("no variable with standard_name 'sea_water_pressure' or 'depth'");
    factor(f, *v, "depth", {{{"m", "meters", "metres"}, 1.0}});
    z = f.values(*v, n);
  }
  const auto vp = f.by_standard_name("platform_pitch_angle");
  if (!vp) f.fail("no variable with standard_name 'platform_pitch_angle' (the pitch)");
  const double kp = factor(f, *vp, "pitch",
                           {{{"degrees", "degree", "deg"}, std::numbers::pi / 180.0},
                            {{"radians", "radian", "rad"}, 1.0}});
  std::vector<double> pitch = f.values(*vp, n);
  for (double& e : pitch) e *= kp;
  // No CF standard name exists for the buoyancy drive: the CSV names and Slocum's own.
  std::optional<int> vb;
  for (const char* name :
       {"buoyancy_drive_cm3", "buoyancy_drive_m3", "m_ballast_pumped", "m_de_oil_vol"})
    if ((vb = f.by_name(name))) break;
  if (!vb)
    f.fail(
        "no buoyancy drive (looked for variables buoyancy_drive_cm3, buoyancy_drive_m3, "
        "m_ballast_pumped, m_de_oil_vol; trajectory files rarely carry it: export it from the "
        "glider's own files, e.g. as a CSV record)");
  const double kb = factor(f, *vb, "buoyancy drive",
                           {{{"cm3", "cc", "cm^3", "mL", "ml"}, 1e-6}, {{"m3", "m^3"}, 1.0}});
  std::vector<double> bd = f.values(*vb, n);
  for (double& e : bd) e *= kb;
  std::vector<double> rho, temp, sal;
  if (auto v = f.by_standard_name("sea_water_density")) {
    factor(f, *v, "in-situ density", {{{"kg m-3", "kg/m3", "kg m^-3"}, 1.0}});
    rho = f.values(*v, n);
  } else {
    const auto vt = f.by_standard_name("sea_water_temperature");
    const auto vs = f.by_standard_name("sea_water_practical_salinity");
    if (!vt || !vs)
      f.fail(
          "no in-situ density (standard_name 'sea_water_density') and no temperature and "
          "practical salinity to compute it");
    factor(f, *vt, "temperature", {{{"Celsius", "degC", "degree_Celsius"}, 1.0}});
    temp = f.values(*vt, n);
    sal = f.values(*vs, n);
  }
  std::vector<double> speed;
  for (const char* name : {"speed_through_water_m_s", "speed_through_water_adcp_m_s"})
    if (auto v = f.by_name(name)) {
      speed = f.values(*v, n);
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
                         f.name(*t), i, time[i], r.time_s.back()));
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
