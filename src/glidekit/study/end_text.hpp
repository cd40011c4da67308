// The words for the user of how a run ended: sim::EndCondition (a code and its numbers,
// sim/end.hpp) as the reason and, for some failures, the advice on what to change in the run.
#pragma once

#include "glidekit/io/sim_output.hpp"
#include "glidekit/sim/end.hpp"
#include "glidekit/sim/model.hpp"

namespace glidekit::study {

/// The reason (e.g. "completed 3 cycles", "pitch 82.1 deg at t = 410.0 s is outside the
/// envelope (+/-80 deg)") and the advice (may be empty) for the run's end.
io::EndText end_text(const sim::Model& m, const sim::EndCondition& e);

}  // namespace glidekit::study
