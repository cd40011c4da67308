#include "glidekit/io/current_reader.hpp"

#include <fmt/format.h>
#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "glidekit/core/error.hpp"
#include "glidekit/core/types.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/text.hpp"

namespace glidekit::io {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string join(const std::vector<std::string>& v, std::string_view sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) out += sep;
    out += v[i];
  }
  return out;
}

// Reads a run of digits as an integer; advances `s`. nullopt when there is no digit.
std::optional<int> take_int(std::string_view& s, std::size_t max_digits = 9) {
  std::size_t n = 0;
  while (n < s.size() && n < max_digits && std::isdigit(static_cast<unsigned char>(s[n]))) ++n;
  if (n == 0) return std::nullopt;
  int v = 0;
  std::from_chars(s.data(), s.data() + n, v);
  s.remove_prefix(n);
  return v;
}

bool take(std::string_view& s, char c) {
  if (s.empty() || s.front() != c) return false;
  s.remove_prefix(1);
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Times.

std::optional<double> parse_utc_time(std::string_view text) {
  std::string_view s = trim(text);
  bool negative_year = take(s, '-');
  const auto y = take_int(s, 6);
  if (!y || !take(s, '-')) return std::nullopt;
  const auto mo = take_int(s, 2);
  if (!mo || !take(s, '-')) return std::nullopt;
  const auto d = take_int(s, 2);
  if (!d) return std::nullopt;
  const std::chrono::year_month_day ymd{std::chrono::year{negative_year ? -*y : *y},
                                        std::chrono::month{static_cast<unsigned>(*mo)},
                                        std::chrono::day{static_cast<unsigned>(*d)}};
  if (!ymd.ok()) return std::nullopt;
  // Days since 1970-01-01 in the proleptic Gregorian calendar (std::chrono::sys_days).
  double t = 86400.0 * static_cast<double>(std::chrono::sys_days{ymd}.time_since_epoch().count());
  if (s.empty()) return t;
  if (s.front() != 'T' && s.front() != 't' && s.front() != ' ') return std::nullopt;
  s.remove_prefix(1);
  s = trim(s);
  if (s.empty()) return t;
  const auto hh = take_int(s, 2);
  if (!hh || !take(s, ':')) return std::nullopt;
  const auto mm = take_int(s, 2);
  if (!mm || *hh > 24 || *mm > 59) return std::nullopt;
  double sec = 0.0;
  if (take(s, ':')) {
    std::size_t n = 0;
    while (n < s.size() && (std::isdigit(static_cast<unsigned char>(s[n])) || s[n] == '.')) ++n;
    const auto v = to_double(s.substr(0, n));
    if (!v || *v >= 61.0) return std::nullopt;
    sec = *v;
    s.remove_prefix(n);
  }
  t += 3600.0 * *hh + 60.0 * *mm + sec;
  s = trim(s);
  const std::string zone = lower(s);
  if (zone.empty() || zone == "z" || zone == "utc" || zone == "gmt") return t;
  if (s.front() == '+' || s.front() == '-') {
    const double sign = s.front() == '+' ? 1.0 : -1.0;
    s.remove_prefix(1);
    const auto zh = take_int(s, 2);
    if (!zh) return std::nullopt;
    int zm = 0;
    if (take(s, ':') || !s.empty()) {
      const auto m = take_int(s, 2);
      if (!m) return std::nullopt;
      zm = *m;
    }
    if (!s.empty()) return std::nullopt;
    return t - sign * (3600.0 * *zh + 60.0 * zm);  // local = UTC + offset
  }
  return std::nullopt;
}

std::string format_utc_time(double unix_s) {
  const double day_s = std::floor(unix_s / 86400.0);
  const std::chrono::sys_days days{std::chrono::days{static_cast<long>(day_s)}};
  const std::chrono::year_month_day ymd{days};
  double rest = unix_s - 86400.0 * day_s;
  const int h = static_cast<int>(rest / 3600.0);
  rest -= 3600.0 * h;
  const int m = static_cast<int>(rest / 60.0);
  rest -= 60.0 * m;
  const std::string sec = std::abs(rest - std::round(rest)) < 1e-6
                              ? fmt::format("{:02d}", static_cast<int>(std::round(rest)))
                              : fmt::format("{:09.6f}", rest);
  return fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{}Z", static_cast<int>(ymd.year()),
                     static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()), h, m,
                     sec);
}

// ---------------------------------------------------------------------------------------------
// CSV profile.

