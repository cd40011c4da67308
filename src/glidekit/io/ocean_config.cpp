#include "glidekit/io/ocean_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "glidekit/core/config_ranges.hpp"
#include "glidekit/core/error.hpp"
#include "glidekit/io/bathymetry_reader.hpp"
#include "glidekit/io/profile_readers.hpp"
#include "glidekit/io/run_file.hpp"

#if __has_include("glidekit/io/current_reader.hpp")
#include "glidekit/io/current_reader.hpp"
#define GLIDEKIT_HAVE_CURRENT_READER 1
#else
#define GLIDEKIT_HAVE_CURRENT_READER 0
#endif

namespace glidekit::io {

namespace {

namespace fs = std::filesystem;

// Keys that only make sense for one file format.
void only_for(cfg::Reader& r, const std::string& format, const std::string& wanted,
              std::initializer_list<const char*> keys) {
  if (format == wanted) return;
  for (const char* k : keys)
    if (r.has(k))
      r.fail(k, fmt::format("applies only to format: {} (this profile's format is {})", wanted,
                            format));
}

ocean::ProfileLevels read_profile_levels(cfg::Reader& pr, std::optional<double> latitude_deg) {
  const int given =
      (pr.has("builtin") ? 1 : 0) + (pr.has("file") ? 1 : 0) + (pr.has("uniform") ? 1 : 0);
  if (given != 1)
    pr.fail_here(
        fmt::format("expected exactly one of builtin: NAME, file: PATH or uniform: {{...}}, "
                    "found {}",
                    given));
  if (pr.has("builtin")) {
    const std::string name = pr.string("builtin");
    fs::path p;
    try {
      p = builtin_file("ocean", name, ".csv");
    } catch (const InputError& e) {
      pr.fail("builtin", e.what());
    }
    ocean::ProfileLevels lv = read_profile_csv(p);
    lv.source = fmt::format("builtin profile '{}'", name);  // rows keep their file:line
    return lv;
  }
  if (pr.has("uniform")) {
    cfg::Reader u = pr.section("uniform");
    const double t = u.number("temperature_c",
                              cfg::range(ocean::kTemperatureRange.lo, ocean::kTemperatureRange.hi));
    const double s =
        u.number("salinity_psu", cfg::range(ocean::kSalinityRange.lo, ocean::kSalinityRange.hi));
    const double zmax =
        u.number_or("max_depth_m", 1000.0, cfg::range_open_low(0.0, ocean::kDepthRange.hi));
    ocean::ProfileLevels lv;
    lv.source = fmt::format("{}: {}", pr.mark_of("uniform").str(), u.path());
    lv.axis = ocean::VerticalAxis::depth_m;
    lv.z = {0.0, zmax};
    lv.temperature_c = {t, t};
    lv.salinity_psu = {s, s};
    lv.note = fmt::format("uniform {} degC, {} PSU, 0 to {} m", t, s, zmax);
    return lv;
  }
  const fs::path path = resolve_file(pr, "file");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::string guessed = ext == ".cnv" ? "cnv" : (ext == ".nc" ? "argo" : "csv");
  const std::string format = pr.choice_or("format", {"csv", "cnv", "argo"}, guessed);
  only_for(pr, format, "cnv", {"cast", "bin_m", "bin_dbar", "min_salinity_psu"});
  only_for(pr, format, "argo", {"profile_index"});
  if (format == "csv") return read_profile_csv(path);
  if (format == "argo") {
    ArgoOptions o;
    o.profile_index = static_cast<std::size_t>(pr.integer_or("profile_index", 0, 0, 1000000));
    return read_profile_argo(path, o);
  }
  CnvOptions o;
  const std::string cast = pr.choice_or("cast", {"down", "up", "all"}, "down");
  o.cast = cast == "down" ? Cast::down : (cast == "up" ? Cast::up : Cast::all);
  if (pr.has("bin_m") && pr.has("bin_dbar"))
    pr.fail("bin_dbar", "give bin_m or bin_dbar, not both");
  o.bin_m = pr.optional_number("bin_m", cfg::range(kMinBin, kMaxBin));
  o.bin_dbar = pr.optional_number("bin_dbar", cfg::range(kMinBin, kMaxBin));
  o.min_salinity_psu = pr.number_or("min_salinity_psu", 10.0,
                                    cfg::range(ocean::kSalinityRange.lo, ocean::kSalinityRange.hi));
  o.latitude_deg = latitude_deg.value_or(0.0);
  return read_profile_cnv(path, o);
}

}  // namespace

ocean::Ocean read_ocean(cfg::Reader& r, const std::optional<RunStart>& run_start) {
  const std::string eos_name = r.choice_or("eos", {"teos10", "eos80"}, "teos10");
  const std::optional<double> lat = r.optional_number(
      "latitude_deg", cfg::range(ocean::kLatitudeRange.lo, ocean::kLatitudeRange.hi));
  const std::optional<double> lon = r.optional_number(
      "longitude_deg", cfg::range(ocean::kLongitudeRange.lo, ocean::kLongitudeRange.hi));
  const std::optional<double> bottom =
      r.optional_number("bottom_depth_m", cfg::range_open_low(0.0, cfg::kMaxOceanDepthM));

  cfg::Reader pr = r.section("profile");
  ocean::ProfileOptions po;
  po.eos = eos_name == "eos80" ? ocean::Eos::eos80 : ocean::Eos::teos10;
  const std::string interp = pr.choice_or("interpolation", {"linear", "monotone-cubic"}, "linear");
  po.interpolation =
      interp == "linear" ? ocean::Interpolation::linear : ocean::Interpolation::monotone_cubic;
  const std::string extrap = pr.choice_or("extrapolate", {"hold", "error"}, "hold");
  po.extrapolate = extrap == "hold" ? ocean::Extrapolate::hold : ocean::Extrapolate::error;
  po.use_measured_density = pr.boolean_or("use_measured_density", false);

  ocean::ProfileLevels levels = read_profile_levels(pr, lat);

  ocean::LocalOrigin origin;
  if (lat) {
    origin.latitude_deg = *lat;
  } else if (levels.latitude_deg) {
    origin.latitude_deg = *levels.latitude_deg;
  } else {
    r.fail("latitude_deg",
           "required: the profile gives no position (expected a latitude in "
           "degrees north, -90 to 90)");
  }
  if (lon) {
    origin.longitude_deg = *lon;
  } else if (levels.longitude_deg) {
    origin.longitude_deg = *levels.longitude_deg;
  } else {
    r.fail("longitude_deg",
           "required: the profile gives no position (expected a longitude "
           "in degrees east)");
  }
  // Depth <-> pressure of the profile's levels at the latitude where it was measured.
  po.latitude_deg = levels.latitude_deg.value_or(origin.latitude_deg);
  ocean::Profile profile(levels, po);

  std::shared_ptr<const ocean::CurrentField> current;
#if GLIDEKIT_HAVE_CURRENT_READER
  if (auto cr = r.optional_section("current")) current = read_current(*cr, origin, run_start);
#else
  (void)run_start;
#endif
  std::shared_ptr<const ocean::Bathymetry> bathymetry;
  if (auto br = r.optional_section("bathymetry")) {
    if (bottom)
      br->fail_here(
          "give either ocean.bottom_depth_m (a constant bottom) or ocean.bathymetry (a grid), "
          "not both");
    bathymetry = read_bathymetry(*br, origin);
  }
  return ocean::Ocean(std::move(profile), origin, bottom, std::move(current),
                      std::move(bathymetry));
}

}  // namespace glidekit::io
