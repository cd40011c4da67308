// `glidekit simulate --og1 FILE.nc`: an OceanGliders 1.0 trajectory file, checked with ncdump
// (issue 15 item 7): the mandatory variables and attributes are there, TIME is monotonic from
// the run's start, LATITUDE/LONGITUDE are at the launch point.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace glidekit::testing {
namespace {

namespace fs = std::filesystem;

std::string shell(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  std::size_t k = 0;
  while ((k = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
  ::pclose(p);
  return out;
}

// The values of one variable from `ncdump -v VAR` ("VAR = 1, 2, 3 ;").
std::vector<double> values(const fs::path& nc, const std::string& var) {
  const std::string text = shell("ncdump -p 15,17 -v " + var + " '" + nc.string() + "'");
  const std::size_t data = text.find("\ndata:");
  std::size_t at = text.find(" " + var + " =", data);
  std::vector<double> v;
  if (data == std::string::npos || at == std::string::npos) {
    ADD_FAILURE() << "no data of " << var << " in\n" << text.substr(0, 2000);
    return v;
  }
  at = text.find('=', at) + 1;
  const std::size_t end = text.find(';', at);
  std::string body = text.substr(at, end - at);
  for (char& c : body)
    if (c == ',' || c == '\n') c = ' ';
  std::istringstream in(body);
  double x = 0;
  while (in >> x) v.push_back(x);
  return v;
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(CliOg1, SimulateWritesAnOceanGliders10TrajectoryFile) {
  const fs::path nc = fs::temp_directory_path() /
                      ("glidekit-og1-" + std::to_string(static_cast<long>(::getpid())) + ".nc");
  const CliResult r = run_glidekit(
      "simulate --duration-s 900 --set mission.start_utc=2026-01-01T00:00:00Z --og1 '" +
      nc.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "wrote " + nc.string())) << r.out;
  const std::string h = shell("ncdump -h '" + nc.string() + "'");
  EXPECT_TRUE(has(h, "N_MEASUREMENTS = 901 ;")) << h;
  for (const char* v : {"double TIME(N_MEASUREMENTS)",
                        "double LATITUDE(N_MEASUREMENTS)",
                        "double LONGITUDE(N_MEASUREMENTS)",
                        "float DEPTH(N_MEASUREMENTS)",
                        "double TIME_GPS(N_MEASUREMENTS)",
                        "double LATITUDE_GPS(N_MEASUREMENTS)",
                        "double LONGITUDE_GPS(N_MEASUREMENTS)",
                        "float PRES(N_MEASUREMENTS)",
                        "float TEMP(N_MEASUREMENTS)",
                        "float PSAL(N_MEASUREMENTS)",
                        "float GLIDER_PITCH(N_MEASUREMENTS)",
                        "float GLIDER_ROLL(N_MEASUREMENTS)",
                        "float GLIDER_HEADING(N_MEASUREMENTS)",
                        "byte PHASE(N_MEASUREMENTS)",
                        "string TRAJECTORY",
                        "string PLATFORM_MODEL",
                        "string PLATFORM_TYPE",
                        "string WMO_IDENTIFIER",
                        "string PLATFORM_SERIAL_NUMBER",
                        "double DEPLOYMENT_TIME",
                        "double DEPLOYMENT_LATITUDE",
                        "double DEPLOYMENT_LONGITUDE"})
    EXPECT_TRUE(has(h, v)) << v;
  for (const char* a :
       {"TIME:units = \"seconds since 1970-01-01T00:00:00Z\"",
        "TIME:standard_name = \"time\"",
        "LATITUDE:units = \"degrees_north\"",
        "LONGITUDE:standard_name = \"longitude\"",
        "DEPTH:positive = \"down\"",
        "PRES:units = \"dbar\"",
        "PRES:standard_name = \"sea_water_pressure\"",
        "TEMP:standard_name = \"sea_water_temperature\"",
        "TEMP:units = \"Celsius\"",
        "PSAL:standard_name = \"sea_water_practical_salinity\"",
        "PSAL:vocabulary = \"https://vocab.nerc.ac.uk/collection/OG1/current/PSAL/\"",
        "GLIDER_PITCH:standard_name = \"platform_pitch\"",
        "TRAJECTORY:cf_role = \"trajectory_id\"",
        "PHASE:flag_meanings = \"ascent descent surfacing\"",
        "PLATFORM_MODEL:platform_model_vocabulary",
        ":title = \"OceanGliders trajectory file\"",
        ":platform = \"sub-surface gliders\"",
        ":featureType = \"trajectory\"",
        ":Conventions = \"CF-1.8, ACDD-1.3, OG-1.0\"",
        ":date_created = \"",
        ":id = \"east-sea-60kg_20260101T0000_sim\"",
        ":rtqc_method = ",
        ":data_url = ",
        ":contributor_name = ",
        ":agency = "})
    EXPECT_TRUE(has(h, a)) << a << "\n" << h;

  const std::vector<double> t = values(nc, "TIME");
  ASSERT_EQ(t.size(), 901U);
  EXPECT_DOUBLE_EQ(t.front(), 1767225600.0);  // 2026-01-01T00:00:00Z
  for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GT(t[i], t[i - 1]) << i;
  EXPECT_NEAR(t.back() - t.front(), 900.0, 1e-6);
  // Launched at the east-sea-summer profile's position (37.5533 N, 130.9317 E), gliding north
  // at ~0.3 m/s for 900 s: within 400 m (0.004 deg).
  const std::vector<double> lat = values(nc, "LATITUDE"), lon = values(nc, "LONGITUDE");
  ASSERT_EQ(lat.size(), t.size());
  EXPECT_NEAR(lat.front(), 37.5533, 1e-9);
  EXPECT_NEAR(lon.front(), 130.9317, 1e-9);
  for (std::size_t i = 0; i < lat.size(); ++i) {
    ASSERT_NEAR(lat[i], 37.5533, 0.004) << i;
    ASSERT_NEAR(lon[i], 130.9317, 0.004) << i;
  }
  EXPECT_GT(lat.back(), lat.front()) << "heading north";
  // Diving: OG1 phase 2 (descent) first; the pressure grows with depth (about 1 dbar per m).
  const std::vector<double> phase = values(nc, "PHASE"), depth = values(nc, "DEPTH"),
                            pres = values(nc, "PRES");
  EXPECT_EQ(phase.front(), 2.0);
  ASSERT_EQ(pres.size(), depth.size());
  EXPECT_NEAR(pres[400] / depth[400], 1.0, 0.03);
  const std::vector<double> dep = values(nc, "DEPLOYMENT_TIME");
  ASSERT_EQ(dep.size(), 1U);
  EXPECT_DOUBLE_EQ(dep[0], t.front());
  fs::remove(nc);
}

}  // namespace
}  // namespace glidekit::testing