CurrentProfileTable parse_current_profile_csv(std::string_view text, const std::string& source) {
  CurrentProfileTable t;
  std::vector<std::string> header;
  int col_depth = -1, col_east = -1, col_north = -1, col_up = -1;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(trim(line.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (header.empty()) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        header.emplace_back(fields[i]);
        const std::string name = lower(fields[i]);
        int* slot = name == "depth_m"     ? &col_depth
                    : name == "east_m_s"  ? &col_east
                    : name == "north_m_s" ? &col_north
                    : name == "up_m_s"    ? &col_up
                                          : nullptr;
        if (slot == nullptr) continue;
        if (*slot >= 0) {
          throw InputError(fmt::format("{}:{}: column '{}' appears twice", source, line_no, name));
        }
        *slot = static_cast<int>(i);
      }
      if (col_depth < 0 || col_east < 0 || col_north < 0) {
        throw InputError(fmt::format(
            "{}:{}: expected a header with columns depth_m, east_m_s, north_m_s (optional "
            "up_m_s), got ({})",
            source, line_no, join(header)));
      }
      continue;
    }
    if (fields.size() != header.size()) {
      throw InputError(
          fmt::format("{}:{}: expected {} comma-separated fields as in the header, "
                      "got {}",
                      source, line_no, header.size(), fields.size()));
    }
    const auto get = [&](int col) {
      const auto v = to_double(fields[static_cast<std::size_t>(col)]);
      if (!v || !std::isfinite(*v)) {
        throw InputError(fmt::format("{}:{}: column '{}': expected a finite number, got '{}'",
                                     source, line_no, header[static_cast<std::size_t>(col)],
                                     fields[static_cast<std::size_t>(col)]));
      }
      return *v;
    };
    t.depth_m.push_back(get(col_depth));
    t.east_m_s.push_back(get(col_east));
    t.north_m_s.push_back(get(col_north));
    if (col_up >= 0) t.up_m_s.push_back(get(col_up));
  }
  if (header.empty()) throw InputError(fmt::format("{}: the file is empty (no header)", source));
  if (t.depth_m.empty()) throw InputError(fmt::format("{}: no data rows after the header", source));
  return t;
}

CurrentProfileTable read_current_profile_csv(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the file", path.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_current_profile_csv(ss.str(), path.string());
}

// ---------------------------------------------------------------------------------------------
// NetCDF.

namespace {

class NcFile {
 public:
  explicit NcFile(const fs::path& path) : name_(path.string()) {
    const int st = nc_open(name_.c_str(), NC_NOWRITE, &id_);
    if (st != NC_NOERR) {
      throw InputError(fmt::format(
          "{}: cannot open as NetCDF: {} (the file is damaged, truncated or not NetCDF)", name_,
          nc_strerror(st)));
    }
  }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;
  ~NcFile() { nc_close(id_); }

  int id() const { return id_; }
  const std::string& name() const { return name_; }

  void check(int status, const std::string& what) const {
    if (status != NC_NOERR) {
      throw InputError(fmt::format("{}: {}: {}", name_, what, nc_strerror(status)));
    }
  }

