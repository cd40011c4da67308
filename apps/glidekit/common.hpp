// Options and helpers shared by subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "glidekit/io/run_file.hpp"

namespace glidekit::cli {

/// `[RUN.yaml] --set KEY=VALUE... --json`, the options of every run-based subcommand.
struct RunOptions {
  std::string run_file;
  std::vector<std::string> sets;
  bool json = false;
};
void add_run_options(CLI::App& sub, RunOptions& opts);
/// Only --json (for subcommands without a run file).
void add_json_flag(CLI::App& sub, bool& json);
/// Load the run named by the options (the built-in default run when none).
io::RunTree load_run(const RunOptions& opts);
/// Write one JSON document on stdout.
void print_json(const nlohmann::json& doc);

/// `--vehicle NAME|FILE` (as steady and calibrate take it) for commands that load a whole run:
/// the run's vehicle section is replaced by that built-in vehicle or vehicle YAML file.
void add_vehicle_option(CLI::App& sub, std::string& vehicle);
/// The --set assignment that makes a run's vehicle `vehicle` (none when empty):
/// `vehicle.file="ABSOLUTE PATH"` for an existing file, else `vehicle.builtin=NAME`.
std::vector<std::string> vehicle_sets(const std::string& vehicle);

/// `--cycles`: a whole number of yo-yo cycles from 1 to 1000000000 (mission.yoyo.cycles's range;
/// its 0, "unlimited", needs a duration and is not a command-line value).
CLI::Validator cycles_range();
/// `--duration-s`: a finite number of seconds > 0 (nan and inf refused) and at most
/// simulation.duration_s's own limit (cfg::kMaxDurationS, ten years).
CLI::Validator duration_range();

}  // namespace glidekit::cli
