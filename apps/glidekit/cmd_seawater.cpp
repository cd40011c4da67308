// glidekit seawater: in-situ density of seawater from practical salinity, in-situ temperature and
// sea pressure, by TEOS-10 (default) or EOS-80 (ocean/seawater.hpp).
//
//   glidekit seawater --salinity 35 --temperature 10 --pressure 1000 [--eos eos80] [--json]
//   glidekit seawater --input casts.csv [--eos ...] [--json]
//
// With --input, the CSV's header names the columns salinity_psu, temperature_c and
// pressure_dbar (any order, extra columns kept); every row is written back to stdout with
// density_kg_m3 appended (or, with --json, as an array of objects). Out-of-range or non-numeric
// values are InputError (exit 2) naming file:line:column and the column.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "common.hpp"
#include "glidekit/core/config.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/io/csv.hpp"
#include "glidekit/ocean/seawater.hpp"
#include "glidekit/ocean/validity.hpp"

// A namespace per command file: the unity build compiles several of them as one translation unit.
namespace glidekit::cli::cmd_seawater {
namespace {

struct Options {
  std::string eos = "teos10";
  std::optional<double> salinity, temperature, pressure;
  std::string input;
  bool json = false;
};

// The accepted range of each input: ocean/validity.hpp.
using ocean::range_text;
using Range = ocean::ValidRange;
constexpr const Range& kSalinity = ocean::kSalinityRange;
constexpr const Range& kTemperature = ocean::kTemperatureRange;
constexpr const Range& kPressure = ocean::kPressureRange;

/// One evaluated sample.
struct Sample {
  double sp = 0, t = 0, p = 0;
  double rho = 0;
  double sa = 0, ct = 0;  // TEOS-10 only
};

Sample evaluate(ocean::Eos eos, double sp, double t, double p) {
  Sample s{sp, t, p};
  s.rho = ocean::in_situ_density(eos, sp, t, p);
  if (eos == ocean::Eos::teos10) {
    s.sa = ocean::sa_from_sp(sp);
    s.ct = ocean::ct_from_t(s.sa, t, p);
  }
  return s;
}

nlohmann::json sample_json(ocean::Eos eos, const Sample& s) {
  nlohmann::json j;
  j["salinity_psu"] = s.sp;
  j["temperature_c"] = s.t;
  j["pressure_dbar"] = s.p;
  j["eos"] = ocean::eos_name(eos);
  if (eos == ocean::Eos::teos10) {
    j["absolute_salinity_g_kg"] = s.sa;
    j["conservative_temperature_c"] = s.ct;
  }
  j["density_kg_m3"] = s.rho;
  return j;
}

// ---- CSV (io/csv.hpp: the quoting rule, '#' comments, a byte-order mark) -----------------

double parse_field(const io::CsvField& f, const Range& r, const std::string& where, int line) {
  const auto v = cfg::parse_number(f.value);
  if (!v)
    throw InputError(fmt::format("{}:{}:{}: {}: expected {}, found '{}'", where, line, f.column,
                                 r.name, range_text(r), f.value));
  if (!r.contains(*v))
    throw InputError(fmt::format("{}:{}:{}: {}: expected {}, found {}", where, line, f.column,
                                 r.name, range_text(r), f.value));
  return *v;
}

int run_csv(const Options& o, ocean::Eos eos) {
  const std::string text = io::read_file_bytes(o.input, "file for reading");
  io::CsvLines lines(text, o.input);
  // Header: the first line that is not blank and not a '#' comment.
  std::vector<io::CsvField> header;
  int line_no = 0;
  if (lines.next()) {
    header = lines.fields();
    line_no = lines.number();
  }
  if (header.empty())
    throw InputError(
        fmt::format("{}: expected a header line naming salinity_psu, "
                    "temperature_c and pressure_dbar, found an empty file",
                    o.input));
  std::map<std::string, std::size_t> index;
  std::string names;
  for (std::size_t c = 0; c < header.size(); ++c) {
    index.emplace(header[c].value, c);
    names += (c ? ", " : "") + header[c].value;
  }
  if (index.count("density_kg_m3"))
    throw InputError(
        fmt::format("{}:{}: the input already has a density_kg_m3 column", o.input, line_no));
  std::size_t col[3];
  const Range* ranges[3] = {&kSalinity, &kTemperature, &kPressure};
  for (int k = 0; k < 3; ++k) {
    const auto it = index.find(ranges[k]->name);
    if (it == index.end())
      throw InputError(fmt::format("{}:{}: missing column '{}' (the header has: {})", o.input,
                                   line_no, ranges[k]->name, names));
    col[k] = it->second;
  }

  // Rows: all evaluated before anything is printed, so a bad row prints nothing on stdout.
  std::vector<std::vector<io::CsvField>> rows;
  std::vector<Sample> samples;
  while (lines.next()) {
    line_no = lines.number();
    std::vector<io::CsvField> fields = lines.fields();
    if (fields.size() != header.size())
      throw InputError(fmt::format("{}:{}: expected {} fields as in the header, found {}", o.input,
                                   line_no, header.size(), fields.size()));
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = parse_field(fields[col[k]], *ranges[k], o.input, line_no);
    samples.push_back(evaluate(eos, v[0], v[1], v[2]));
    rows.push_back(std::move(fields));
  }

  if (o.json) {
    nlohmann::json doc = nlohmann::json::array();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      nlohmann::json j;
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (c == col[0] || c == col[1] || c == col[2]) continue;
        const auto num = cfg::parse_number(rows[r][c].value);
        if (num && std::isfinite(*num))
          j[header[c].value] = *num;
        else
          j[header[c].value] = rows[r][c].value;
      }
      j.update(sample_json(eos, samples[r]));
      doc.push_back(std::move(j));
    }
    print_json(doc);
    return 0;
  }
  std::string out;
  for (const auto& f : header) {
    out += f.raw;
    out += ',';
  }
  out += "density_kg_m3\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (const auto& f : rows[r]) {
      out += f.raw;
      out += ',';
    }
    out += fmt::format("{:.9f}\n", samples[r].rho);
  }
  std::cout << out;
  return 0;
}