  std::vector<int> variables() const {
    int n = 0;
    check(nc_inq_nvars(id_, &n), "cannot list the variables");
    std::vector<int> ids(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) ids[static_cast<std::size_t>(i)] = i;  // classic: 0..n-1
    if (n > 0) {
      int m = 0;
      check(nc_inq_varids(id_, &m, ids.data()), "cannot list the variables");
    }
    return ids;
  }
  std::string var_name(int var) const {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_varname(id_, var, buf), "cannot read a variable name");
    return buf;
  }
  std::optional<int> find_var(const std::string& name) const {
    int v = 0;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) return std::nullopt;
    return v;
  }
  std::vector<int> dims(int var) const {
    int nd = 0;
    check(nc_inq_varndims(id_, var, &nd), "cannot read dimensions of '" + var_name(var) + "'");
    std::vector<int> d(static_cast<std::size_t>(nd));
    if (nd > 0) check(nc_inq_vardimid(id_, var, d.data()), "cannot read dimensions");
    return d;
  }
  std::string dim_name(int dim) const {
    char buf[NC_MAX_NAME + 1] = {};
    check(nc_inq_dimname(id_, dim, buf), "cannot read a dimension name");
    return buf;
  }
  std::size_t dim_len(int dim) const {
    std::size_t n = 0;
    check(nc_inq_dimlen(id_, dim, &n), "cannot read a dimension length");
    return n;
  }
  nc_type var_type(int var) const {
    nc_type t = NC_NAT;
    check(nc_inq_vartype(id_, var, &t), "cannot read the type of '" + var_name(var) + "'");
    return t;
  }

  /// A text attribute (NC_CHAR or NC_STRING); nullopt when absent or not text.
  std::optional<std::string> text_att(int var, const char* att) const {
    nc_type t = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(id_, var, att, &t, &len) != NC_NOERR) return std::nullopt;
    if (t == NC_CHAR) {
      std::string s(len, '\0');
      if (len > 0) check(nc_get_att_text(id_, var, att, s.data()), std::string("attribute ") + att);
      while (!s.empty() && s.back() == '\0') s.pop_back();
      return s;
    }
    if (t == NC_STRING && len >= 1) {
      std::vector<char*> p(len, nullptr);
      check(nc_get_att_string(id_, var, att, p.data()), std::string("attribute ") + att);
      std::string s = p[0] != nullptr ? p[0] : "";
      nc_free_string(len, p.data());
      return s;
    }
    return std::nullopt;
  }
  /// A numeric attribute as doubles; empty when absent or text.
  std::vector<double> num_att(int var, const char* att) const {
    nc_type t = NC_NAT;
    std::size_t len = 0;
    if (nc_inq_att(id_, var, att, &t, &len) != NC_NOERR) return {};
    if (t == NC_CHAR || t == NC_STRING || len == 0) return {};
    std::vector<double> v(len);
    check(nc_get_att_double(id_, var, att, v.data()),
          fmt::format("variable '{}': attribute {}", var_name(var), att));
    return v;
  }

 private:
  std::string name_;
  int id_ = -1;
};

// Classic-format files (CDF-1, CDF-2, CDF-5) cut short read back as zeros without any error
// from netCDF-C, so their size is checked against a lower bound: the header (its exact size for
// CDF-1/2, from the file format specification, NetCDF Users Guide "File Format
// Specifications") plus every variable's unpadded data.
void check_classic_size(const NcFile& f, const fs::path& path) {
  int format = 0;
  f.check(nc_inq_format(f.id(), &format), "cannot read the file format");
  if (format != NC_FORMAT_CLASSIC && format != NC_FORMAT_64BIT_OFFSET && format != NC_FORMAT_CDF5)
    return;
  const int id = f.id();
  const auto pad4 = [](std::uintmax_t n) { return (n + 3) / 4 * 4; };
  const auto name_bytes = [&](const std::string& n) { return 4 + pad4(n.size()); };
  const auto type_size = [&](nc_type t) {
    std::size_t sz = 0;
    f.check(nc_inq_type(id, t, nullptr, &sz), "cannot read a type size");
    return static_cast<std::uintmax_t>(sz);
  };
  const auto att_list_bytes = [&](int var, int natts) {
    std::uintmax_t b = 8;  // NC_ATTRIBUTE tag and count, or ABSENT
    for (int a = 0; a < natts; ++a) {
      char name[NC_MAX_NAME + 1] = {};
      f.check(nc_inq_attname(id, var, a, name), "cannot read an attribute name");
      nc_type t = NC_NAT;
      std::size_t len = 0;
      f.check(nc_inq_att(id, var, name, &t, &len), "cannot read an attribute");
      b += name_bytes(name) + 8 + pad4(len * type_size(t));
    }
    return b;
  };
  int ndims = 0, nvars = 0, ngatts = 0, unlimdim = -1;
  f.check(nc_inq(id, &ndims, &nvars, &ngatts, &unlimdim), "cannot read the file header");
  std::uintmax_t need = 0;
  if (format != NC_FORMAT_CDF5) {
    need += 8 + 8;  // magic, numrecs; dimension list tag and count
    for (int d = 0; d < ndims; ++d) need += name_bytes(f.dim_name(d)) + 4;
    need += att_list_bytes(NC_GLOBAL, ngatts);
    need += 8;  // variable list tag and count
    const std::uintmax_t begin_bytes = format == NC_FORMAT_CLASSIC ? 4 : 8;
    for (int v = 0; v < nvars; ++v) {
      int natts = 0;
      f.check(nc_inq_varnatts(id, v, &natts), "cannot read the attributes");
      need += name_bytes(f.var_name(v)) + 4 + 4 * f.dims(v).size() + att_list_bytes(v, natts) + 4 +
              4 + begin_bytes;
    }
  }
  for (int v = 0; v < nvars; ++v) {
    std::uintmax_t n = type_size(f.var_type(v));
    for (int d : f.dims(v)) n *= f.dim_len(d);  // the record dimension counts numrecs
    need += n;
  }
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size < need) {
    throw InputError(fmt::format(
        "{}: the file is truncated: its header and data need at least {} bytes, it has {}",
        f.name(), need, size));
  }
}

