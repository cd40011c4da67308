// Flight-record reader (io/flight_record_csv) on the real Slocum record and on broken copies.
#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "glidekit/core/error.hpp"
#include "glidekit/io/flight_record_csv.hpp"
#include "glidekit/ocean/seawater.hpp"

namespace glidekit::io {
namespace {

namespace fs = std::filesystem;
const fs::path kSlocum = fs::path(GLIDEKIT_TEST_DATA_DIR) / "glider" / "gliderflight_data.csv";

std::string message_of(const std::string& text) {
  try {
    parse_flight_record_csv(text, "rec.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kHeader =
    "time_s,pressure_dbar,pitch_deg,buoyancy_drive_cm3,in_situ_density_kg_m3\n";

TEST(FlightRecordCsv, ReadsTheSlocumDataSetWithItsOwnHeader) {
  const calibration::FlightRecord r = read_flight_record(kSlocum);
  ASSERT_EQ(r.size(), 13140u);
  // First row: 1466704292.8503795, 0.035999998450279236 bar, -0.1241108239653377 rad,
  // 231.09719976629395 cc, 1004.5546016880576 kg/m3, NaN.
  EXPECT_DOUBLE_EQ(r.time_s[0], 1466704292.8503795);
  EXPECT_NEAR(r.pressure_pa[0], 0.035999998450279236e5, 1e-9);  // bar -> Pa
  EXPECT_DOUBLE_EQ(r.pitch_rad[0], -0.1241108239653377);
  EXPECT_NEAR(r.buoyancy_drive_m3[0], 231.09719976629395e-6, 1e-15);  // cc -> m3
  EXPECT_DOUBLE_EQ(r.density_kg_m3[0], 1004.5546016880576);
  EXPECT_EQ(r.line[0], 2);
  int with_speed = 0;
  for (std::size_t i = 0; i < r.size(); ++i) with_speed += r.has_speed[i];
  EXPECT_EQ(with_speed, 13140 - 9106);  // the ADCP speed, NaN elsewhere (data README)
  EXPECT_EQ(r.has_speed[0], 0);
}

TEST(FlightRecordCsv, UnitsAndDensityFromTemperatureAndSalinity) {
  const calibration::FlightRecord r = parse_flight_record_csv(
      "# a comment\ntime_s,depth_m,pitch_deg,buoyancy_drive_m3,temperature_c,salinity_psu,"
      "speed_through_water_m_s\n0,10,-20,-0.0002,10,35,0.3\n1,10.1,-20,-0.0002,10,35,\n"
      "2,10.2,-20,-0.0002,10,35,NaN\n",
      "rec.csv");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r.pitch_rad[0], -20.0 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.buoyancy_drive_m3[0], -0.0002);
  const double rho0 = ocean::rho_t_exact(ocean::sa_from_sp(35), 10, 10);
  EXPECT_NEAR(r.density_kg_m3[0], rho0, 1e-9);
  EXPECT_GT(r.density_kg_m3[0], 1026.0);
  const double rho_mean = (r.density_kg_m3[0] + r.density_kg_m3[1] + r.density_kg_m3[2]) / 3;
  EXPECT_NEAR(r.pressure_pa[1], rho_mean * calibration::kGravity * 10.1, 1e-6);
  EXPECT_EQ(r.has_speed[0], 1);
  EXPECT_DOUBLE_EQ(r.speed_m_s[0], 0.3);
  EXPECT_EQ(r.has_speed[1], 0);
  EXPECT_EQ(r.has_speed[2], 0);
}

TEST(FlightRecordCsv, BadRecordsSayWhatAndWhere) {
  const std::string row = "0,1,-20,-200,1020\n1,1.1,-20,-200,1020\n2,1.2,-20,-200,1020\n";
  // Missing column.
  std::string m = message_of("time_s,pressure_dbar,pitch_deg,in_situ_density_kg_m3\n0,1,2,3\n");
  EXPECT_NE(m.find("rec.csv:1:"), std::string::npos) << m;
  EXPECT_NE(m.find("buoyancy_drive_cm3"), std::string::npos) << m;
  // Unknown unit.
  m = message_of("time_s,pressure_psi,pitch_deg,buoyancy_drive_cm3,in_situ_density_kg_m3\n" + row);
  EXPECT_NE(m.find("rec.csv:1: column 'pressure_psi': unknown unit"), std::string::npos) << m;
  m = message_of("time_s,pressure_dbar,pitch_grad,buoyancy_drive_cm3,in_situ_density_kg_m3\n" +
                 row);
  EXPECT_NE(m.find("'pitch_grad': unknown unit for the pitch"), std::string::npos) << m;
  // A NaN gap in a required column, on line 3.
  m = message_of(kHeader + "0,1,-20,-200,1020\n1,NaN,-20,-200,1020\n2,1.2,-20,-200,1020\n");
  EXPECT_NE(m.find("rec.csv:3: column 'pressure_dbar' is NaN (a gap"), std::string::npos) << m;
  m = message_of(kHeader + "0,1,-20,-200,1020\n1,1.1,,-200,1020\n2,1.2,-20,-200,1020\n");
  EXPECT_NE(m.find("rec.csv:3: column 'pitch_deg': expected a number"), std::string::npos) << m;
  // Time going backwards, and standing still.
  m = message_of(kHeader + "0,1,-20,-200,1020\n5,1.1,-20,-200,1020\n4,1.2,-20,-200,1020\n");
  EXPECT_NE(m.find("rec.csv:4: column 'time_s': time goes backwards"), std::string::npos) << m;
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  m = message_of(kHeader + "0,1,-20,-200,1020\n0,1.1,-20,-200,1020\n4,1.2,-20,-200,1020\n");
  EXPECT_NE(m.find("rec.csv:3: column 'time_s': time goes nowhere"), std::string::npos) << m;
  // Wrong field count, density in the wrong unit, no rows.
  m = message_of(kHeader + "0,1,-20,-200\n");
  EXPECT_NE(m.find("rec.csv:2: expected 5 comma-separated values"), std::string::npos) << m;
  m = message_of(kHeader + "0,1,-20,-200,1.02\n1,1,-20,-200,1.02\n2,1,-20,-200,1.02\n");
  EXPECT_NE(m.find("rec.csv:2: density 1.02"), std::string::npos) << m;
  m = message_of(kHeader);
  EXPECT_NE(m.find("0 data row(s)"), std::string::npos) << m;
  m = message_of(
      "time_s,pressure_dbar,pitch_rad,buoyancy_drive_cm3,in_situ_density_kg_m3\n"
      "0,1,-0.3,-200,1020\n1,1,-22,-200,1020\n");
  EXPECT_NE(m.find("rec.csv:3: column 'pitch_rad': pitch -22 is beyond"), std::string::npos) << m;
  // A duplicate column.
  m = message_of(
      "time_s,time_s,pressure_dbar,pitch_deg,buoyancy_drive_cm3,in_situ_density_kg_m3\n");
  EXPECT_NE(m.find("'time_s' appears twice"), std::string::npos) << m;
  EXPECT_THROW(read_flight_record("/nonexistent/rec.csv"), InputError);
}

// The Slocum record written as a trajectory NetCDF with CF standard names (pitch in degrees,
// pressure in dbar, Slocum's m_ballast_pumped in cc), optionally without the buoyancy drive.
fs::path write_nc(const calibration::FlightRecord& r, bool with_drive, const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("glidekit-rec-" + std::to_string(::getpid()) + "-" + name + ".nc");
  int id = 0, dim = 0;
  EXPECT_EQ(nc_create(p.c_str(), NC_CLOBBER | NC_NETCDF4, &id), NC_NOERR);
  nc_def_dim(id, "time", r.size(), &dim);
  auto def = [&](const char* n, const char* sn, const char* units) {
    int v = 0;
    nc_def_var(id, n, NC_DOUBLE, 1, &dim, &v);
    if (sn) nc_put_att_text(id, v, "standard_name", std::string(sn).size(), sn);
    nc_put_att_text(id, v, "units", std::string(units).size(), units);
    const double fill = NAN;
    nc_put_att_double(id, v, "_FillValue", NC_DOUBLE, 1, &fill);
    return v;
  };
  const int vt = def("time", "time", "seconds since 1970-01-01T00:00:00Z");
  const int vp = def("pressure", "sea_water_pressure", "dbar");
  const int vth = def("pitch", "platform_pitch_angle", "degrees");
  const int vb = with_drive ? def("m_ballast_pumped", nullptr, "cc") : -1;
  const int vr = def("density", "sea_water_density", "kg m-3");
  const int vu = def("speed_through_water_adcp_m_s", nullptr, "m s-1");
  nc_enddef(id);
  std::vector<double> t = r.time_s, pr, th, bd, u;
  for (std::size_t i = 0; i < r.size(); ++i) {
    pr.push_back(r.pressure_pa[i] * 1e-4);
    th.push_back(r.pitch_rad[i] * 180.0 / 3.14159265358979323846);
    bd.push_back(r.buoyancy_drive_m3[i] * 1e6);
    u.push_back(r.has_speed[i] ? r.speed_m_s[i] : NAN);
  }
  pr[7] = NAN;  // a sample without pressure: skipped
  nc_put_var_double(id, vt, t.data());
  nc_put_var_double(id, vp, pr.data());
  nc_put_var_double(id, vth, th.data());
  if (with_drive) nc_put_var_double(id, vb, bd.data());
  nc_put_var_double(id, vr, r.density_kg_m3.data());
  nc_put_var_double(id, vu, u.data());
  nc_close(id);
  return p;
}

TEST(FlightRecordNc, TrajectoryNetcdfByStandardNames) {
  const calibration::FlightRecord csv = read_flight_record(kSlocum);
  const fs::path nc = write_nc(csv, true, "full");
  const calibration::FlightRecord r = read_flight_record(nc);
  ASSERT_EQ(r.size(), csv.size() - 1);  // the sample without pressure is skipped
  EXPECT_EQ(r.line[7], 8);              // sample indices
  for (std::size_t i : {0ul, 6ul, 100ul, 13000ul}) {
    EXPECT_DOUBLE_EQ(r.time_s[i], csv.time_s[i + (i >= 7)]);
    EXPECT_NEAR(r.pressure_pa[i], csv.pressure_pa[i + (i >= 7)], 1e-9);
    EXPECT_NEAR(r.pitch_rad[i], csv.pitch_rad[i + (i >= 7)], 1e-14);
    EXPECT_NEAR(r.buoyancy_drive_m3[i], csv.buoyancy_drive_m3[i + (i >= 7)], 1e-18);
    EXPECT_EQ(r.has_speed[i], csv.has_speed[i + (i >= 7)]);
  }
  fs::remove(nc);
  const fs::path bad = write_nc(csv, false, "nodrive");
  try {
    read_flight_record(bad);
    ADD_FAILURE() << "no error without a buoyancy drive";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad.string() + ": no buoyancy drive"), std::string::npos)
        << e.what();
  }
  fs::remove(bad);
}

}  // namespace
}  // namespace glidekit::io
