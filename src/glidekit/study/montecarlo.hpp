// Monte Carlo: many runs of one configuration with uncertain inputs drawn from distributions.
//
// (base run, montecarlo: section, seed) => samples; sample i sets each input's key to a value
// drawn from its distribution with `--set key=value` (the sweep's key-path mechanism), so a
// sample is a case of study::run_sweep with its journal, --resume, threads and MPI ranks.
//
// Draws are counter-based: input k of sample i is the inverse CDF of one uniform number,
// u = Philox4x32-10(counter = (i, k, 0), key = seed) [Salmon11], a pure function of (seed,
// sample, input); no generator is shared in draw order, so a sample is the same whatever the
// threads or ranks that evaluate it, and whichever samples ran before it.
//
// Percentiles over the feasible samples: linear interpolation between order statistics,
// Hyndman and Fan's definition 7 (numpy's default) [HF96].
//
// Missions: with the `mission` evaluator (the default when the run has mission.waypoints) a
// sample flies the whole mission as `glidekit plan` does (mission::run_mission), and the
// summary gives the probability of arrival (all waypoints, and each), the percentiles of the
// arrival time over the samples that arrived, and the probability of arriving by a deadline
// (montecarlo.arrive_by_utc), each probability with its Wilson score interval [Wilson27].
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/core/config.hpp"
#include "glidekit/io/sim_config.hpp"
#include "glidekit/mission/mission.hpp"
#include "glidekit/study/sweep.hpp"

namespace glidekit::study {

/// Philox4x32-10 [Salmon11 sec. 4.2]: the 10-round bijection of a 128-bit counter under a 64-bit
/// key (Random123's philox4x32 with its default round count).
std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> counter,
                                           std::array<std::uint32_t, 2> key) noexcept;

/// A uniform number in the open interval (0, 1) for (seed, sample, input): 53 bits of the first
/// two Philox words.
double uniform_open01(std::uint64_t seed, std::uint64_t sample, std::uint32_t input) noexcept;

enum class Distribution { normal, uniform, lognormal, truncated_normal, members };

/// One uncertain input: a key of the run (`vehicle.mass_kg`) and its distribution. The
/// parameters are in the key's own unit (lognormal's sigma is of ln x, dimensionless).
struct MonteCarloInput {
  std::string key;
  Distribution distribution = Distribution::normal;
  double mean = 0, std = 0;                               // normal, truncated_normal
  double min = -std::numeric_limits<double>::infinity();  // uniform, truncated_normal
  double max = std::numeric_limits<double>::infinity();
  double median = 0, sigma = 0;      // lognormal: x = median exp(sigma z)
  std::vector<std::string> members;  // members: each chosen with probability 1/n
  cfg::Mark mark;                    // where the input was written, for errors
};

/// The value of `in` at the uniform number u in (0, 1) (its inverse CDF). Numbers: double.
double quantile(const MonteCarloInput& in, double u);
/// The `--set` text of input `index` of sample `sample` (numbers in shortest round-trip form;
/// members as written, file paths resolved against the run file's folder).
std::string draw(const MonteCarloInput& in, std::uint64_t seed, std::uint64_t sample,
                 std::uint32_t index);

/// steady: steady glides; simulate: a yo-yo flight (6-DOF); mission: the run's mission flown
/// waypoint by waypoint (6-DOF, mission::run_mission).
enum class Evaluator { steady, simulate, mission };

struct MonteCarloSpec {
  std::vector<MonteCarloInput> inputs;
  std::uint64_t samples = 100;
  std::uint64_t seed = 1;
  Evaluator evaluator = Evaluator::simulate;
  bool evaluator_given = false;  // `evaluator:` written (else: mission when the run has waypoints)
  /// `arrive_by_utc`: the deadline of "how likely is arrival by then?" (seconds since 1970).
  std::optional<double> arrive_by_unix_s;
  cfg::Mark arrive_by_mark;  // where it was written, for errors
};

/// The `montecarlo:` section: {samples, seed, evaluator, arrive_by_utc, inputs: {KEY:
/// {distribution: ...}}}.
/// Bad values are InputError naming file:line and the key. An absent section reads as empty
/// (no inputs), so that `glidekit config --keys` lists the section's keys.
MonteCarloSpec read_montecarlo_section(cfg::Reader& r);