double checked_option(const std::optional<double>& v, const char* flag, const Range& r) {
  if (!v)
    throw InputError(
        fmt::format("{}: required unless --input is given (expected {})", flag, range_text(r)));
  if (!r.contains(*v))
    throw InputError(
        fmt::format("{}: expected {} ({}), found {}", flag, range_text(r), r.name, *v));
  return *v;
}

int run(const Options& o) {
  const ocean::Eos eos = o.eos == "eos80" ? ocean::Eos::eos80 : ocean::Eos::teos10;
  if (!o.input.empty()) {
    if (o.salinity || o.temperature || o.pressure)
      throw InputError(
          "--input: give either --input FILE or --salinity/--temperature/--pressure, not both");
    return run_csv(o, eos);
  }
  const double sp = checked_option(o.salinity, "--salinity", kSalinity);
  const double t = checked_option(o.temperature, "--temperature", kTemperature);
  const double p = checked_option(o.pressure, "--pressure", kPressure);
  const Sample s = evaluate(eos, sp, t, p);
  if (o.json) {
    print_json(sample_json(eos, s));
    return 0;
  }
  std::string out =
      eos == ocean::Eos::teos10
          ? "Seawater density, TEOS-10 (SA = reference salinity, CT from t, 75-term rho)\n"
          : "Seawater density, EOS-80 (UNESCO 1981; t converted to IPTS-68)\n";
  auto row = [&out](const char* name, double v, int decimals) {
    out += fmt::format("  {:<28}{:>16.{}f}\n", name, v, decimals);
  };
  row("salinity_psu", s.sp, 4);
  row("temperature_c", s.t, 4);
  row("pressure_dbar", s.p, 3);
  if (eos == ocean::Eos::teos10) {
    row("absolute_salinity_g_kg", s.sa, 6);
    row("conservative_temperature_c", s.ct, 6);
  }
  row("density_kg_m3", s.rho, 6);
  std::cout << out;
  return 0;
}

const bool registered = register_command(
    {"seawater", "Seawater density from salinity, temperature and pressure (TEOS-10 or EOS-80)", 40,
     [](CLI::App& sub) -> Action {
       auto o = std::make_shared<Options>();
       sub.add_option("--eos", o->eos, "Equation of state (default teos10)")
           ->check(CLI::IsMember({"teos10", "eos80"}));
       sub.add_option("--salinity", o->salinity, "Practical salinity SP, psu (PSS-78)");
       sub.add_option("--temperature", o->temperature, "In-situ temperature, deg C (ITS-90)");
       sub.add_option("--pressure", o->pressure, "Sea pressure, dbar");
       sub.add_option("--input", o->input,
                      "CSV with columns salinity_psu, temperature_c, pressure_dbar");
       add_json_flag(sub, o->json);
       return [o] { return run(*o); };
     }});

}  // namespace
}  // namespace glidekit::cli::cmd_seawater
