// `glidekit simulate --og1 FILE.nc`: an OceanGliders 1.0 trajectory file, checked with ncdump
// (issue 15 item 7): the mandatory variables and attributes are there, TIME is monotonic from
// the run's start, LATITUDE/LONGITUDE are at the launch point.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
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
  // ncdump prints a value equal to the variable's _FillValue as "_": NaN here.
  std::istringstream in(body);
  std::string x;
  while (in >> x) v.push_back(x == "_" ? std::nan("") : std::stod(x));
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
                        "float PITCH(N_MEASUREMENTS)",
                        "float ROLL(N_MEASUREMENTS)",
                        "float HEADING(N_MEASUREMENTS)",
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
        "PITCH:standard_name = \"platform_pitch\"",
        "PITCH:vocabulary = \"https://vocab.nerc.ac.uk/collection/OG1/current/PITCH/\"",
        "ROLL:vocabulary = \"https://vocab.nerc.ac.uk/collection/OG1/current/ROLL/\"",
        "HEADING:vocabulary = \"https://vocab.nerc.ac.uk/collection/OG1/current/HEADING/\"",
        "HEADING:units = \"degrees\"",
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
  // A simulation has no surfacing-to-surfacing current estimate: no DAC variables.
  EXPECT_FALSE(has(h, "double U(N_MEASUREMENTS)")) << h;
  fs::remove(nc);
}

TEST(CliOg1, PlanWritesTheWholeMissionWithItsDepthAveragedCurrents) {
  // A short plan: 2.5 km east in a 0.2 m/s current flowing south, surfacing every half hour.
  const std::string stem = (fs::temp_directory_path() /
                            ("glidekit-og1-plan-" + std::to_string(static_cast<long>(::getpid()))))
                               .string();
  const fs::path nc = stem + ".nc";
  const CliResult r = run_glidekit(
      "plan --set ocean.current.type=uniform --set ocean.current.speed_m_s=0.2 "
      "--set ocean.current.direction_deg=180 --set mission.start_utc=2026-06-01T00:00:00Z "
      "--set 'mission.waypoints=[{name: E, x_m: 2500, y_m: 0, radius_m: 300}]' "
      "--set mission.surface_every_h=0.5 --json --og1 '" +
      nc.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  ASSERT_TRUE(plan["reached_all"].get<bool>()) << plan["verdict"];
  const auto& dives = plan["dives"];
  ASSERT_GE(dives.size(), 2U);
  const std::string h = shell("ncdump -h '" + nc.string() + "'");
  for (const char* v : {"double U(N_MEASUREMENTS)", "double V(N_MEASUREMENTS)",
                        "double TIME_UV(N_MEASUREMENTS)", "double LATITUDE_UV(N_MEASUREMENTS)",
                        "double LONGITUDE_UV(N_MEASUREMENTS)", "float PITCH(N_MEASUREMENTS)",
                        "byte PHASE(N_MEASUREMENTS)", "double TIME_GPS(N_MEASUREMENTS)"})
    EXPECT_TRUE(has(h, v)) << v << "\n" << h;
  for (const char* a :
       {"U:long_name = \"Depth-Averaged Eastward Sea Water Velocity\"",
        "U:standard_name = \"eastward_sea_water_velocity\"", "U:units = \"m s-1\"",
        "U:_FillValue = -999.", "V:long_name = \"Depth-Averaged Northward Sea Water Velocity\"",
        "V:standard_name = \"northward_sea_water_velocity\"",
        "TIME_UV:units = \"seconds since 1970-01-01T00:00:00Z\"",
        "LATITUDE_UV:units = \"degrees_north\"", ":source = \"glidekit plan"})
    EXPECT_TRUE(has(h, a)) << a << "\n" << h;
  const std::vector<double> t = values(nc, "TIME"), u = values(nc, "U"), v = values(nc, "V"),
                            tuv = values(nc, "TIME_UV"), tgps = values(nc, "TIME_GPS"),
                            phase = values(nc, "PHASE"), depth = values(nc, "DEPTH");
  ASSERT_EQ(u.size(), t.size());
  ASSERT_EQ(phase.size(), t.size());
  // The whole mission: from the start to the last surfacing, in time order.
  EXPECT_DOUBLE_EQ(t.front(), 1780272000.0);  // 2026-06-01T00:00:00Z
  for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GE(t[i], t[i - 1]) << i;
  EXPECT_NEAR(t.back() - t.front(), plan["elapsed_s"].get<double>(), 1e-3);
  // One estimate per dive, on its surfacing's row, in dive order, equal to plan.json's; the
  // fix there; its time the middle of the underwater segment.
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < u.size(); ++i)
    if (!std::isnan(u[i])) rows.push_back(i);
  ASSERT_EQ(rows.size(), dives.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t i = rows[k];
    const auto& d = dives[k];
    EXPECT_NEAR(u[i], d["dac_est_east_m_s"].get<double>(), 1e-9) << k;
    EXPECT_NEAR(v[i], d["dac_est_north_m_s"].get<double>(), 1e-9) << k;
    EXPECT_NEAR(tuv[i] - t.front(), 0.5 * (d["start_s"].get<double>() + d["end_s"].get<double>()),
                1e-3)
        << k;
    EXPECT_NEAR(t[i] - t.front(), d["end_s"].get<double>(), 1e-3) << k;
    EXPECT_EQ(tgps[i], t[i]) << k;
    EXPECT_EQ(phase[i], 3.0) << k;  // surfacing
    EXPECT_EQ(depth[i], 0.0) << k;
  }
  // The current flows south at 0.2 m/s: the estimates after the first dive see it.
  EXPECT_NEAR(v[rows.back()], -0.2, 0.03);
  // GPS fixes: the launch, and at each surfacing and before the next dive.
  std::size_t fixes = 0;
  for (double x : tgps) fixes += std::isnan(x) ? 0 : 1;
  EXPECT_EQ(fixes, 1 + 2 * dives.size());
  // Underwater rows descend and ascend (OG1 phases 2 and 1).
  EXPECT_NE(std::find(phase.begin(), phase.end(), 2.0), phase.end());
  EXPECT_NE(std::find(phase.begin(), phase.end(), 1.0), phase.end());
  fs::remove(nc);
}

}  // namespace
}  // namespace glidekit::testing
