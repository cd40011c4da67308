// glidekit trim and glidekit optimize through the built binary: trim's --json keys and what they
// mean (neutral = the rest plus the ballast, a launch density scales the neutral mass), the
// optimize --json document's keys, bad optimize: sections (exit 2, file:line and key), an
// infeasible problem naming its constraint (exit 1), an optimum the 6-DOF does not fly (exit 1,
// or the fallbacks), and the same output for a seed on 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "support/optimize_run.hpp"

namespace glidekit::testing {
namespace {

namespace fs = std::filesystem;

fs::path opt_cli_scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("glidekit-optimize-cli-" + std::to_string(getpid()));
  fs::create_directories(d);
  return d / name;
}

fs::path opt_cli_write(const std::string& name, const std::string& text) {
  const fs::path p = opt_cli_scratch(name);
  std::ofstream(p) << text;
  return p;
}

const std::string kOptBase = kOptimizeShortBandRun;

TEST(CliTrim, JsonKeysAndNeutralMassFromTheLaunchDensity) {
  const auto trim_json = [](const std::string& args) {
    const CliResult r = run_glidekit("trim --json " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
  };
  const nlohmann::json mid = trim_json("");
  for (const char* k :
       {"feasible", "trim_point", "density_kg_m3", "neutral_mass_kg", "rest_mass_kg",
        "ballast_mass_kg", "ballast_station_m", "ballast_position_m", "mass_kg",
        "center_of_gravity_m", "moving_mass_mid_x_m", "shallow_depth_m", "deep_depth_m",
        "density_span_kg_m3", "neutral_mass_span_g", "control_margin_g", "required_half_range_g",
        "available_half_range_g", "engine_covers_band"})
    EXPECT_TRUE(mid.contains(k)) << k << "\n" << mid.dump(1);
  if (!mid.contains("feasible")) return;
  EXPECT_TRUE(mid["feasible"].get<bool>());
  EXPECT_EQ(mid["trim_point"], "mid-band");
  // Neutral: the trimmed mass is the neutral mass, the rest plus the ballast.
  EXPECT_NEAR(mid["mass_kg"].get<double>(), mid["neutral_mass_kg"].get<double>(), 1e-9);
  EXPECT_NEAR(mid["rest_mass_kg"].get<double>() + mid["ballast_mass_kg"].get<double>(),
              mid["mass_kg"].get<double>(), 1e-9);
  // Level: the CG right under the CB (x = 0 in the body frame, below the axis).
  EXPECT_NEAR(mid["center_of_gravity_m"][0].get<double>(), 0.0, 1e-9);
  EXPECT_GT(mid["center_of_gravity_m"][2].get<double>(), 0.0);
  EXPECT_EQ(mid["ballast_position_m"][0].get<double>(), mid["ballast_station_m"].get<double>());
  // The seed's +/-600 cc covers the summer band with room (the trim's engine check).
  EXPECT_TRUE(mid["engine_covers_band"].get<bool>());
  EXPECT_LT(mid["required_half_range_g"].get<double>(),
            mid["available_half_range_g"].get<double>());

  // At the surface in water of density X the neutral mass is X V(0, T0): it scales with X, and
  // the ballast takes the whole difference (the rest does not change).
  const nlohmann::json a = trim_json("--launch-density-kg-m3 1020");
  const nlohmann::json b = trim_json("--launch-density-kg-m3 1030");
  if (!a.contains("neutral_mass_kg") || !b.contains("neutral_mass_kg")) return;
  EXPECT_EQ(a["trim_point"], "launch");
  EXPECT_DOUBLE_EQ(a["density_kg_m3"].get<double>(), 1020.0);
  EXPECT_NEAR(b["neutral_mass_kg"].get<double>() / a["neutral_mass_kg"].get<double>(),
              1030.0 / 1020.0, 1e-12);
  EXPECT_NEAR(b["ballast_mass_kg"].get<double>() - a["ballast_mass_kg"].get<double>(),
              b["neutral_mass_kg"].get<double>() - a["neutral_mass_kg"].get<double>(), 1e-9);
  EXPECT_DOUBLE_EQ(a["rest_mass_kg"].get<double>(), b["rest_mass_kg"].get<double>());
}

TEST(CliTrim, BadOptionsExit2) {
  const CliResult range = run_glidekit("trim --launch-density-kg-m3 900");
  EXPECT_EQ(range.exit_code, 2) << range.out;
  EXPECT_NE(range.err.find("--launch-density-kg-m3"), std::string::npos) << range.err;
  const CliResult both = run_glidekit("trim --launch-density-kg-m3 1025 --depth-m 50");
  EXPECT_EQ(both.exit_code, 2) << both.out;
  EXPECT_NE(both.err.find("excludes"), std::string::npos) << both.err;
}

TEST(CliOptimize, BadSectionsExit2NamingFileLineAndKey) {
  struct Case {
    std::string section, expect;
  };
  const std::vector<Case> cases = {
      // A variable that is no key of the run (a typo in the engine's key).
      {"  variables: [{key: vehicle.buoyancy_engine.range_m4, min: 0.0003, max: 0.0009}]\n"
       "  objective: {maximize: range_km}\n",
       "bad.yaml:8:"},
      {"  variables: [{key: vehicle.buoyancy_engine.range_m4, min: 0.0003, max: 0.0009}]\n"
       "  objective: {maximize: range_km}\n",
       "optimize.variables[0].key"},
      // Bounds the wrong way.
      {"  variables: [{key: mission.yoyo.pitch_deg, min: 40, max: 20}]\n"
       "  objective: {maximize: range_km}\n",
       "bad.yaml:8:"},
      {"  variables: [{key: mission.yoyo.pitch_deg, min: 40, max: 20}]\n"
       "  objective: {maximize: range_km}\n",
       "optimize.variables[0].max: must be greater than min"},
      // An unknown objective.
      {"  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 40}]\n"
       "  objective: {maximize: speed}\n",
       "bad.yaml:9:"},
      {"  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 40}]\n"
       "  objective: {maximize: speed}\n",
       "optimize.objective.maximize"},
      // An unknown constraint.
      {"  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 40}]\n"
       "  objective: {maximize: range_km}\n"
       "  constraints: {min_speed_kn: 1.0}\n",
       "bad.yaml:10:"},
      {"  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 40}]\n"
       "  objective: {maximize: range_km}\n"
       "  constraints: {min_speed_kn: 1.0}\n",
       "optimize.constraints.min_speed_kn: unknown key"},
  };
  for (const Case& c : cases) {
    const fs::path run = opt_cli_write("bad.yaml", kOptBase + "optimize:\n" + c.section);
    const CliResult r = run_glidekit("optimize '" + run.string() + "' --jobs 1 --out '" +
                                     opt_cli_scratch("bad-out").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.section << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos)
        << c.section << "expected: " << c.expect << "\n"
        << r.err;
  }
  const fs::path none = opt_cli_write("none.yaml", kOptBase);
  const CliResult r = run_glidekit("optimize '" + none.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no optimize: section"), std::string::npos) << r.err;
}

// The searches below evaluate tens of candidates: skipped under the sanitizers (CI's time).
#if !defined(__SANITIZE_ADDRESS__)
TEST(CliOptimize, JsonDocumentKeysAndItsFiles) {
  const fs::path run = opt_cli_write("json.yaml", kOptBase + R"(optimize:
  variables:
    - {key: mission.yoyo.pitch_deg, min: 20, max: 45, start: 35}
    - {key: vehicle.buoyancy_engine.range_m3, min: 0.0003, max: 0.0009}
  objective: {maximize: range_km}
  current_speed_kn: 0.3
  constraints: {min_speed_made_good_kn: 0.4, max_mass_kg: 65}
  search: {seed: 2, samples: 4, local_starts: 1, local_evaluations: 6}
  verify: {cycles: 2}
)");
  const fs::path out = opt_cli_scratch("json-out");
  const CliResult r =
      run_glidekit("optimize '" + run.string() + "' --json --jobs 2 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* k : {"variables", "objective", "constraints", "verified", "evaluations",
                        "steady", "trim", "sets", "feasible"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["feasible"].get<bool>());
  // The variables, inside their bounds.
  ASSERT_TRUE(j["variables"].contains("mission.yoyo.pitch_deg"));
  ASSERT_TRUE(j["variables"].contains("vehicle.buoyancy_engine.range_m3"));
  for (const auto& [k, v] : j["variables"].items()) {
    EXPECT_GE(v["value"].get<double>(), v["min"].get<double>()) << k;
    EXPECT_LE(v["value"].get<double>(), v["max"].get<double>()) << k;
  }
  // The objective is the steady range, into the given current.
  EXPECT_EQ(j["objective"]["metric"], "range_km");
  EXPECT_EQ(j["objective"]["sense"], "maximize");
  EXPECT_DOUBLE_EQ(j["objective"]["value"].get<double>(), j["steady"]["range_km"].get<double>());
  EXPECT_NEAR(j["objective"]["current_speed_kn"].get<double>(), 0.3, 1e-12);
  // Every constraint holds at the optimum, with its value; the speed's is what it says.
  for (const char* k : {"min_speed_made_good", "max_mass", "moving_mass_trims"}) {
    ASSERT_TRUE(j["constraints"].contains(k)) << k << j["constraints"].dump();
    EXPECT_TRUE(j["constraints"][k]["holds"].get<bool>()) << k;
    EXPECT_LE(j["constraints"][k]["g"].get<double>(), 0.0) << k;
  }
  EXPECT_GE(j["steady"]["speed_made_good_kn"].get<double>(), 0.4 - 1e-9);
  // The 6-DOF flew the optimum; its figures sit beside the steady ones.
  EXPECT_TRUE(j["verified"]["ran"].get<bool>());
  ASSERT_TRUE(j["verified"]["ok"].get<bool>()) << j["verified"].dump();
  EXPECT_GT(j["verified"]["six_dof"]["horizontal_speed_m_s"].get<double>(), 0.2);
  EXPECT_TRUE(j["verified"]["relative_difference"].contains("range_km"));
  // The evaluations are the rows of history.csv (plus its header), and optimum.json is the
  // document printed.
  const std::string hist = slurp(out / "history.csv");
  const auto rows = static_cast<std::size_t>(std::count(hist.begin(), hist.end(), '\n'));
  EXPECT_EQ(rows, j["evaluations"].get<std::size_t>() + 1);
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "optimum.json")), j);
  // The optimum's --set lines name its variables and its ballast.
  const std::string sets = j["sets"].dump();
  EXPECT_NE(sets.find("mission.yoyo.pitch_deg="), std::string::npos) << sets;
  EXPECT_NE(sets.find("vehicle.ballast.mass_kg="), std::string::npos) << sets;
}

