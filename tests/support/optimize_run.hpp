// The run the optimisation tests start from (tests/study/test_optimize.cpp and
// tests/cli/test_optimize_cli.cpp): east-sea-60kg in east-sea-summer on a short band
// (10-60 m) that keeps each steady evaluation and the 6-DOF check cheap; tests append their
// own `optimize:` section.
#pragma once

namespace glidekit::testing {

inline constexpr const char* kOptimizeShortBandRun = R"(vehicle: {builtin: east-sea-60kg}
ocean: {builtin: east-sea-summer}
mission:
  heading_deg: 0
  yoyo: {climb_depth_m: 10, dive_depth_m: 60, pitch_deg: 35, buoyancy_fraction: 1.0, cycles: 2}
  thruster: {mode: off}
)";

}  // namespace glidekit::testing