enum Role { kTime = 0, kDepth = 1, kLat = 2, kLon = 3, kUnknown = 4 };
constexpr std::array<const char*, 4> kRoleNames = {"time", "depth", "latitude", "longitude"};

bool one_of(const std::string& s, std::initializer_list<const char*> list) {
  for (const char* c : list)
    if (s == c) return true;
  return false;
}

// Classify a dimension by its coordinate variable (when any) and its name.
Role classify(const NcFile& f, const std::string& dim, std::optional<int> coord) {
  if (coord) {
    const std::string sn = lower(f.text_att(*coord, "standard_name").value_or(""));
    if (sn == "time") return kTime;
    if (sn == "depth") return kDepth;
    if (sn == "latitude") return kLat;
    if (sn == "longitude") return kLon;
    const std::string axis = lower(f.text_att(*coord, "axis").value_or(""));
    if (axis == "t") return kTime;
    if (axis == "z") return kDepth;
    if (axis == "y") return kLat;
    if (axis == "x") return kLon;
    const std::string units = lower(f.text_att(*coord, "units").value_or(""));
    if (units.find(" since ") != std::string::npos) return kTime;
    if (one_of(units,
               {"degrees_north", "degree_north", "degree_n", "degrees_n", "degreen", "degreesn"}))
      return kLat;
    if (one_of(units,
               {"degrees_east", "degree_east", "degree_e", "degrees_e", "degreee", "degreese"}))
      return kLon;
  }
  const std::string n = lower(dim);
  if (one_of(n, {"time", "t", "time_counter", "mt"})) return kTime;
  if (one_of(n, {"depth", "deptht", "depthu", "depthv", "lev", "z"})) return kDepth;
  if (one_of(n, {"lat", "latitude"})) return kLat;
  if (one_of(n, {"lon", "longitude"})) return kLon;
  return kUnknown;
}

std::string dims_text(const NcFile& f, const std::vector<int>& dims) {
  std::vector<std::string> names;
  for (int d : dims) names.push_back(f.dim_name(d));
  return "(" + join(names) + ")";
}

// Values of a numeric variable, unpacked, with missing values as NaN (see the header).
std::vector<double> read_values(const NcFile& f, int var, std::size_t count) {
  const std::string name = f.var_name(var);
  const nc_type type = f.var_type(var);
  if (type == NC_CHAR || type == NC_STRING) {
    throw InputError(fmt::format("{}: variable '{}': expected numbers, got text", f.name(), name));
  }
  std::vector<double> v(count);
  if (count > 0) {
    f.check(nc_get_var_double(f.id(), var, v.data()),
            fmt::format("variable '{}': cannot read its values (is the file truncated?)", name));
  }
  std::vector<double> missing = f.num_att(var, "_FillValue");
  if (missing.empty()) {
    // The netCDF default fill value of the type (netcdf.h NC_FILL_*); not used for bytes.
    switch (type) {
      case NC_SHORT:
        missing.push_back(NC_FILL_SHORT);
        break;
      case NC_INT:
        missing.push_back(NC_FILL_INT);
        break;
      case NC_FLOAT:
        missing.push_back(static_cast<double>(NC_FILL_FLOAT));
        break;
      case NC_DOUBLE:
        missing.push_back(NC_FILL_DOUBLE);
        break;
      case NC_USHORT:
        missing.push_back(NC_FILL_USHORT);
        break;
      case NC_UINT:
        missing.push_back(NC_FILL_UINT);
        break;
      default:
        break;
    }
  }
  for (double m : f.num_att(var, "missing_value")) missing.push_back(m);
  double vmin = -std::numeric_limits<double>::infinity();
  double vmax = std::numeric_limits<double>::infinity();
  if (const auto r = f.num_att(var, "valid_range"); r.size() == 2) {
    vmin = r[0];
    vmax = r[1];
  }
  if (const auto r = f.num_att(var, "valid_min"); r.size() == 1) vmin = r[0];
  if (const auto r = f.num_att(var, "valid_max"); r.size() == 1) vmax = r[0];
  const auto sf = f.num_att(var, "scale_factor");
  const auto ao = f.num_att(var, "add_offset");
  const double scale = sf.size() == 1 ? sf[0] : 1.0;
  const double offset = ao.size() == 1 ? ao[0] : 0.0;
  for (double& x : v) {
    // Missing and valid-range tests are on the packed values (CF conventions sec. 2.5.1, 8.1).
    bool bad = !std::isfinite(x) || x < vmin || x > vmax;
    for (double m : missing) bad = bad || x == m;
    x = bad ? kNaN : x * scale + offset;  // unpacked = packed * scale_factor + add_offset
  }
  return v;
}

