// The `ocean:` section: io::read_ocean on built-in and inline sections, files and errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "glidekit/core/error.hpp"
#include "glidekit/io/ocean_config.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/ocean/seawater.hpp"

namespace glidekit::io {
namespace {

namespace fs = std::filesystem;

const fs::path kTestData = GLIDEKIT_TEST_DATA_DIR;

ocean::Ocean ocean_of(const std::string& yaml) {
  const RunTree run = load_run_text(yaml, "test.yaml");
  cfg::Reader r = run.section("ocean");
  ocean::Ocean o = read_ocean(r);
  run.check_unknown();
  return o;
}

std::string ocean_error_of(const std::string& yaml) {
  try {
    ocean_of(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

bool has_part(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

fs::path scratch_dir() {
  const fs::path dir =
      fs::temp_directory_path() / ("glidekit-ocean-config-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

TEST(OceanConfig, BuiltinSummerSection) {
  const ocean::Ocean o = ocean_of("ocean: {builtin: east-sea-summer}\n");
  EXPECT_EQ(o.eos(), ocean::Eos::teos10);
  EXPECT_DOUBLE_EQ(o.origin().latitude_deg, 37.5533);
  EXPECT_DOUBLE_EQ(o.origin().longitude_deg, 130.9317);
  EXPECT_EQ(o.profile().size(), 25u);
  EXPECT_EQ(o.profile().options().interpolation, ocean::Interpolation::monotone_cubic);
  EXPECT_EQ(o.profile().options().extrapolate, ocean::Extrapolate::hold);
  EXPECT_DOUBLE_EQ(o.profile().latitude_deg(), 37.5533);
  EXPECT_FALSE(o.bottom_depth_m().has_value());
  EXPECT_EQ(o.current(), nullptr);
  EXPECT_NEAR(o.water_at(0).temperature_c - o.water_at(30).temperature_c, 9.7, 1e-12);
  EXPECT_TRUE(o.covers_depth(5000));
}

TEST(OceanConfig, WinterAndUniformBuiltins) {
  const ocean::Ocean w = ocean_of("ocean: {builtin: east-sea-winter}\n");
  EXPECT_DOUBLE_EQ(w.water_at(60).temperature_c, 12.0);
  const ocean::Ocean u = ocean_of("ocean: {builtin: uniform}\n");
  EXPECT_DOUBLE_EQ(u.water_at(500).temperature_c, 10.0);
  EXPECT_DOUBLE_EQ(u.water_at(500).salinity_psu, 35.0);
}

TEST(OceanConfig, OverridesAndInlineUniform) {
  const ocean::Ocean o = ocean_of(
      "ocean:\n"
      "  eos: eos80\n"
      "  latitude_deg: 10\n"
      "  longitude_deg: -20\n"
      "  bottom_depth_m: 800\n"
      "  profile:\n"
      "    uniform: {temperature_c: 4, salinity_psu: 34.9, max_depth_m: 500}\n"
      "    extrapolate: error\n");
  EXPECT_EQ(o.eos(), ocean::Eos::eos80);
  EXPECT_DOUBLE_EQ(*o.bottom_depth_m(), 800.0);
  EXPECT_FALSE(o.covers_depth(501));
  const ocean::WaterProperties w = o.water_at(200);
  EXPECT_DOUBLE_EQ(w.temperature_c, 4.0);
  EXPECT_NEAR(w.density_kg_m3, ocean::eos80_rho(34.9, 4.0, ocean::pressure_from_depth(200, 10)),
              1e-12);
  // --set reaches the section read from a builtin.
  const RunTree run = load_run_text("ocean: {builtin: east-sea-summer}\n", "t.yaml",
                                    {"ocean.eos=eos80", "ocean.profile.interpolation=linear"});
  cfg::Reader r = run.section("ocean");
  const ocean::Ocean s = read_ocean(r);
  EXPECT_EQ(s.eos(), ocean::Eos::eos80);
  EXPECT_EQ(s.profile().options().interpolation, ocean::Interpolation::linear);
}

TEST(OceanConfig, FilesRelativeToTheYamlAndTheirPosition) {
  const fs::path dir = scratch_dir();
  fs::copy_file(kTestData / "argo" / "D5901602_157.nc", dir / "float.nc",
                fs::copy_options::overwrite_existing);
  fs::copy_file(kTestData / "ctd" / "19plus_V2_CTD-processing_example.cnv", dir / "cast.cnv",
                fs::copy_options::overwrite_existing);
  std::ofstream(dir / "argo.yaml") << "ocean:\n  profile: {file: float.nc, profile_index: 0}\n";
  std::ofstream(dir / "cnv.yaml")
      << "ocean:\n  latitude_deg: 45\n  longitude_deg: -60\n"
         "  profile: {file: cast.cnv, cast: up, bin_m: 2, interpolation: monotone-cubic}\n";
  {
    const RunTree run = load_run(dir / "argo.yaml");
    cfg::Reader r = run.section("ocean");
    const ocean::Ocean o = read_ocean(r);
    run.check_unknown();
    // No latitude_deg given: the float's position is the origin.
    EXPECT_DOUBLE_EQ(o.origin().latitude_deg, 7.027);
    EXPECT_DOUBLE_EQ(o.origin().longitude_deg, 154.348);
    EXPECT_EQ(o.profile().size(), 106u);
    EXPECT_NEAR(o.water_at(0).temperature_c, static_cast<double>(29.179f), 1e-12);  // held
  }
  {
    const RunTree run = load_run(dir / "cnv.yaml");
    cfg::Reader r = run.section("ocean");
    const ocean::Ocean o = read_ocean(r);
    run.check_unknown();
    EXPECT_DOUBLE_EQ(o.origin().latitude_deg, 45.0);
    EXPECT_EQ(o.profile().options().interpolation, ocean::Interpolation::monotone_cubic);
    EXPECT_TRUE(has_part(o.profile().note(), "up cast")) << o.profile().note();
    EXPECT_TRUE(has_part(o.profile().note(), "of 2 m")) << o.profile().note();
  }
}

TEST(OceanConfig, CurrentSectionIsPassedToTheCurrentReader) {
  const ocean::Ocean o = ocean_of(
      "ocean:\n"
      "  builtin: east-sea-summer\n"
      "  current: {type: uniform, east_m_s: 0.1, north_m_s: 0.2}\n");
  ASSERT_NE(o.current(), nullptr);
  const Vector3 v = o.current_ned(Vector3(100, -50, 30), 60.0);
  EXPECT_NEAR(v.x(), 0.2, 1e-12);  // north
  EXPECT_NEAR(v.y(), 0.1, 1e-12);  // east
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
  const std::string e = ocean_error_of(
      "ocean: {builtin: east-sea-summer, current: {type: uniform, east_m_s: 0.1, nort_m_s: 0}}\n");
  EXPECT_TRUE(has_part(e, "nort_m_s")) << e;
}

TEST(OceanConfig, ErrorsPointAtTheKey) {
  std::string e = ocean_error_of("ocean: {builtin: east-sea-summer, latitude: 37}\n");
  EXPECT_TRUE(has_part(e, "latitude")) << e;
  EXPECT_TRUE(has_part(e, "latitude_deg")) << e;  // did you mean
  e = ocean_error_of(
      "ocean: {latitude_deg: 1, longitude_deg: 2, profile: {builtin: east-sea-sumer}}\n");
  EXPECT_TRUE(has_part(e, "test.yaml:1")) << e;
  EXPECT_TRUE(has_part(e, "east-sea-summer")) << e;
  e = ocean_error_of(
      "ocean: {latitude_deg: 1, longitude_deg: 2, profile: {builtin: uniform, uniform: "
      "{temperature_c: 1, salinity_psu: 2}}}\n");
  EXPECT_TRUE(has_part(e, "exactly one of builtin")) << e;
  e = ocean_error_of(
      "ocean: {latitude_deg: 1, longitude_deg: 2, profile: {builtin: uniform, bin_m: 1}}\n");
  EXPECT_TRUE(has_part(e, "bin_m")) << e;
  e = ocean_error_of(
      "ocean: {latitude_deg: 1, longitude_deg: 2, profile: {builtin: uniform, interpolation: "
      "cubic}}\n");
  EXPECT_TRUE(has_part(e, "monotone-cubic")) << e;
  e = ocean_error_of(
      "ocean: {eos: teos, latitude_deg: 1, longitude_deg: 2, profile: {builtin: uniform}}\n");
  EXPECT_TRUE(has_part(e, "ocean.eos")) << e;
  e = ocean_error_of(
      "ocean: {longitude_deg: 2, profile: {uniform: {temperature_c: 1, salinity_psu: 2}}}\n");
  EXPECT_TRUE(has_part(e, "ocean.latitude_deg")) << e;
  EXPECT_TRUE(has_part(e, "required")) << e;
  e = ocean_error_of(
      "ocean: {latitude_deg: 1, longitude_deg: 2, profile: {uniform: {temperature_c: 50, "
      "salinity_psu: 2}}}\n");
  EXPECT_TRUE(has_part(e, "ocean.profile.uniform.temperature_c")) << e;
  e = ocean_error_of("ocean: {latitude_deg: 1, longitude_deg: 2, profile: {file: missing.csv}}\n");
  EXPECT_TRUE(has_part(e, "file not found")) << e;
  e = ocean_error_of("ocean: {latitude_deg: 1, longitude_deg: 2}\n");
  EXPECT_TRUE(has_part(e, "missing required key 'profile'")) << e;
  e = ocean_error_of("ocean: {latitude_deg: 100, longitude_deg: 2, profile: {builtin: uniform}}\n");
  EXPECT_TRUE(has_part(e, "ocean.latitude_deg")) << e;
}

TEST(OceanConfig, CnvBinSizeOfOneLevelIsAnError) {
  // Issue 13 item 16: bin_dbar 1e-300 overflowed the bin index and gave one level.
  const std::string cnv = (kTestData / "ctd" / "CTD_with_sigma_e00.cnv").string();
  const std::string e =
      ocean_error_of("ocean: {profile: {file: '" + cnv + "', bin_dbar: 1e-300}}\n");
  EXPECT_TRUE(has_part(e, "ocean.profile.bin_dbar")) << e;
  EXPECT_TRUE(has_part(e, "0.01")) << e;
}

}  // namespace
}  // namespace glidekit::io
