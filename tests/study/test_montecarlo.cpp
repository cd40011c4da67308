// Monte Carlo: the counter-based draws, the distributions, percentiles, the section reader and
// samples run as sweep cases.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <set>

#include "glidekit/core/error.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/study/montecarlo.hpp"

namespace glidekit::study {
namespace {

namespace fs = std::filesystem;

// Random123's known-answer vectors for philox4x32_10 (kat_vectors): counter, key, output.
TEST(Philox, KnownAnswers) {
  using A4 = std::array<std::uint32_t, 4>;
  EXPECT_EQ(philox4x32_10({0, 0, 0, 0}, {0, 0}),
            (A4{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}));
  EXPECT_EQ(philox4x32_10({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu},
                          {0xffffffffu, 0xffffffffu}),
            (A4{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}));
  EXPECT_EQ(philox4x32_10({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u},
                          {0xa4093822u, 0x299f31d0u}),
            (A4{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}));
}

TEST(Philox, UniformIsOpenAndKeyedBySeedSampleAndInput) {
  std::set<double> seen;
  for (std::uint64_t s = 0; s < 3; ++s)
    for (std::uint64_t i = 0; i < 50; ++i)
      for (std::uint32_t k = 0; k < 3; ++k) {
        const double u = uniform_open01(s, i, k);
        EXPECT_GT(u, 0.0);
        EXPECT_LT(u, 1.0);
        seen.insert(u);
      }
  EXPECT_EQ(seen.size(), 3u * 50u * 3u);  // no two (seed, sample, input) share a number
  EXPECT_EQ(uniform_open01(7, 1ull << 40, 2), uniform_open01(7, 1ull << 40, 2));
  EXPECT_NE(uniform_open01(7, 1ull << 40, 2), uniform_open01(7, 0, 2));  // the high sample word
}

double mean_of(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  return m / static_cast<double>(v.size());
}
double std_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// The sample mean of n normal draws is within 4 standard errors sigma/sqrt(n) of the mean, the
// sample std within 4 sigma/sqrt(2n) of sigma (a false alarm about once in 16000 seeds; the
// seed is fixed, so the test is deterministic).
TEST(MonteCarloDraws, NormalMeanAndStdWithinStatisticalBounds) {
  MonteCarloInput in;
  in.distribution = Distribution::normal;
  in.mean = 60.0;
  in.std = 0.25;
  const std::size_t n = 20000;
  std::vector<double> x;
  for (std::size_t i = 0; i < n; ++i) x.push_back(std::stod(draw(in, 42, i, 3)));
  const double se = in.std / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(mean_of(x), in.mean, 4 * se);
  EXPECT_NEAR(std_of(x), in.std, 4 * in.std / std::sqrt(2.0 * static_cast<double>(n)));
  // And its tails: about 5 % beyond 1.96 sigma (binomial sd sqrt(0.05 0.95 / n) = 0.0015).
  std::size_t out = 0;
  for (double v : x) out += std::abs(v - in.mean) > 1.959964 * in.std ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(out) / static_cast<double>(n), 0.05, 4 * 0.00154);
}

TEST(MonteCarloDraws, UniformLognormalTruncatedAndMembers) {
  const std::size_t n = 4000;
  MonteCarloInput u;
  u.distribution = Distribution::uniform;
  u.min = 2;
  u.max = 5;
  MonteCarloInput ln;
  ln.distribution = Distribution::lognormal;
  ln.median = 0.0006;
  ln.sigma = 0.2;
  MonteCarloInput tn;
  tn.distribution = Distribution::truncated_normal;
  tn.mean = 0;
  tn.std = 1;
  tn.min = -0.5;
  tn.max = 2;
  MonteCarloInput m;
  m.distribution = Distribution::members;
  m.members = {"a", "b", "c"};
  std::vector<double> xu, xln, xtn;
  std::map<std::string, int> counts;
  for (std::size_t i = 0; i < n; ++i) {
    xu.push_back(quantile(u, uniform_open01(1, i, 0)));
    xln.push_back(std::log(quantile(ln, uniform_open01(1, i, 1))));
    xtn.push_back(quantile(tn, uniform_open01(1, i, 2)));
    ++counts[draw(m, 1, i, 3)];
  }
  for (double x : xu) {
    EXPECT_GE(x, 2.0);
    EXPECT_LE(x, 5.0);
  }
  EXPECT_NEAR(mean_of(xu), 3.5, 4 * 3.0 / std::sqrt(12.0 * n));
  EXPECT_NEAR(mean_of(xln), std::log(0.0006), 4 * 0.2 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(std_of(xln), 0.2, 4 * 0.2 / std::sqrt(2.0 * n));
  for (double x : xtn) {
    EXPECT_GE(x, -0.5);
    EXPECT_LE(x, 2.0);
  }
  // Mean of N(0,1) truncated to [a, b]: (phi(a) - phi(b)) / (Phi(b) - Phi(a)) = 0.4400 for
  // [-0.5, 2]; its std is 0.5466 (Johnson, Kotz and Balakrishnan's moments of the truncated
  // normal), so 4 standard errors are 0.035.
  const auto phi = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); };
  const auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double expect = (phi(-0.5) - phi(2.0)) / (Phi(2.0) - Phi(-0.5));
  EXPECT_NEAR(mean_of(xtn), expect, 4 * 0.55 / std::sqrt(static_cast<double>(n)));
  ASSERT_EQ(counts.size(), 3u);
  for (const auto& [k, c] : counts) EXPECT_NEAR(c, n / 3.0, 4 * std::sqrt(n * 2.0 / 9.0)) << k;
}