// Multiplier to m/s from a velocity `units` attribute.
double velocity_units(const NcFile& f, const std::string& var, const std::string& units) {
  std::string u;
  for (char c : lower(units))
    if (!std::isspace(static_cast<unsigned char>(c))) u += c;
  if (u.empty()) return 1.0;
  const bool per_second = u.find("s-1") != std::string::npos ||
                          u.find("s^-1") != std::string::npos ||
                          u.find("s**-1") != std::string::npos || u.find("/s") != std::string::npos;
  if (per_second && u.rfind("cm", 0) == 0) return 0.01;
  if (per_second && (u.rfind("m", 0) == 0) && u.rfind("mm", 0) != 0) return 1.0;
  throw InputError(fmt::format("{}: variable '{}': expected units of m s-1 or cm s-1, got '{}'",
                               f.name(), var, units));
}

struct TimeUnits {
  double seconds_per_unit = 1.0;
  double reference_unix_s = 0.0;
};

TimeUnits time_units(const NcFile& f, int coord, const std::string& name) {
  const auto units = f.text_att(coord, "units");
  if (!units) {
    throw InputError(fmt::format(
        "{}: variable '{}': expected a units attribute such as \"hours since 2000-01-01 "
        "00:00:00\", found none",
        f.name(), name));
  }
  const std::string u = lower(*units);
  const std::size_t since = u.find(" since ");
  const auto bad = [&]() {
    return InputError(
        fmt::format("{}: variable '{}': expected units \"seconds|minutes|hours|days since "
                    "YYYY-MM-DD[ hh:mm:ss]\", got \"{}\"",
                    f.name(), name, *units));
  };
  if (since == std::string::npos) throw bad();
  const std::string word(trim(std::string_view(u).substr(0, since)));
  TimeUnits t;
  if (one_of(word, {"s", "sec", "secs", "second", "seconds"})) {
    t.seconds_per_unit = 1.0;
  } else if (one_of(word, {"min", "mins", "minute", "minutes"})) {
    t.seconds_per_unit = 60.0;
  } else if (one_of(word, {"h", "hr", "hrs", "hour", "hours"})) {
    t.seconds_per_unit = 3600.0;
  } else if (one_of(word, {"d", "day", "days"})) {
    t.seconds_per_unit = 86400.0;
  } else {
    throw bad();
  }
  const auto ref = parse_utc_time(std::string_view(*units).substr(since + 7));
  if (!ref) throw bad();
  t.reference_unix_s = *ref;
  const std::string cal = lower(f.text_att(coord, "calendar").value_or("standard"));
  if (!one_of(cal, {"standard", "gregorian", "proleptic_gregorian"})) {
    throw InputError(fmt::format(
        "{}: variable '{}': calendar '{}' is not supported (expected standard, gregorian or "
        "proleptic_gregorian)",
        f.name(), name, cal));
  }
  return t;
}

std::optional<int> find_by_standard_name(const NcFile& f, std::initializer_list<const char*> sns,
                                         const char* key) {
  std::vector<int> found;
  for (int v : f.variables()) {
    const std::string sn = lower(f.text_att(v, "standard_name").value_or(""));
    if (one_of(sn, sns)) found.push_back(v);
  }
  if (found.empty()) return std::nullopt;
  if (found.size() > 1) {
    std::vector<std::string> names;
    for (int v : found) names.push_back("'" + f.var_name(v) + "'");
    throw InputError(
        fmt::format("{}: several variables have the standard_name {}: {}; choose one with {}",
                    f.name(), *sns.begin(), join(names), key));
  }
  return found.front();
}

std::string all_variables(const NcFile& f) {
  std::vector<std::string> names;
  for (int v : f.variables()) names.push_back(f.var_name(v));
  return join(names);
}

