// Monte Carlo over missions (issue 18 item 1): each sample flies the run's waypoints
// (mission::run_mission); the summary's probability of arrival, per waypoint, by a deadline, and
// the arrival-time percentiles. Short missions (2 km legs, an hour or two of flight each).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "glidekit/core/error.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/utc_time.hpp"
#include "glidekit/study/montecarlo.hpp"

namespace glidekit::study {
namespace {

namespace fs = std::filesystem;

// east-sea-60kg in east-sea-summer, 10-200 m at 35 deg (about 0.47 m/s through the water),
// a current of uncertain speed from `direction_deg`, and `waypoints` (mission keys).
std::string mission_run(double direction_deg, double speed_min, double speed_max,
                        const std::string& mission_keys) {
  return fmt::format(
      "vehicle: {{builtin: east-sea-60kg}}\n"
      "ocean: {{builtin: east-sea-summer, latitude_deg: 37.5, longitude_deg: 130.9,\n"
      "        current: {{type: uniform, speed_m_s: 0.1, direction_deg: {}}}}}\n"
      "mission:\n"
      "  yoyo: {{climb_depth_m: 10, dive_depth_m: 200, pitch_deg: 35}}\n"
      "  start_utc: 2026-06-01T00:00:00Z\n"
      "  surface_every_h: 0.5\n"
      "{}"
      "montecarlo:\n"
      "  samples: 4\n"
      "  seed: 3\n"
      "  inputs:\n"
      "    ocean.current.speed_m_s: {{distribution: uniform, min: {}, max: {}}}\n",
      direction_deg, mission_keys, speed_min, speed_max);
}

class MonteCarloMission : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("glidekit-mc-mission-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text) const {
    const fs::path p = dir_ / "run.yaml";
    std::ofstream(p) << text;
    return p;
  }
  static MonteCarloSpec spec_of(const fs::path& run) {
    const io::RunTree t = io::load_run(run);
    cfg::Reader r(*t.root().find("montecarlo"), "montecarlo", t.log());
    return read_montecarlo_section(r);
  }
  SweepResult run(const fs::path& run_file, const MonteCarloSpec& s, unsigned jobs) const {
    SweepOptions o;
    o.run_file = run_file;
    o.axes = input_axes(s);
    o.cases = draw_cases(s);
    o.jobs = jobs;
    o.journal = dir_ / ("mc.csv.journal" + std::to_string(jobs));
    o.progress = false;
    o.settings = {{"seed", s.seed}, {"samples", s.samples}, {"evaluation", "mission"}};
    return run_sweep(o, montecarlo_evaluator(Evaluator::mission));
  }
  static ArrivalQuestion question(const mission::MissionParams& p,
                                  std::optional<double> by = std::nullopt) {
    ArrivalQuestion q;
    for (const auto& w : p.waypoints) q.waypoint_names.push_back(w.name);
    q.start_unix_s = p.start_unix_s;
    q.arrive_by_unix_s = by;
    return q;
  }
  fs::path dir_;
};

TEST_F(MonteCarloMission, SureArrivalHasProbabilityOneOrderedPercentilesAndADeadline) {
  // A 2 km leg east with a weak current from the north (0-0.25 m/s): every sample arrives.
  const fs::path f = write(
      mission_run(180, 0.0, 0.25, "  waypoints: [{name: E2, x_m: 2000, y_m: 0, radius_m: 300}]\n"));
  const MonteCarloSpec s = spec_of(f);
  io::SimOverrides ov;
  ov.cycles = 1;
  const mission::MissionParams p = check_inputs(s, f, {}, ov);
  ASSERT_EQ(p.waypoints.size(), 1u);
  const SweepResult one = run(f, s, 1), two = run(f, s, 2);
  const std::string csv = montecarlo_csv(one);
  EXPECT_EQ(csv, montecarlo_csv(two));  // whatever the threads
  for (const char* col : {"arrival_elapsed_h", "arrival_utc", "arrival_energy_j", "reached_all",
                          "waypoint_1_reached", "waypoint_1_elapsed_h", "mission_end"})
    EXPECT_NE(csv.find(col), std::string::npos) << col << "\n" << csv;
  std::vector<double> t;
  for (const auto& c : one.results) {
    ASSERT_TRUE(c.feasible) << c.reason;
    EXPECT_TRUE(c.metrics.at("reached_all").get<bool>()) << c.metrics.dump();
    t.push_back(c.metrics.at("arrival_elapsed_h").get<double>());
    // The glider makes 0.3-0.5 m/s over ground: 2 km less the radius in one to three hours.
    EXPECT_GT(t.back(), 0.8);
    EXPECT_LT(t.back(), 3.0);
    EXPECT_EQ(c.metrics.at("arrival_utc").get<std::string>().substr(0, 11), "2026-06-01T");
    EXPECT_GT(c.metrics.at("arrival_energy_j").get<double>(), 0.0);
  }
  const nlohmann::json a = summarize(one, Evaluator::mission, question(p)).at("arrival");
  EXPECT_EQ(a.at("n"), 4);
  EXPECT_EQ(a.at("reached"), 4);
  EXPECT_DOUBLE_EQ(a.at("probability").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(a.at("waypoints").at(0).at("probability").get<double>(), 1.0);
  EXPECT_EQ(a.at("waypoints").at(0).at("name"), "E2");
  const auto& el = a.at("elapsed_h");
  const double p5 = el.at("p5").get<double>(), p50 = el.at("p50").get<double>(),
               p95 = el.at("p95").get<double>();
  EXPECT_LE(p5, p50);
  EXPECT_LE(p50, p95);
  EXPECT_LT(p5, p95);  // the currents differ, so do the arrivals
  EXPECT_DOUBLE_EQ(p50, percentile(t, 50));
  EXPECT_EQ(a.at("utc").at("p50"), io::format_utc_time(*p.start_unix_s + std::round(p50 * 3600.0)));
  // Deadlines: before every arrival, between them, after all.
  const double start = *p.start_unix_s;
  const auto by = [&](double hours) {
    return summarize(one, Evaluator::mission, question(p, start + hours * 3600.0))
        .at("arrival")
        .at("probability_by_deadline")
        .get<double>();
  };
  EXPECT_DOUBLE_EQ(by(0.5), 0.0);
  EXPECT_DOUBLE_EQ(by(10.0), 1.0);
  std::size_t before_median = 0;
  for (double x : t) before_median += x <= p50 ? 1 : 0;
  EXPECT_DOUBLE_EQ(by(p50), static_cast<double>(before_median) / 4.0);
  EXPECT_GT(by(p50), 0.0);
  EXPECT_LT(by(p50), 1.0);
}

TEST_F(MonteCarloMission, UnreachableWaypointHasProbabilityZero) {
  // Against a current flowing west at 0.75-0.85 m/s (faster than the glider): no sample
  // arrives; the missions end by the no-progress abort and are feasible samples, not failures.
  const fs::path f = write(mission_run(270, 0.75, 0.85,
                                       "  abort_no_progress_surfacings: 2\n"
                                       "  waypoints: [{name: E3, x_m: 3000, y_m: 0}]\n"));
  const MonteCarloSpec s = spec_of(f);
  io::SimOverrides ov;
  ov.cycles = 1;
  const mission::MissionParams p = check_inputs(s, f, {}, ov);
  const SweepResult r = run(f, s, 2);
  for (const auto& c : r.results) {
    EXPECT_TRUE(c.feasible) << c.reason;
    EXPECT_FALSE(c.metrics.at("reached_all").get<bool>());
    EXPECT_TRUE(c.metrics.at("arrival_elapsed_h").is_null());
    EXPECT_NE(c.metrics.at("mission_end").get<std::string>().find("no progress"),
              std::string::npos);
  }
  const nlohmann::json a = summarize(r, Evaluator::mission, question(p)).at("arrival");
  EXPECT_EQ(a.at("n"), 4);
  EXPECT_EQ(a.at("reached"), 0);
  EXPECT_DOUBLE_EQ(a.at("probability").get<double>(), 0.0);
  EXPECT_EQ(a.at("elapsed_h").at("n"), 0);
  EXPECT_FALSE(a.at("elapsed_h").contains("p50"));
  // Wilson's interval at 0 of 4: [0, z^2 / (n + z^2)].
  const double z = 1.959963984540054;
  EXPECT_DOUBLE_EQ(a.at("probability_ci95").at(0).get<double>(), 0.0);
  EXPECT_NEAR(a.at("probability_ci95").at(1).get<double>(), z * z / (4 + z * z), 1e-12);
}

TEST_F(MonteCarloMission, PerWaypointProbabilities) {
  // The first waypoint 2 km east is reached; the second, 100 km further, not within the
  // mission's time limit (0.15 days).
  const fs::path f =
      write(mission_run(180, 0.0, 0.1,
                        "  max_mission_days: 0.15\n"
                        "  waypoints: [{name: near, x_m: 2000, y_m: 0, radius_m: 300},\n"
                        "              {name: far, x_m: 102000, y_m: 0}]\n"));
  MonteCarloSpec s = spec_of(f);
  s.samples = 2;
  io::SimOverrides ov;
  ov.cycles = 1;
  const mission::MissionParams p = check_inputs(s, f, {}, ov);
  const SweepResult r = run(f, s, 2);
  for (const auto& c : r.results) {
    EXPECT_TRUE(c.metrics.at("waypoint_1_reached").get<bool>()) << c.metrics.dump();
    EXPECT_FALSE(c.metrics.at("waypoint_2_reached").get<bool>());
    EXPECT_TRUE(c.metrics.at("waypoint_1_elapsed_h").is_number());
    EXPECT_TRUE(c.metrics.at("waypoint_2_elapsed_h").is_null());
    EXPECT_EQ(c.metrics.at("waypoints_reached"), 1);
  }
  const nlohmann::json a = summarize(r, Evaluator::mission, question(p)).at("arrival");
  EXPECT_DOUBLE_EQ(a.at("probability").get<double>(), 0.0);
  ASSERT_EQ(a.at("waypoints").size(), 2u);
  EXPECT_EQ(a.at("waypoints").at(0).at("name"), "near");
  EXPECT_DOUBLE_EQ(a.at("waypoints").at(0).at("probability").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(a.at("waypoints").at(1).at("probability").get<double>(), 0.0);
}

TEST(MonteCarloWilson, KnownIntervals) {
  // Wilson (1927): 5 of 10 -> [0.2366, 0.7634]; 10 of 10 -> [0.7225, 1]; n = 0: no information.
  const auto [lo, hi] = wilson_interval(5, 10);
  EXPECT_NEAR(lo, 0.236593, 1e-6);
  EXPECT_NEAR(hi, 0.763407, 1e-6);
  const auto [lo10, hi10] = wilson_interval(10, 10);
  EXPECT_NEAR(lo10, 0.722467, 1e-6);
  EXPECT_DOUBLE_EQ(hi10, 1.0);
  const auto [lo0, hi0] = wilson_interval(0, 0);
  EXPECT_EQ(lo0, 0.0);
  EXPECT_EQ(hi0, 1.0);
}

TEST(MonteCarloSection, ArriveByAndTheMissionEvaluator) {
  const io::RunTree t = io::load_run_text(
      "montecarlo:\n  evaluator: mission\n  arrive_by_utc: 2026-06-05T18:00:00Z\n"
      "  inputs: {vehicle.mass_kg: {distribution: normal, mean: 60, std: 1}}\n",
      "mc.yaml");
  cfg::Reader r(*t.root().find("montecarlo"), "montecarlo", t.log());
  const MonteCarloSpec s = read_montecarlo_section(r);
  EXPECT_EQ(s.evaluator, Evaluator::mission);
  EXPECT_TRUE(s.evaluator_given);
  ASSERT_TRUE(s.arrive_by_unix_s);
  EXPECT_EQ(io::format_utc_time(*s.arrive_by_unix_s), "2026-06-05T18:00:00Z");
  const io::RunTree bad = io::load_run_text(
      "montecarlo:\n  arrive_by_utc: friday\n"
      "  inputs: {vehicle.mass_kg: {distribution: normal, mean: 60, std: 1}}\n",
      "mc.yaml");
  cfg::Reader rb(*bad.root().find("montecarlo"), "montecarlo", bad.log());
  try {
    (void)read_montecarlo_section(rb);
    ADD_FAILURE() << "no error for arrive_by_utc: friday";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mc.yaml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("montecarlo.arrive_by_utc"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace glidekit::study
