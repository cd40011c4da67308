// Bathymetry from a GEBCO-format NetCDF (io/bathymetry_reader) and in flight (issue 15 item
// 3): the altitude inflection over a sloping bottom, grounding, a launch outside the grid, bad
// files. Fixtures: tests/data/bathymetry/*.cdl, made into NetCDF with ncgen at test time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "glidekit/core/error.hpp"
#include "glidekit/dynamics/dynamics.hpp"
#include "glidekit/io/bathymetry_reader.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/ocean/bathymetry.hpp"
#include "glidekit/sim/simulator.hpp"
#include "support/run_errors.hpp"

namespace glidekit::io {
namespace {

namespace fs = std::filesystem;

struct BathyTempDir {
  fs::path path = fs::temp_directory_path() /
                  ("glidekit-test-bathymetry-" + std::to_string(static_cast<long>(::getpid())));
  BathyTempDir() { fs::create_directories(path); }
  ~BathyTempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// tests/data/bathymetry/NAME.cdl => NAME.nc (classic).
fs::path make_bathy_nc(const std::string& name) {
  static const BathyTempDir dir;
  const fs::path out = dir.path / (name + ".nc");
  if (fs::exists(out)) return out;
  const std::string cmd =
      "ncgen -k classic -o '" + out.string() + "' '" +
      (fs::path(GLIDEKIT_TEST_DATA_DIR) / "bathymetry" / (name + ".cdl")).string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "failed (is netcdf-bin installed?): " << cmd;
  return out;
}

std::string read_error(const std::string& name) {
  try {
    read_bathymetry_netcdf(make_bathy_nc(name));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(BathymetryReader, GebcoGridIsReadWithIncreasingAxes) {
  const fs::path nc = make_bathy_nc("slope");
  const ocean::BathymetryGrid g = read_bathymetry_netcdf(nc);
  ASSERT_EQ(g.latitude_deg.size(), 3U);
  ASSERT_EQ(g.elevation_m.size(), 9U);
  EXPECT_EQ(g.source, nc.string());
  const ocean::Bathymetry b(g, {37.5, 130.9}, ocean::BathymetryOutside::Error);
  // Stored north-first in the file (latitude decreasing): depth 261 m at 37.49 N, 39 m at 37.51.
  EXPECT_DOUBLE_EQ(b.grid().latitude_deg.front(), 37.49);
  EXPECT_NEAR(b.at_geodetic(37.49, 130.9).depth_m, 261.0, 1e-9);
  EXPECT_NEAR(b.at_geodetic(37.51, 130.9).depth_m, 39.0, 1e-9);
  EXPECT_NEAR(b.at_geodetic(37.505, 130.895).depth_m, 94.5, 1e-9);
  EXPECT_DOUBLE_EQ(b.deepest_m(), 261.0);
}

TEST(BathymetryReader, BadFilesNameTheFileAndTheVariable) {
  std::string e = read_error("no_elevation");
  EXPECT_TRUE(has(e, "no_elevation.nc")) << e;
  EXPECT_TRUE(has(e, "found no bathymetry variable 'elevation'")) << e;
  EXPECT_TRUE(has(e, "variables: lat, lon, height")) << e;
  e = read_error("feet");
  EXPECT_TRUE(has(e, "feet.nc: variable 'elevation': expected units m")) << e;
  EXPECT_TRUE(has(e, "got 'ft'")) << e;
  e = read_error("no_lat_coordinate");
  EXPECT_TRUE(has(e, "no_lat_coordinate.nc: dimension 'lat' has no coordinate variable")) << e;
}

// A run over the slope, launched at 37.50 N 130.90 E (150 m of water), heading north (up the
// slope: 0.1 m shallower per metre north).
std::string run_yaml(const std::string& bathymetry, const std::string& yoyo,
                     double latitude_deg = 37.5, int duration_s = 3000) {
  return "vehicle: {builtin: east-sea-60kg}\n"
         "ocean:\n"
         "  latitude_deg: " +
         std::to_string(latitude_deg) +
         "\n"
         "  longitude_deg: 130.9\n"
         "  profile: {builtin: east-sea-summer}\n"
         "  bathymetry: " +
         bathymetry +
         "\n"
         "mission: {builtin: default, yoyo: " +
         yoyo +
         "}\n"
         "simulation: {duration_s: " +
         std::to_string(duration_s) +
         "}\n"
         "output: {builtin: default}\n";
}

std::string slope(const std::string& outside = "error") {
  return "{file: '" + make_bathy_nc("slope").string() + "', outside: " + outside + "}";
}

TEST(BathymetryRun, InflectsAtTheAltitudeAboveTheBottomUnderTheGlider) {
  const SimRun r = read_sim_run(
      load_run_text(run_yaml(slope(), "{dive_depth_m: 200, altitude_m: 20, cycles: 2}"), "r"));
  const sim::Model& m = r.model;
  // The water column reaches the deepest bottom of the grid, not only the launch point's.
  EXPECT_GE(m.max_depth_m, 261.0);
  sim::Data d;
  sim::init(m, d);
  std::vector<double> inflection_bottoms;
  bool running = true;
  while (running) {
    const Vector3 p = dynamics::position(d.x);  // what the controller measures at this tick
    running = sim::tick(m, d);
    if (d.cmd.inflected && d.cmd.phase == actuators::Phase::climb) {
      const double bottom = *m.ocean->bottom_depth_at(p);
      inflection_bottoms.push_back(bottom);
      // The altimeter saw 20 m or less, and the tick before it more.
      EXPECT_LE(bottom - p.z(), 20.0);
      EXPECT_GT(bottom - p.z(), 19.5);
      EXPECT_GT(p.x(), 0.0) << "flying north";
    }
  }
  sim::finish(m, d);
  EXPECT_FALSE(d.failed()) << sim::end_code_name(d.end.code);
  ASSERT_EQ(inflection_bottoms.size(), 2U) << sim::end_code_name(d.end.code);
  // Up the slope: each dive finds shallower water than the launch point's 150 m, the second
  // shallower than the first (the glider made ~100 m or more north per cycle: >= 10 m).
  EXPECT_LT(inflection_bottoms[0], 150.0);
  EXPECT_LT(inflection_bottoms[1], inflection_bottoms[0] - 10.0);
}

TEST(BathymetryRun, GroundingEndsTheRunWithTheBottomUnderTheGlider) {
  sim::Data d;
  const SimRun r =
      read_sim_run(load_run_text(run_yaml(slope(), "{dive_depth_m: 200, cycles: 1}"), "r"));
  sim::run(r.model, d);
  EXPECT_TRUE(d.failed());
  EXPECT_EQ(d.end.code, sim::EndCode::hit_bottom) << sim::end_code_name(d.end.code);
  const Vector3 p = dynamics::position(d.x);
  const double bottom = *r.model.ocean->bottom_depth_at(p);
  EXPECT_GE(p.z(), bottom);
  EXPECT_LT(p.z(), bottom + 1.0);
  // The sloping bottom under it (shallower than the launch point's 150 m), not the deepest.
  EXPECT_LT(bottom, 150.0);
  EXPECT_GT(p.x(), 0.0);
}

TEST(BathymetryRun, OutsideTheGridErrorEndsTheRunAndClampFliesOn) {
  // 37.60 N is 10 km north of the grid (37.49 to 37.51 N).
  sim::Data d;
  const SimRun r = read_sim_run(
      load_run_text(run_yaml(slope(), "{dive_depth_m: 30, cycles: 1}", 37.6, 300), "r"));
  sim::run(r.model, d);
  EXPECT_TRUE(d.failed());
  EXPECT_TRUE(has(d.end.detail, "position 37.6000 N 130.9000 E")) << sim::end_code_name(d.end.code);
  EXPECT_TRUE(has(d.end.detail, "outside the bathymetry grid of"))
      << sim::end_code_name(d.end.code);
  EXPECT_TRUE(has(d.end.detail, "latitude 37.49 to 37.51 deg N")) << sim::end_code_name(d.end.code);
  EXPECT_LE(d.t_s, 1.0);
  // clamp: the northern edge's 39 m; a yo-yo to 25 m flies its cycle.
  sim::Data c;
  const SimRun rc = read_sim_run(
      load_run_text(run_yaml(slope("clamp"), "{dive_depth_m: 25, cycles: 1}", 37.6, 600), "r"));
  sim::run(rc.model, c);
  EXPECT_FALSE(c.failed()) << sim::end_code_name(c.end.code);
  EXPECT_NEAR(*rc.model.ocean->bottom_depth_at(Vector3::Zero()), 39.0, 1e-6);
}

TEST(BathymetryConfig, ErrorsNameTheKey) {
  // A bad file through the config: the file and the variable.
  std::string e = testing::run_config_error(run_yaml(
      "{file: '" + make_bathy_nc("feet").string() + "'}", "{dive_depth_m: 30, cycles: 1}"));
  EXPECT_TRUE(has(e, "feet.nc: variable 'elevation': expected units m")) << e;
  // One owner of the bottom.
  e = testing::run_config_error(run_yaml(slope() + "\n  bottom_depth_m: 300", "{cycles: 1}"));
  EXPECT_TRUE(has(e, "ocean.bathymetry")) << e;
  EXPECT_TRUE(has(e, "not both")) << e;
  e = testing::run_config_error(
      run_yaml("{file: '" + make_bathy_nc("slope").string() + "', outside: hold}", "{cycles: 1}"));
  EXPECT_TRUE(has(e, "ocean.bathymetry.outside")) << e;
  // An altitude beyond the altimeter's range is never measured.
  e = testing::run_config_error(run_yaml(slope(), "{altitude_m: 40, cycles: 1}"));
  EXPECT_TRUE(has(e, "mission.yoyo.altitude_m")) << e;
  EXPECT_TRUE(has(e, "vehicle.altimeter_range_m = 30 m")) << e;
}

}  // namespace
}  // namespace glidekit::io
