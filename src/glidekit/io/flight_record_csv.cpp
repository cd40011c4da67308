// Flight records from CSV (flight_record_csv.hpp).
#include "glidekit/io/flight_record_csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "glidekit/core/error.hpp"
#include "glidekit/io/text.hpp"
#include "glidekit/ocean/seawater.hpp"

namespace glidekit::io {

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t pos = line.find(',', start);
    out.push_back(trim(line.substr(start, pos == std::string_view::npos ? pos : pos - start)));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return out;
}

// One quantity: its accepted columns (name, factor to SI) and the prefix that marks a column
// as naming it (for the unknown-unit error).
struct Quantity {
  const char* what;
  const char* prefix;
  std::vector<std::pair<const char*, double>> units;
  bool required;
};

struct Column {
  int index = -1;
  double factor = 1.0;
  std::string name;
};

bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

}  // namespace

calibration::FlightRecord parse_flight_record_csv(std::string_view text,
                                                  const std::string& source) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  // Order matters: the first present unit of a quantity is used.
  const std::vector<Quantity> q = {
      {"time", "time_", {{"time_s", 1.0}}, true},
      {"pressure or depth",
       "pressure_",
       {{"pressure_bar", 1e5}, {"pressure_dbar", 1e4}, {"pressure_pa", 1.0}},
       false},
      {"depth", "depth_", {{"depth_m", 1.0}}, false},
      {"pitch", "pitch_", {{"pitch_rad", 1.0}, {"pitch_deg", kDeg}}, true},
      {"buoyancy drive",
       "buoyancy_drive_",
       {{"buoyancy_drive_cm3", 1e-6}, {"buoyancy_drive_m3", 1.0}},
       true},
      {"density", "in_situ_density_", {{"in_situ_density_kg_m3", 1.0}}, false},
      {"density", "density_", {{"density_kg_m3", 1.0}}, false},
      {"temperature", "temperature_", {{"temperature_c", 1.0}}, false},
      {"salinity", "salinity_", {{"salinity_psu", 1.0}}, false},
  };
  enum { T, P, Z, TH, BD, RHO1, RHO2, TEMP, SAL, NQ };
  std::vector<Column> col(NQ);
  Column speed;

  calibration::FlightRecord r;
  r.source = source;
  std::vector<std::string_view> header;
  int header_line = 0;
  int line_no = 0;
  std::vector<double> depth, temp, sal;
  DataLines lines(text);
  while (lines.next()) {
    const std::string_view line = lines.line();
    line_no = lines.number();
    const auto fields = split(line);
    if (header.empty()) {
      header = fields;
      header_line = line_no;
      for (std::size_t j = 0; j < header.size(); ++j) {
        const std::string_view h = header[j];
        if (starts_with(h, "speed_through_water")) {
          if (h.size() < 4 || h.substr(h.size() - 4) != "_m_s")
            throw InputError(fmt::format(
                "{}:{}: column '{}': unknown unit for the speed through water (expected a name "
                "ending in _m_s, e.g. speed_through_water_m_s)",
                source, line_no, h));
          if (speed.index < 0) speed = {static_cast<int>(j), 1.0, std::string(h)};
          continue;
        }
        for (std::size_t k = 0; k < q.size(); ++k) {
          if (!starts_with(h, q[k].prefix)) continue;
          bool known = false;
          for (const auto& [name, f] : q[k].units) {
            if (h != name) continue;
            known = true;
            if (col[k].name == h)
              throw InputError(fmt::format("{}:{}: column '{}' appears twice in the header", source,
                                           line_no, h));
            if (col[k].index < 0) col[k] = {static_cast<int>(j), f, std::string(h)};
          }
          if (!known) {
            std::string units;
            for (const auto& u : q[k].units)
              units += fmt::format("{}{}", units.empty() ? "" : ", ", u.first);
            throw InputError(
                fmt::format("{}:{}: column '{}': unknown unit for the {} (expected {})", source,
                            line_no, h, q[k].what, units));
          }
        }
      }
      // Of two units of one quantity (pressure_bar and pressure_dbar) the first column wins.
      std::string missing;
      if (col[T].index < 0) missing += " time_s";
      if (col[P].index < 0 && col[Z].index < 0)
        missing += " pressure_bar (or pressure_dbar, pressure_pa, depth_m)";
      if (col[TH].index < 0) missing += " pitch_rad (or pitch_deg)";
      if (col[BD].index < 0) missing += " buoyancy_drive_cm3 (or buoyancy_drive_m3)";
      if (col[RHO1].index < 0 && col[RHO2].index < 0 && (col[TEMP].index < 0 || col[SAL].index < 0))
        missing += " in_situ_density_kg_m3 (or temperature_c and salinity_psu)";
      if (!missing.empty()) {
        std::string found;
        for (auto h : header) found += fmt::format("{}'{}'", found.empty() ? "" : ", ", h);
        throw InputError(fmt::format(
            "{}:{}: the header lacks the column(s){}; columns are named with their unit "
            "(docs/calibration.md), found {}",
            source, line_no, missing, found));
      }
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(
          fmt::format("{}:{}: expected {} comma-separated values (header at line {}), found {}",
                      source, line_no, header.size(), header_line, fields.size()));
    auto value = [&](const Column& c) {
      const std::string_view f = fields[static_cast<std::size_t>(c.index)];
      const auto v = to_double(f);
      if (!v)
        throw InputError(fmt::format("{}:{}: column '{}': expected a number, found '{}'", source,
                                     line_no, c.name, f));
      if (!std::isfinite(*v))
        throw InputError(fmt::format(
            "{}:{}: column '{}' is {} (a gap in the record): remove the row or fill the gap",
            source, line_no, c.name, f));
      return *v * c.factor;
    };
    const double t = value(col[T]);
    if (!r.time_s.empty() && !(t > r.time_s.back()))
      throw InputError(fmt::format(
          "{}:{}: column '{}': time goes {} ({} s after {} s on line {})", source, line_no,
          col[T].name, t == r.time_s.back() ? "nowhere (a repeated sample)" : "backwards",
          fields[static_cast<std::size_t>(col[T].index)], r.time_s.back(), r.line.back()));
    r.time_s.push_back(t);
    if (col[P].index >= 0)
      r.pressure_pa.push_back(value(col[P]));
    else
      depth.push_back(value(col[Z]));
    r.pitch_rad.push_back(value(col[TH]));
    if (std::abs(r.pitch_rad.back()) > 0.5 * std::numbers::pi)
      throw InputError(fmt::format(
          "{}:{}: column '{}': pitch {} is beyond +/-90 deg (a pitch in degrees in a _rad "
          "column?)",
          source, line_no, col[TH].name, fields[static_cast<std::size_t>(col[TH].index)]));
    r.buoyancy_drive_m3.push_back(value(col[BD]));
    if (col[RHO1].index >= 0)
      r.density_kg_m3.push_back(value(col[RHO1]));
    else if (col[RHO2].index >= 0)
      r.density_kg_m3.push_back(value(col[RHO2]));
    else {
      temp.push_back(value(col[TEMP]));
      sal.push_back(value(col[SAL]));
    }
    if (speed.index >= 0) {
      const std::string_view f = fields[static_cast<std::size_t>(speed.index)];
      const auto v = trim(f).empty() ? std::optional<double>(NAN) : to_double(f);
      if (!v)
        throw InputError(fmt::format("{}:{}: column '{}': expected a number, found '{}'", source,
                                     line_no, speed.name, f));
      const bool ok = std::isfinite(*v);
      r.speed_m_s.push_back(ok ? *v : 0.0);
      r.has_speed.push_back(ok ? 1 : 0);
    } else {
      r.speed_m_s.push_back(0.0);
      r.has_speed.push_back(0);
    }
    r.line.push_back(line_no);
  }
  if (header.empty())
    throw InputError(
        fmt::format("{}: no header line (the file is empty or only comments)", source));
  if (r.time_s.size() < 3)
    throw InputError(
        fmt::format("{}: {} data row(s) after the header at line {}; a flight "
                    "record needs many",
                    source, r.time_s.size(), header_line));
  const std::size_t n = r.time_s.size();
  if (!temp.empty()) {  // TEOS-10 in-situ density from T, SP and the pressure (dbar)
    const bool have_p = !r.pressure_pa.empty();
    for (std::size_t i = 0; i < n; ++i) {
      const double p_dbar = have_p ? r.pressure_pa[i] * 1e-4 : depth[i] * 1.0;  // ~1 dbar/m
      r.density_kg_m3.push_back(ocean::rho_t_exact(ocean::sa_from_sp(sal[i]), temp[i], p_dbar));
    }
  }
  if (!depth.empty()) {  // p = rho_mean g z (the inverse of calibration::depth_m)
    double rho = 0.0;
    for (double v : r.density_kg_m3) rho += v;
    rho /= static_cast<double>(n);
    for (double z : depth) r.pressure_pa.push_back(rho * calibration::kGravity * z);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!(r.density_kg_m3[i] > 900.0 && r.density_kg_m3[i] < 1100.0))
      throw InputError(
          fmt::format("{}:{}: density {} kg/m3 is outside 900-1100 kg/m3 (check "
                      "the column's unit)",
                      source, r.line[i], r.density_kg_m3[i]));
  return r;
}

calibration::FlightRecord read_flight_record(const std::filesystem::path& path) {
  if (path.extension() == ".nc") return read_flight_record_nc(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the flight record", path.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_flight_record_csv(ss.str(), path.string());
}

}  // namespace glidekit::io