// The variable for one velocity component: named, by standard_name, or by conventional name.
std::optional<int> find_velocity(const NcFile& f, const std::string& given, const char* key,
                                 std::initializer_list<const char*> standard_names,
                                 std::initializer_list<const char*> names, bool required) {
  if (!given.empty()) {
    if (const auto v = f.find_var(given)) return v;
    throw InputError(fmt::format("{}: {}: no variable '{}' in the file (variables: {})", f.name(),
                                 key, given, all_variables(f)));
  }
  if (const auto v = find_by_standard_name(f, standard_names, key)) return v;
  for (const char* n : names)
    if (const auto v = f.find_var(n)) return v;
  if (!required) return std::nullopt;
  std::vector<std::string> tried;
  for (const char* n : names) tried.emplace_back(n);
  throw InputError(fmt::format(
      "{}: found no variable with standard_name {} or named {}; name it with {} (variables: {})",
      f.name(), *standard_names.begin(), join(tried, ", "), key, all_variables(f)));
}

}  // namespace

CurrentGridFile read_current_netcdf(const fs::path& path, const NetcdfCurrentNames& names) {
  const NcFile f(path);
  check_classic_size(f, path);
  CurrentGridFile out;
  out.grid.source = path.string();

  const int east =
      *find_velocity(f, names.east_variable, "east_variable",
                     {"eastward_sea_water_velocity", "surface_eastward_sea_water_velocity",
                      "eastward_sea_water_velocity_assuming_no_tide"},
                     {"uo", "water_u", "u"}, true);
  const int north =
      *find_velocity(f, names.north_variable, "north_variable",
                     {"northward_sea_water_velocity", "surface_northward_sea_water_velocity",
                      "northward_sea_water_velocity_assuming_no_tide"},
                     {"vo", "water_v", "v"}, true);
  std::optional<int> up;
  if (names.up_variable != "none") {
    up = find_velocity(f, names.up_variable, "up_variable", {"upward_sea_water_velocity"}, {"wo"},
                       false);
  }
  out.east_variable = f.var_name(east);
  out.north_variable = f.var_name(north);
  if (up) out.up_variable = f.var_name(*up);

  // Dimensions of the east component: a role each.
  const std::vector<int> dims = f.dims(east);
  const std::string expected = "expected dimensions (time, depth, latitude, longitude)";
  std::array<int, 4> role_dim = {-1, -1, -1, -1};
  std::array<std::optional<int>, 4> role_coord;
  std::vector<std::size_t> len(dims.size());
  std::vector<Role> role_of(dims.size(), kUnknown);
  for (std::size_t k = 0; k < dims.size(); ++k) {
    const std::string dn = f.dim_name(dims[k]);
    len[k] = f.dim_len(dims[k]);
    std::optional<int> coord = f.find_var(dn);
    if (coord) {
      const auto cd = f.dims(*coord);
      if (cd.size() != 1 || cd[0] != dims[k]) coord.reset();  // not a coordinate variable
    }
    const Role r = classify(f, dn, coord);
    role_of[k] = r;
    if (r == kUnknown) {
      if (len[k] == 1) continue;  // a degenerate extra dimension is harmless
      throw InputError(
          fmt::format("{}: variable '{}': {}, got {}; dimension '{}' (length {}) is none of them",
                      f.name(), out.east_variable, expected, dims_text(f, dims), dn, len[k]));
    }
    if (role_dim[r] >= 0) {
      throw InputError(fmt::format("{}: variable '{}': {}, got {}; two dimensions are {}", f.name(),
                                   out.east_variable, expected, dims_text(f, dims), kRoleNames[r]));
    }
    role_dim[r] = static_cast<int>(k);
    role_coord[r] = coord;
  }
  for (Role r : {kLat, kLon}) {
    if (role_dim[r] < 0) {
      throw InputError(fmt::format("{}: variable '{}': {}, got {}; no {} dimension", f.name(),
                                   out.east_variable, expected, dims_text(f, dims), kRoleNames[r]));
    }
  }
  const auto same_dims = [&](int var, const std::string& vname, const char* hint) {
    if (f.dims(var) != dims) {
      throw InputError(fmt::format(
          "{}: variable '{}': expected the dimensions of '{}' {}, got {}{}", f.name(), vname,
          out.east_variable, dims_text(f, dims), dims_text(f, f.dims(var)), hint));
    }
  };
  same_dims(north, out.north_variable, "");
  if (up) same_dims(*up, out.up_variable, " (set up_variable: none to ignore it)");

  // Coordinates.
  std::array<std::vector<double>*, 4> axis = {&out.grid.time_s, &out.grid.depth_m,
                                              &out.grid.latitude_deg, &out.grid.longitude_deg};
  for (int r = 0; r < 4; ++r) {
    if (role_dim[r] < 0) continue;
    const std::size_t k = static_cast<std::size_t>(role_dim[r]);
    const std::string dn = f.dim_name(dims[k]);
    if (!role_coord[r]) {
      if (len[k] == 1 && (r == kTime || r == kDepth)) continue;  // a single unnamed level
      throw InputError(fmt::format(
          "{}: dimension '{}' ({}) has no coordinate variable '{}' (a 1-D variable of that "
          "name holding its values)",
          f.name(), dn, kRoleNames[static_cast<std::size_t>(r)], dn));
    }
    const int cv = *role_coord[r];
    std::vector<double> values = read_values(f, cv, len[k]);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (std::isnan(values[i])) {
        throw InputError(
            fmt::format("{}: variable '{}': value {} is missing or not finite", f.name(), dn, i));
      }
    }
    if (r == kTime) {
      const TimeUnits tu = time_units(f, cv, dn);
      for (double& v : values) v *= tu.seconds_per_unit;
      out.time_reference_unix_s = tu.reference_unix_s;
    } else if (r == kDepth) {
      const std::string u = lower(f.text_att(cv, "units").value_or("m"));
      if (!one_of(u, {"m", "meter", "meters", "metre", "metres", ""})) {
        throw InputError(
            fmt::format("{}: variable '{}': expected depth in metres (units m), "
                        "got '{}'",
                        f.name(), dn, u));
      }
      if (lower(f.text_att(cv, "positive").value_or("down")) == "up") {
        for (double& v : values) v = -v;  // CF: positive = "up" means heights; depth = -z
      }
    }
    *axis[static_cast<std::size_t>(r)] = std::move(values);
  }

  // Values, reordered from the file's dimension order to [time][depth][lat][lon].
  std::size_t total = 1;
  for (std::size_t n : len) total *= n;
  constexpr std::size_t kMaxValues = std::size_t{1} << 28;
  if (total > kMaxValues) {
    throw InputError(
        fmt::format("{}: variable '{}' has {} values, more than the {} glidekit "
                    "reads; cut the region and period out first (e.g. ncks -d)",
                    f.name(), out.east_variable, total, kMaxValues));
  }
  std::array<std::size_t, 4> n{1, 1, 1, 1}, stride{0, 0, 0, 0};
  {
    std::size_t s = 1;
    for (std::size_t k = dims.size(); k-- > 0;) {
      if (role_of[k] != kUnknown) {
        n[role_of[k]] = len[k];
        stride[role_of[k]] = s;
      }
      s *= len[k];
    }
  }
  const auto reorder = [&](int var) {
    const std::vector<double> raw = read_values(f, var, total);
    const double to_m_s = velocity_units(f, f.var_name(var), f.text_att(var, "units").value_or(""));
    std::vector<double> v;
    v.reserve(total);
    for (std::size_t it = 0; it < n[0]; ++it)
      for (std::size_t iz = 0; iz < n[1]; ++iz)
        for (std::size_t iy = 0; iy < n[2]; ++iy)
          for (std::size_t ix = 0; ix < n[3]; ++ix)
            v.push_back(to_m_s *
                        raw[it * stride[0] + iz * stride[1] + iy * stride[2] + ix * stride[3]]);
    return v;
  };
  out.grid.east_m_s = reorder(east);
  out.grid.north_m_s = reorder(north);
  if (up) out.grid.up_m_s = reorder(*up);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Config.

