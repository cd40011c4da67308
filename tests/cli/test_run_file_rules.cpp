// How a run file and the command line decide a run's end and its rows, as a new user meets
// them: the README's own run-file example flies as written; --duration-s sets the duration
// (the mission's yo-yo count no longer ends the run) within simulation.duration_s's limit; an
// unlimited yo-yo without a duration names the mission and the fix; an output interval that
// is not a whole number of controller ticks is refused (it was silently rounded up).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace glidekit::testing {
namespace {

namespace fs = std::filesystem;

fs::path run_rules_file(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("glidekit-run-rules-" + std::to_string(::getpid()) + name);
  std::ofstream(p) << text;
  return p;
}

/// The text between "```<fence>\n" and the next "```" after `heading` in README.md.
std::string readme_block(const std::string& heading, const std::string& fence) {
  const std::string readme = slurp(fs::path(GLIDEKIT_SOURCE_DATA_DIR) / ".." / "README.md");
  const auto h = readme.find(heading);
  if (h == std::string::npos) return {};
  const auto a = readme.find("```" + fence + "\n", h);
  if (a == std::string::npos) return {};
  const auto b = readme.find("```", a + 4 + fence.size());
  return readme.substr(a + 4 + fence.size(), b - (a + 4 + fence.size()));
}

TEST(RunFileRules, TheReadmeRunExampleFliesAsWritten) {
  const std::string yaml = readme_block("## A run", "yaml");
  std::string cmd = readme_block("## A run", "sh");
  ASSERT_FALSE(yaml.empty());
  ASSERT_EQ(cmd.rfind("glidekit simulate run.yaml", 0), 0u) << cmd;
  const fs::path run = run_rules_file("readme.yaml", yaml);
  cmd.replace(0, std::string("glidekit simulate run.yaml").size(),
              "simulate '" + run.string() + "'");
  while (!cmd.empty() && cmd.back() == '\n') cmd.pop_back();
  const fs::path dir = run_rules_file("readme-out", "");
  fs::remove(dir);
  const CliResult r = run_glidekit(cmd + " --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // The default mission's five cycles end it, each at the example's 150 m.
  EXPECT_EQ(j["end_code"], "completed_cycles");
  EXPECT_EQ(j["cycles"], 5);
  std::istringstream cycles(slurp(dir / "cycles.csv"));
  std::string header, row, cell;
  std::getline(cycles, header);
  std::getline(cycles, row);
  std::istringstream hs(header), rs(row);
  double max_depth_m = -1;
  while (std::getline(hs, cell, ',')) {
    std::string value;
    std::getline(rs, value, ',');
    if (cell == "max_depth_m") max_depth_m = std::stod(value);
  }
  EXPECT_NEAR(max_depth_m, 150.0, 5.0);
  fs::remove_all(dir);
  fs::remove(run);
}

TEST(RunFileRules, AnInlineMissionWithoutCyclesNamesTheMissionAndTheFix) {
  const fs::path run = run_rules_file("inline.yaml", "mission: {yoyo: {dive_depth_m: 150}}\n");
  const CliResult r = run_glidekit("simulate '" + run.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(run.string() + ":1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mission.yoyo"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("builtin: default"), std::string::npos) << r.err;
  fs::remove(run);
}

TEST(RunFileRules, DurationSetsTheDurationOverTheMissionsCycles) {
  // The default mission flies five cycles (about 5200 s); --duration-s 6000 flies 6000 s.
  const CliResult r = run_glidekit("simulate --duration-s 6000 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["end_code"], "duration") << j["end_reason"];
  EXPECT_NEAR(j["duration_s"].get<double>(), 6000.0, 1.0);
  // --cycles still ends a run by its count.
  const CliResult c = run_glidekit("simulate --cycles 1 --json");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(nlohmann::json::parse(c.out)["cycles"], 1);
}

TEST(RunFileRules, DurationAboveTheKeysLimitIsRefusedAsTheKeyIs) {
  for (const char* cmd : {"simulate --duration-s 1e12",
                          "sweep --duration-s 1e12 --vary "
                          "mission.yoyo.pitch_deg=30,35"}) {
    const CliResult r = run_glidekit(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find("--duration-s: expected at most 315576000 s"), std::string::npos)
        << cmd << "\n"
        << r.err;
  }
  const CliResult k = run_glidekit("simulate --set simulation.duration_s=1e12");
  EXPECT_EQ(k.exit_code, 2) << k.err;
}

TEST(RunFileRules, AnOutputIntervalOffTheControllerTicksIsRefused) {
  for (const char* v : {"0.25", "1.5"}) {
    const CliResult r = run_glidekit(std::string("simulate --duration-s 10 --set "
                                                 "simulation.output_interval_s=") +
                                     v);
    EXPECT_EQ(r.exit_code, 2) << v << "\n" << r.err;
    EXPECT_NE(r.err.find("simulation.output_interval_s: expected a whole number of controller "
                         "periods (1 s"),
              std::string::npos)
        << r.err;
  }
  // A quarter second is fine at 4 Hz, and 2 s at 1 Hz.
  for (const char* sets :
       {"--set simulation.output_interval_s=0.25 --set simulation.controller_rate_hz=4",
        "--set simulation.output_interval_s=2"}) {
    const CliResult r = run_glidekit(std::string("simulate --duration-s 10 ") + sets);
    EXPECT_EQ(r.exit_code, 0) << sets << "\n" << r.err;
  }
}

}  // namespace
}  // namespace glidekit::testing
