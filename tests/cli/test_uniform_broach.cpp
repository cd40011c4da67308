// A glider that reaches the surface is reported as a broach, with its advice, not as the
// angle of attack it slides up with (sim/envelope.cpp). The built-in vehicle is ballasted for
// east-sea-summer (its file's trim); the built-in uniform ocean (10 degC, 35 PSU: 1026.95
// kg/m3 at the surface) makes it 0.2 kg light (glidekit trim: neutral mass
// 60.20 kg), so after the first shallow inflection the engine cannot make it heavy before the
// surface. Before the fix the run ended with "angle of attack -134.3 deg ... outside the
// envelope".
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace glidekit {
namespace {

TEST(BroachInUniformWater, IsReportedAsTheBroachWithTheBallastAdvice) {
  const testing::CliResult r =
      testing::run_glidekit("simulate --set ocean.builtin=uniform --cycles 2");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("broached the surface while diving"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("after inflecting at 9."), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("angle of attack"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("glidekit trim"), std::string::npos) << r.err;
  // The advice weighs the glider that flew against this ocean's surface water (it named
  // east-sea-60kg and the East Sea whatever flew): 60 kg against 60.20 kg neutral in
  // uniform's 1026.95 kg/m3 (TEOS-10 at 10 degC, 35 PSU, 0 dbar).
  EXPECT_NE(r.err.find("east-sea-60kg weighs 60.0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("neutral in this ocean's surface water, 1026.95 kg/m3, is 60.19"),
            std::string::npos)
      << r.err;
  const testing::CliResult sl = testing::run_glidekit(
      "simulate --vehicle slocum-like --set ocean.builtin=uniform --cycles 2");
  EXPECT_EQ(sl.exit_code, 1) << sl.err;
  EXPECT_NE(sl.err.find("slocum-like weighs"), std::string::npos) << sl.err;
  EXPECT_EQ(sl.err.find("east-sea-60kg"), std::string::npos) << sl.err;
  const testing::CliResult j =
      testing::run_glidekit("simulate --set ocean.builtin=uniform --cycles 2 --json");
  EXPECT_EQ(j.exit_code, 1);
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc.at("end_code"), "broached");
  // Re-ballasted as glidekit trim gives for uniform's surface water (2.70 kg at station
  // 0.8492 m for 1026.97 kg/m3), the same glider flies both cycles.
  const testing::CliResult ok = testing::run_glidekit(
      "simulate --set ocean.builtin=uniform --cycles 2 --set vehicle.ballast.mass_kg=2.7 --set "
      "'vehicle.ballast.position_m=[0.8492,0,0.04]' --json");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(nlohmann::json::parse(ok.out).at("end_code"), "completed_cycles");
}

}  // namespace
}  // namespace glidekit
