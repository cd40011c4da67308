// The end checks' order and conditions (sim/envelope.hpp) on hand-set states: a glider that
// comes out of the water, or is being carried up to it, is a broach, not an angle-of-attack
// failure. (glidekit simulate --set ocean.builtin=uniform --cycles 2 ended with "angle of attack
// -134.3 deg ... outside the envelope" while the dive-phase glider slid tail first to the
// surface; tests/study/test_broach.cpp flies that run.)
#include <gtest/gtest.h>

#include <cmath>

#include "glidekit/dynamics/state.hpp"
#include "glidekit/sim/envelope.hpp"
#include "glidekit/sim/simulator.hpp"
#include "sim_fixtures.hpp"

namespace glidekit::sim {
namespace {

/// The test run's state after the first (shallow) inflection: diving at `depth_m`, sliding
/// tail first and up at 0.24 m/s (angle of attack -130 deg, beyond the default +/-90 deg),
/// light (`light`: buoyancy above weight) or heavy.
struct EnvelopeCase {
  Model m = testing::simple_run();
  Data d;
  EnvelopeCase(double depth_m, bool light) {
    m.finalize();
    init(m, d);
    d.t_s = 600.0;
    d.ctl.yoyo.inflections = 1;
    d.ctl.yoyo.phase_start_s = 590.0;
    d.act.phase = actuators::Phase::dive;
    d.x[dynamics::kPos + 2] = depth_m;
    d.dyn.nu_r.setZero();
    d.dyn.nu_r[0] = -0.154;                  // u: backwards
    d.dyn.nu_r[2] = -0.184;                  // w: body-up
    d.dyn.p_dot = Vector3(0.0, 0.0, -0.19);  // rising (NED)
    d.dyn.W_n = 600.0;
    d.dyn.B_n = light ? 601.0 : 599.0;
  }
};

TEST(EndChecks, ABroachIsReportedBeforeTheEnvelopeItLeavesOnTheWay) {
  // Above the surface (heavy already, so only the order decides): the broach, with its
  // inflection. Checked after the angle of attack (the old order), this was
  // angle_of_attack_envelope.
  EnvelopeCase s(-0.11, false);
  const EndCondition e = check_end(s.m, s.d);
  EXPECT_EQ(e.code, EndCode::broached) << end_code_name(e.code);
  EXPECT_TRUE(e.after_inflection);
  EXPECT_DOUBLE_EQ(e.since_inflection_s, 10.0);
  EXPECT_DOUBLE_EQ(e.value, -0.11);
}

TEST(EndChecks, ALightGliderCarriedUpInTheDiveIsNotAnAngleOfAttackFailure) {
  // 0.19 m below the surface, light and rising in the dive phase: the engine has not yet made
  // it heavy, and the flow angle on the way up is not the cause; the run goes on (to a broach
  // or a dive). The old condition ended it here with angle_of_attack_envelope.
  EnvelopeCase light(0.19, true);
  EXPECT_EQ(check_end(light.m, light.d).code, EndCode::running)
      << end_code_name(check_end(light.m, light.d).code);
  // Heavy already (the engine caught up) and still sliding tail first: the envelope holds.
  EnvelopeCase heavy(0.19, false);
  const EndCondition h = check_end(heavy.m, heavy.d);
  EXPECT_EQ(h.code, EndCode::angle_of_attack_envelope) << end_code_name(h.code);
  EXPECT_DOUBLE_EQ(h.value, std::atan2(-0.184, -0.154));  // -129.9 deg
  // Light but sinking (not carried up), or light in the climb: the envelope holds too.
  EnvelopeCase sinking(0.19, true);
  sinking.d.dyn.p_dot.z() = 0.05;
  EXPECT_EQ(check_end(sinking.m, sinking.d).code, EndCode::angle_of_attack_envelope);
  EnvelopeCase climbing(0.19, true);
  climbing.d.act.phase = actuators::Phase::climb;
  EXPECT_EQ(check_end(climbing.m, climbing.d).code, EndCode::angle_of_attack_envelope);
}

}  // namespace
}  // namespace glidekit::sim