// Known sets (numpy.percentile's default, linear, gives the same numbers).
TEST(MonteCarloPercentiles, HyndmanFanSevenOnKnownSets) {
  const std::vector<double> ten = {7, 3, 10, 1, 5, 2, 9, 4, 8, 6};  // 1..10, shuffled
  EXPECT_DOUBLE_EQ(percentile(ten, 5), 1.45);
  EXPECT_DOUBLE_EQ(percentile(ten, 50), 5.5);
  EXPECT_DOUBLE_EQ(percentile(ten, 95), 9.55);
  EXPECT_DOUBLE_EQ(percentile(ten, 0), 1);
  EXPECT_DOUBLE_EQ(percentile(ten, 100), 10);
  EXPECT_DOUBLE_EQ(percentile({4.0}, 95), 4.0);
  EXPECT_DOUBLE_EQ(percentile({0, 100}, 5), 5.0);
  const std::vector<double> five = {15, 20, 35, 40, 50};
  EXPECT_DOUBLE_EQ(percentile(five, 50), 35);
  EXPECT_DOUBLE_EQ(percentile(five, 95), 48);
}

class MonteCarloRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("glidekit-mc-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    run_ = dir_ / "run.yaml";
    std::ofstream(run_) << "mission:\n  a: 1\n  b: 10\n"
                           "montecarlo:\n  samples: 24\n  seed: 5\n  evaluator: steady\n"
                           "  inputs:\n"
                           "    mission.a: {distribution: normal, mean: 2, std: 0.5}\n"
                           "    mission.b: {distribution: uniform, min: 10, max: 20}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  MonteCarloSpec spec() const {
    const io::RunTree t = io::load_run(run_);
    cfg::Reader r(*t.root().find("montecarlo"), "montecarlo", t.log());
    return read_montecarlo_section(r);
  }
  SweepResult run(const MonteCarloSpec& s, unsigned jobs) const {
    SweepOptions o;
    o.run_file = run_;
    o.axes = input_axes(s);
    o.cases = draw_cases(s);
    o.jobs = jobs;
    o.journal = dir_ / ("mc.csv.journal" + std::to_string(jobs));
    o.progress = false;
    o.settings = {{"seed", s.seed}, {"samples", s.samples}};
    return run_sweep(o, evaluate);
  }
  static CaseResult evaluate(const io::RunTree& run) {
    cfg::Reader m = run.section("mission");
    const double a = m.number("a"), b = m.number("b");
    CaseResult r;
    r.metrics = {{"horizontal_speed_m_s", a * b}};
    // Finish in a scrambled order under threads.
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int>(50 * b) % 700));
    return r;
  }
  fs::path dir_, run_;
};