TEST(CliOptimize, InfeasibleProblemNamesItsConstraintAndExits1) {
  const fs::path run = opt_cli_write("infeasible.yaml", kOptBase + R"(optimize:
  variables: [{key: mission.yoyo.pitch_deg, min: 20, max: 45}]
  objective: {maximize: range_km}
  current_speed_kn: 0.5
  constraints: {min_speed_made_good_kn: 3.0}
  search: {samples: 3, local_starts: 1, local_evaluations: 4}
)");
  const fs::path out = opt_cli_scratch("infeasible-out");
  const CliResult r =
      run_glidekit("optimize '" + run.string() + "' --jobs 2 --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("infeasible: no candidate meets: min_speed_made_good"), std::string::npos)
      << r.out;
  // Only the unmet one is named; the mass (no limit given) and the trim hold.
  EXPECT_EQ(r.out.find("moving_mass_trims"), std::string::npos) << r.out;
  const CliResult js =
      run_glidekit("optimize '" + run.string() + "' --json --jobs 1 --out '" + out.string() + "'");
  EXPECT_EQ(js.exit_code, 1);
  const nlohmann::json j = nlohmann::json::parse(js.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_NE(j["infeasible_reason"].get<std::string>().find("min_speed_made_good"),
            std::string::npos);
  EXPECT_FALSE(j["verified"]["ran"].get<bool>());
}

// A feasible problem whose optimum the 6-DOF does not fly, with no fallbacks: exit 1, the
// optimum's own broach as the reason; with fallbacks the best design that flies, and each
// rejected one listed with its reason.
TEST(CliOptimize, AnOptimumTheSixDofDoesNotFlyExits1OrFallsBack) {
  const std::string section = R"(optimize:
  variables: [{key: vehicle.buoyancy_engine.range_m3, min: 0.0004, max: 0.0024}]
  objective: {maximize: horizontal_speed_m_s}
  search: {seed: 3, samples: 4, local_starts: 1, local_evaluations: 8}
  constraints: {engine_reverses: false}
)";
  const fs::path none =
      opt_cli_write("none.yaml", kOptBase + section + "  verify: {fallbacks: 0}\n");
  const fs::path out = opt_cli_scratch("none-out");
  const CliResult r =
      run_glidekit("optimize '" + none.string() + "' --jobs 2 --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("steady optimum (the 6-DOF flies none tried)"), std::string::npos) << r.out;
  // The history carries each candidate's inflection margin (the constraint is off here, so
  // the column is there and empty).
  const std::string history = slurp(out / "history.csv");
  EXPECT_NE(history.substr(0, history.find('\n')).find(",shallow_inflection_margin_m,"),
            std::string::npos);
  EXPECT_NE(r.out.find("6-DOF verification failed for all 1 designs flown; the optimum's flight: "
                       "broached the surface"),
            std::string::npos)
      << r.out;
  const fs::path some =
      opt_cli_write("some.yaml", kOptBase + section + "  verify: {fallbacks: 6}\n");
  const CliResult f =
      run_glidekit("optimize '" + some.string() + "' --json --jobs 2 --out '" + out.string() + "'");
  EXPECT_EQ(f.exit_code, 0) << f.err << f.out;
  const nlohmann::json j = nlohmann::json::parse(f.out);
  EXPECT_TRUE(j["verified"]["ok"].get<bool>());
  ASSERT_GE(j["verified"]["rejected"].size(), 1u);
  for (const auto& q : j["verified"]["rejected"]) {
    EXPECT_NE(q["reason"].get<std::string>().find("broached"), std::string::npos) << q;
    EXPECT_GT(q["variables"]["vehicle.buoyancy_engine.range_m3"].get<double>(),
              j["variables"]["vehicle.buoyancy_engine.range_m3"]["value"].get<double>());
  }
}

TEST(CliOptimize, SameSeedSameOutputForOneAndTwoJobs) {
  const std::string section = R"(optimize:
  variables:
    - {key: mission.yoyo.pitch_deg, min: 15, max: 50}
    - {key: vehicle.buoyancy_engine.range_m3, min: 0.0003, max: 0.0009}
  objective: {maximize: endurance_days}
  search: {seed: SEED, samples: 4, local_starts: 2, local_evaluations: 4}
  verify: {enabled: false}
  pareto:
    samples: 8
    fronts: [{name: e-u, x: horizontal_speed_m_s, y: endurance_days}]
)";
  const auto with_seed = [&](const std::string& seed) {
    std::string s = section;
    s.replace(s.find("SEED"), 4, seed);
    return kOptBase + s;
  };
  const fs::path run = opt_cli_write("seed.yaml", with_seed("5"));
  const fs::path one = opt_cli_scratch("one"), two = opt_cli_scratch("two");
  const CliResult r1 =
      run_glidekit("optimize '" + run.string() + "' --jobs 1 --out '" + one.string() + "'");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const CliResult r2 =
      run_glidekit("optimize '" + run.string() + "' --jobs 2 --out '" + two.string() + "'");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  for (const char* f : {"history.csv", "pareto-e-u.csv"})
    EXPECT_EQ(slurp(one / f), slurp(two / f)) << f;
  // optimum.json names its folder; apart from that it is the same.
  nlohmann::json j1 = nlohmann::json::parse(slurp(one / "optimum.json"));
  nlohmann::json j2 = nlohmann::json::parse(slurp(two / "optimum.json"));
  j1.erase("output");
  j2.erase("output");
  EXPECT_EQ(j1, j2);
  // The human output too, but for the folder it names.
  const auto without_dir = [](std::string s, const std::string& dir) {
    for (std::size_t p; (p = s.find(dir)) != std::string::npos;) s.erase(p, dir.size());
    return s;
  };
  EXPECT_EQ(without_dir(r1.out, one.string()), without_dir(r2.out, two.string()));
  // Another seed samples other points.
  const fs::path run6 = opt_cli_write("seed6.yaml", with_seed("6"));
  const fs::path six = opt_cli_scratch("six");
  const CliResult r6 =
      run_glidekit("optimize '" + run6.string() + "' --jobs 2 --out '" + six.string() + "'");
  ASSERT_EQ(r6.exit_code, 0) << r6.err;
  EXPECT_NE(slurp(one / "history.csv"), slurp(six / "history.csv"));
}
#endif

}  // namespace
}  // namespace glidekit::testing
