// The error a run file's text gets from the one run reader (io::read_sim_run), for tests of
// config errors: its message, or "(no error)" when the run is accepted.
#pragma once

#include <string>

#include "glidekit/core/error.hpp"
#include "glidekit/io/run_file.hpp"
#include "glidekit/io/sim_config.hpp"

namespace glidekit::testing {

inline std::string run_config_error(const std::string& yaml) {
  try {
    io::read_sim_run(io::load_run_text(yaml, "run.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace glidekit::testing