TEST_F(MonteCarloRun, SectionReadAndDrawsAreAPureFunctionOfSeedSampleInput) {
  const MonteCarloSpec s = spec();
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.samples, 24u);
  EXPECT_EQ(s.seed, 5u);
  EXPECT_EQ(s.evaluator, Evaluator::steady);
  EXPECT_EQ(s.inputs[1].key, "mission.b");
  const auto cases = draw_cases(s);
  // Sample 17 of 24 is sample 17 of 20: no generator shared in draw order.
  MonteCarloSpec fewer = s;
  fewer.samples = 20;
  EXPECT_EQ(draw_cases(fewer)[17].values, cases[17].values);
  // Another seed, other rows.
  MonteCarloSpec other = s;
  other.seed = 6;
  const auto again = draw_cases(other);
  std::size_t same = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) same += again[i].values == cases[i].values;
  EXPECT_EQ(same, 0u);
}

TEST_F(MonteCarloRun, SameSeedSameRowsWhateverTheThreads) {
  const MonteCarloSpec s = spec();
  const std::string one = montecarlo_csv(run(s, 1));
  const std::string three = montecarlo_csv(run(s, 3));
  EXPECT_EQ(one, three);
  EXPECT_EQ(one.substr(0, one.find('\n')),
            "sample,mission.a,mission.b,feasible,reason,horizontal_speed_m_s");
  MonteCarloSpec other = s;
  other.seed = 99;
  EXPECT_NE(montecarlo_csv(run(other, 1)), one);
  // Rows are the samples in order, each with its drawn inputs.
  const auto cases = draw_cases(s);
  const std::string row7 = "\n7," + cases[7].values[0] + "," + cases[7].values[1] + ",true,,";
  EXPECT_NE(one.find(row7), std::string::npos) << one;
}

TEST_F(MonteCarloRun, SummaryPercentilesOfTheFeasibleSamples) {
  const MonteCarloSpec s = spec();
  const SweepResult r = run(s, 2);
  const nlohmann::json j = summarize(r, Evaluator::steady);
  EXPECT_EQ(j.at("samples"), 24);
  EXPECT_EQ(j.at("feasible"), 24);
  std::vector<double> v;
  for (const auto& c : r.results) v.push_back(c.metrics.at("horizontal_speed_m_s").get<double>());
  const auto& p = j.at("percentiles").at("horizontal_speed_m_s");
  EXPECT_DOUBLE_EQ(p.at("p5").get<double>(), percentile(v, 5));
  EXPECT_DOUBLE_EQ(p.at("p95").get<double>(), percentile(v, 95));
  EXPECT_LT(p.at("p5").get<double>(), p.at("p50").get<double>());
  EXPECT_EQ(j.at("percentiles").at("vertical_speed_m_s").at("n"), 0);
}

TEST_F(MonteCarloRun, BadSectionsNameFileLineAndKey) {
  const auto error_of = [this](const std::string& inputs) -> std::string {
    std::ofstream(run_) << "montecarlo:\n  inputs:\n" << inputs;
    try {
      (void)spec();
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(
      error_of("    vehicle.mass_kg: {distribution: normal, mean: 60, std: -1}\n").find(":3:"),
      std::string::npos);
  EXPECT_NE(error_of("    vehicle.mass_kg: {distribution: normal, mean: 60, std: -1}\n")
                .find("montecarlo.inputs.vehicle.mass_kg.std"),
            std::string::npos);
  EXPECT_NE(error_of("    vehicle.mass_kg: {distribution: gaussian, mean: 60}\n")
                .find("montecarlo.inputs.vehicle.mass_kg.distribution"),
            std::string::npos);
  EXPECT_NE(error_of("    vehicle.mass_kg: {distribution: uniform, min: 3, max: 2}\n")
                .find("montecarlo.inputs.vehicle.mass_kg.max"),
            std::string::npos);
  EXPECT_NE(error_of("    vehicle.mass_kg: {distribution: normal, mean: 60, std: 1, sd: 2}\n")
                .find("montecarlo.inputs.vehicle.mass_kg.sd"),
            std::string::npos);
  EXPECT_NE(error_of("    ocean.profile.builtin: {distribution: members, members: []}\n")
                .find("montecarlo.inputs.ocean.profile.builtin.members"),
            std::string::npos);
  EXPECT_NE(error_of("    mass_kg: {distribution: normal, mean: 60, std: 1}\n").find(":3:"),
            std::string::npos);
}

}  // namespace
}  // namespace glidekit::study