/// The samples as sweep cases: case i's values are the drawn `--set` texts, one per input.
std::vector<SweepCase> draw_cases(const MonteCarloSpec& spec);
/// The inputs as sweep axes (key only; the values are the cases').
std::vector<SweepAxis> input_axes(const MonteCarloSpec& spec);

/// One sample flown as a mission (mission::run_mission on the run's model and mission keys, as
/// `glidekit plan` flies it). Metrics: `reached_all`, `waypoints_reached`, `mission_end` (why
/// the mission ended), `mission_elapsed_h`, `energy_used_j`, `battery_left_j`, `dives`; the
/// arrival at the last waypoint `arrival_elapsed_h`, `arrival_utc` (with mission.start_utc),
/// `arrival_energy_j` (null when not reached); per waypoint K (1-based) `waypoint_K_reached`
/// and `waypoint_K_elapsed_h`. A flight that left its envelope is infeasible (its end's words);
/// a mission that ends short of a waypoint (battery reserve, no progress, time limit) is a
/// feasible sample that did not arrive. InputError when the run has no mission.waypoints.
CaseResult mission_case(const io::RunTree& run);

/// The sample evaluator. simulate: the 6-DOF flight's summary (study::simulation_case) plus
/// `energy_per_km_j` (study::endurance's energy per km over ground; absent without a completed
/// cycle); steady: study::steady_case; mission: study::mission_case (no overrides).
CaseEvaluator montecarlo_evaluator(Evaluator e, const io::SimOverrides& overrides = {});

/// Checks, before any sample runs, that the run accepts each input: the base run with every
/// input at its distribution's centre (mean, mid-range, median, first member) is read as the
/// evaluator reads it; an InputError names the inputs' file:line and the run's message.
/// Returns that run's mission keys (its waypoints and start_utc: what the arrival summary
/// names and dates).
mission::MissionParams check_inputs(const MonteCarloSpec& spec,
                                    const std::optional<std::filesystem::path>& run_file,
                                    const std::vector<std::string>& sets,
                                    const io::SimOverrides& overrides = {});

/// What the arrival summary needs of the mission: its waypoints' names, its start (UTC, to date
/// the percentiles) and the deadline (montecarlo.arrive_by_utc), when given.
struct ArrivalQuestion {
  std::vector<std::string> waypoint_names;
  std::optional<double> start_unix_s;
  std::optional<double> arrive_by_unix_s;
};

/// Wilson's score interval [Wilson27] of a proportion k / n at the 95 % level (z = 1.959964):
/// {low, high}, inside [0, 1] even at k = 0 or k = n (where the normal approximation is not).
std::pair<double, double> wilson_interval(std::size_t k, std::size_t n);

/// Percentile p (0-100) of `values` (any order, non-empty): Hyndman-Fan definition 7 [HF96].
double percentile(std::vector<double> values, double p);

/// What the summary reports, per evaluator: the metric (a column of the sweep table) and a
/// label. simulate: endurance, range, energy per km, speed; steady: speeds and glide angle.
std::vector<std::pair<std::string, std::string>> summary_metrics(Evaluator e);

/// The percentiles (5, 50, 95) of each summary metric over the feasible samples, with the
/// count and the feasible fraction: {"samples", "feasible", "feasible_fraction",
/// "percentiles": {metric: {"p5", "p50", "p95", "mean", "std", "n"}}}. With the mission
/// evaluator also "arrival": over the samples whose configuration the run accepted ("n"; a
/// flight that left its envelope did not arrive): "reached", "probability", "probability_ci95"
/// (all waypoints), "waypoints": [{"name", "reached", "probability", "probability_ci95"}],
/// "elapsed_h" {"p5", "p50", "p95", "n"} over the samples that arrived, "utc" (the same
/// percentiles as UTC, with a start_utc), and with a deadline "arrive_by_utc",
/// "reached_by_deadline", "probability_by_deadline", "probability_by_deadline_ci95".
nlohmann::json summarize(const SweepResult& r, Evaluator e, const ArrivalQuestion& arrival = {});

/// The per-sample table: `sample`, the inputs (their keys, which carry their units), `feasible`,
/// `reason`, then the metrics (as study::to_csv).
std::string montecarlo_csv(const SweepResult& r);

}  // namespace glidekit::study