std::shared_ptr<const ocean::CurrentField> read_current(cfg::Reader& r,
                                                        const ocean::LocalOrigin& origin) {
  const std::string type = r.choice("type", {"none", "uniform", "profile", "gridded"});
  if (type == "none") return std::make_shared<ocean::NoCurrent>();

  if (type == "uniform") {
    const bool polar = r.has("speed_m_s") || r.has("speed_kn") || r.has("direction_deg");
    const bool cartesian = r.has("east_m_s") || r.has("north_m_s");
    if (polar && cartesian) {
      r.fail_here(
          "give either speed_m_s (or speed_kn) with direction_deg, or east_m_s and "
          "north_m_s, not both");
    }
    if (!polar && !cartesian) {
      r.fail_here(
          "expected speed_m_s (or speed_kn) with direction_deg, or east_m_s and "
          "north_m_s");
    }
    const double up = r.number_or("up_m_s", 0.0, cfg::range(-1.0, 1.0));
    if (cartesian) {
      const double e = r.number_or("east_m_s", 0.0, cfg::range(-10.0, 10.0));
      const double nn = r.number_or("north_m_s", 0.0, cfg::range(-10.0, 10.0));
      return std::make_shared<ocean::UniformCurrent>(nn, e, -up);
    }
    if (r.has("speed_m_s") && r.has("speed_kn")) {
      r.fail("speed_kn", "give speed_m_s or speed_kn, not both");
    }
    const double speed = r.has("speed_kn") ? r.number("speed_kn", cfg::range(0.0, 20.0)) * kKnot
                                           : r.number("speed_m_s", cfg::range(0.0, 10.0));
    const double dir = r.number("direction_deg", cfg::range(-360.0, 360.0));
    const auto c = ocean::UniformCurrent::from_speed_direction(speed, dir);
    return std::make_shared<ocean::UniformCurrent>(c.velocity().x(), c.velocity().y(), -up);
  }

  if (type == "profile") {
    const std::string what = r.mark_of("type").str() + ": " + r.path();
    if (r.has("file")) {
      for (const char* k : {"depth_m", "east_m_s", "north_m_s", "up_m_s"}) {
        if (r.has(k)) r.fail(k, "give the profile either as file: or as inline lists, not both");
      }
      const fs::path p = resolve_file(r, "file");
      CurrentProfileTable t = read_current_profile_csv(p);
      return std::make_shared<ocean::DepthProfileCurrent>(
          std::move(t.depth_m), std::move(t.east_m_s), std::move(t.north_m_s), std::move(t.up_m_s),
          p.string());
    }
    std::vector<double> depth = r.numbers("depth_m");
    std::vector<double> e = r.numbers("east_m_s", cfg::any(), depth.size());
    std::vector<double> nn = r.numbers("north_m_s", cfg::any(), depth.size());
    std::vector<double> up =
        r.optional_numbers("up_m_s", cfg::any(), depth.size()).value_or(std::vector<double>{});
    return std::make_shared<ocean::DepthProfileCurrent>(std::move(depth), std::move(e),
                                                        std::move(nn), std::move(up), what);
  }

  // gridded
  const fs::path p = resolve_file(r, "file");
  NetcdfCurrentNames names;
  names.east_variable = r.string_or("east_variable", "");
  names.north_variable = r.string_or("north_variable", "");
  names.up_variable = r.string_or("up_variable", "");
  std::optional<double> start;
  if (const auto s = r.optional_string("start_time")) {
    start = parse_utc_time(*s);
    if (!start) {
      r.fail(
          "start_time",
          fmt::format("expected an ISO-8601 UTC time such as 2024-07-01T00:00:00Z, got '{}'", *s));
    }
  }
  const std::string outside = r.choice_or("outside", {"hold", "zero", "error"}, "error");
  const ocean::OutsidePolicy policy = outside == "hold"   ? ocean::OutsidePolicy::Hold
                                      : outside == "zero" ? ocean::OutsidePolicy::Zero
                                                          : ocean::OutsidePolicy::Error;
  CurrentGridFile file = read_current_netcdf(p, names);
  std::vector<double>& t = file.grid.time_s;
  if (!t.empty()) {
    // Run time = file time - start, computed from the offsets so no precision is lost.
    const double first = t.front();
    const double last = t.back();
    const double shift = start ? file.time_reference_unix_s - *start : -first;
    if (start && t.size() > 1) {
      const double lo = std::min(first, last) + file.time_reference_unix_s;
      const double hi = std::max(first, last) + file.time_reference_unix_s;
      if (*start < lo || *start > hi) {
        r.fail("start_time",
               fmt::format("{} is outside the time axis of {} ({} to {})", format_utc_time(*start),
                           p.string(), format_utc_time(lo), format_utc_time(hi)));
      }
    }
    for (double& v : t) v += shift;
  }
  return std::make_shared<ocean::GriddedCurrent>(std::move(file.grid), origin, policy);
}

std::shared_ptr<const ocean::CurrentField> read_ocean_current(cfg::Reader& ocean_section,
                                                              const ocean::LocalOrigin& origin) {
  if (auto c = ocean_section.optional_section("current")) return read_current(*c, origin);
  return std::make_shared<ocean::NoCurrent>();
}

}  // namespace glidekit::io
