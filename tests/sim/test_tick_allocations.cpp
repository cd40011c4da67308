// A simulator tick (controllers, actuators, the integrator's steps, the energy account)
// allocates nothing once the run is under way and recording is off: a long mission or a
// sweep's thousands of runs pay for the physics only. (Recording appends to the time series,
// and a completed cycle appends its record; those are the only allocations of a run.)
#include <gtest/gtest.h>

#include "glidekit/sim/simulator.hpp"
#include "sim_fixtures.hpp"
#include "support/allocation_counter.hpp"

namespace glidekit::sim {
namespace {

TEST(Tick, AllocatesNothingBetweenCycles) {
  if (!glidekit::testing::kCountsAllocations)
    GTEST_SKIP() << "allocation counting needs the global operator new, which AddressSanitizer "
                    "replaces (runs in the release suite)";
  Model m = glidekit::testing::simple_run();
  m.settings.record = false;
  m.settings.duration_s = 3600;
  m.finalize();
  Data d;
  init(m, d);
  // Into the first dive, then 60 s (60 ticks, 240 RK4 steps) of gliding with no inflection.
  while (d.t_s < 30 && tick(m, d)) {
  }
  ASSERT_FALSE(d.failed()) << sim::end_code_name(d.end.code);
  const std::size_t cycles = d.cycles.size();
  const long before = glidekit::testing::g_allocations.load();
  for (int i = 0; i < 60; ++i) ASSERT_TRUE(tick(m, d)) << sim::end_code_name(d.end.code);
  const long allocations = glidekit::testing::g_allocations.load() - before;
  EXPECT_EQ(d.cycles.size(), cycles);
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(d.t_s, 89.0);
}

}  // namespace
}  // namespace glidekit::sim
