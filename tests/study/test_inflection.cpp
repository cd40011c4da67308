// The shallow inflection flown by the 6-DOF (study/inflection.hpp), the optimisation's
// engine_reverses constraint: its margin is the least depth of the same flight recorded in
// full, its sign says whether the run broaches, and the optimum it constrains flies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "glidekit/io/sim_config.hpp"
#include "glidekit/sim/simulator.hpp"
#include "glidekit/study/inflection.hpp"
#include "glidekit/study/optimize.hpp"
#include "support/optimize_run.hpp"

namespace glidekit::study {
namespace {

// Each case reads and trims a run (~0.1 s) and flies a few hundred seconds: skipped under the
// sanitizers, where CI's time is short.
#if !defined(__SANITIZE_ADDRESS__)

OptimizeSpec stroke_spec(const std::string& extra = "") {
  const io::RunTree t = io::load_run_text(std::string(R"(
optimize:
  variables:
    - {key: mission.yoyo.pitch_deg, min: 15, max: 55}
    - {key: vehicle.buoyancy_engine.range_m3, min: 0.0002, max: 0.0024}
  objective: {maximize: horizontal_speed_m_s}
)") + extra,
                                          "spec.yaml");
  cfg::Reader r = t.section("optimize");
  return read_optimize_section(r);
}

io::RunTree short_band() {
  return io::load_run_text(testing::kOptimizeShortBandRun, "base.yaml");
}

/// The trimmed candidate's run, as the verification flies it.
io::SimRun trimmed_run(const OptimizeSpec& spec, const std::vector<double>& x) {
  const Evaluation e = evaluate_candidate(short_band(), spec, x);
  EXPECT_TRUE(e.evaluated) << e.reason;
  cfg::Node root = short_band().root();
  for (const auto& s : candidate_sets(spec, x, e.trim)) io::apply_set(root, s);
  return io::read_sim_run(io::RunTree(std::move(root)));
}

/// The same flight recorded in full (three cycles): per shallow inflection k = 1, 2 the least
/// depth between it and the next deep one, and whether the run broached.
struct Recorded {
  double least_depth_m[3] = {1e9, 1e9, 1e9}, least_depth_time_s[3] = {0, 0, 0};
  bool broached = false;
};
Recorded recorded(const sim::Model& model) {
  sim::Model m = model;
  m.control.yoyo.cycles = 3;
  m.settings.record = true;
  m.finalize();
  sim::Data d;
  sim::run(m, d);
  Recorded r;
  r.broached = d.end.code == sim::EndCode::broached;
  const std::size_t n = d.columns.size();
  const auto col = [&](const char* name) {
    return static_cast<std::size_t>(std::find(d.columns.begin(), d.columns.end(), name) -
                                    d.columns.begin());
  };
  const std::size_t cz = col("depth_m"), cc = col("cycles_completed"), cph = col("phase");
  for (std::size_t i = 0; i + n <= d.rows.size(); i += n) {
    const auto k = static_cast<std::size_t>(d.rows[i + cc]);
    if (k >= 1 && k <= 2 && d.rows[i + cph] == 0 &&  // diving again after cycle k
        d.rows[i + cz] < r.least_depth_m[k]) {
      r.least_depth_m[k] = d.rows[i + cz];
      r.least_depth_time_s[k] = d.rows[i];
    }
  }
  return r;
}

// Over the stroke, at a fixed pitch: the margin is the recorded flight's least depth (the
// same ticks, the same physics), it falls as the stroke grows (a faster climb, and a longer
// return of the oil at the inflection), and its sign is whether the full run broaches: the
// seed's +/-600 cc stays metres under; +/-1600 cc comes out of the water still rising, and its
// margin is the height above the surface it climbs to in the surface water held upward. A
// wrong sign of the vertical speed, or ending the flight at the broach, fails it.
TEST(ShallowInflection, MarginIsTheFlightsLeastDepthAndItsSignTheBroach) {
  const OptimizeSpec spec = stroke_spec();
  double last_margin = 1e9;
  int flew = 0, broke = 0;
  for (double stroke : {0.0006, 0.0009, 0.0012, 0.0016}) {
    const io::SimRun run = trimmed_run(spec, {30.0, stroke});
    const ShallowInflection si = fly_shallow_inflection(run.model, 1, 1e5);
    ASSERT_TRUE(si.flown) << stroke << ": " << si.reason;
    const Recorded rec = recorded(run.model);
    EXPECT_EQ(si.broached, rec.broached) << stroke;
    EXPECT_EQ(si.margin_m > 0, !rec.broached) << stroke << " margin " << si.margin_m;
    EXPECT_LT(si.margin_m, last_margin) << stroke;
    last_margin = si.margin_m;
    std::printf("stroke %.4f m3: margin %.3f m, rise %.3f m, turn %.0f s%s\n", stroke, si.margin_m,
                si.rise_m, si.turn_time_s, si.broached ? " (broached)" : "");
    EXPECT_NEAR(si.inflection_depth_m, 10.0, 0.8);  // one tick of a 0.2-0.7 m/s climb
    EXPECT_GT(si.rise_speed_at_inflection_m_s, 0.1);
    EXPECT_NEAR(si.rise_m, si.inflection_depth_m - si.margin_m, 1e-12);
    EXPECT_GT(si.turn_time_s, 5.0);
    // Decelerating all the way: less than the inflection's rise speed for the whole turn.
    EXPECT_LT(si.rise_m, si.rise_speed_at_inflection_m_s * si.turn_time_s) << stroke;
    if (si.broached) {
      ++broke;
      EXPECT_LT(si.margin_m, 0.0);
    } else {
      ++flew;
      EXPECT_DOUBLE_EQ(si.margin_m, rec.least_depth_m[1]) << stroke;
      // It turned at the tick after the least depth (the first tick sinking again).
      EXPECT_DOUBLE_EQ(si.inflection_time_s + si.turn_time_s, rec.least_depth_time_s[1] + 1.0);
    }
  }
  EXPECT_GE(flew, 2);
  EXPECT_GE(broke, 1);
}

// Two inflections: the worse of the two counts, and a broach at the first does not end the
// flight (it sinks back from above the surface and flies on to the second). Keeping the
// better inflection, or stopping at the air phase after the first turn, fails it.
TEST(ShallowInflection, SeveralInflectionsTheWorstCountsAndABroachFliesOn) {
  const OptimizeSpec spec = stroke_spec();
  for (double stroke : {0.0006, 0.0012}) {
    const io::SimRun run = trimmed_run(spec, {30.0, stroke});
    const ShallowInflection one = fly_shallow_inflection(run.model, 1, 1e5);
    const ShallowInflection two = fly_shallow_inflection(run.model, 2, 1e5);
    ASSERT_TRUE(two.flown) << stroke << ": " << two.reason;
    EXPECT_EQ(two.inflections, 2);
    EXPECT_LE(two.margin_m, one.margin_m);
    const Recorded rec = recorded(run.model);
    if (!rec.broached) {
      EXPECT_DOUBLE_EQ(two.margin_m, std::min(rec.least_depth_m[1], rec.least_depth_m[2]));
      EXPECT_NE(rec.least_depth_m[1], rec.least_depth_m[2]);  // the two differ: a real test
    } else {
      EXPECT_LT(two.margin_m, 0.0);
      EXPECT_TRUE(two.broached);
    }
  }
  // The flight's time bound: a first cycle takes minutes, so 100 s flies no inflection.
  const ShallowInflection cut =
      fly_shallow_inflection(trimmed_run(spec, {30.0, 0.0006}).model, 1, 100.0);
  EXPECT_FALSE(cut.flown);
  EXPECT_EQ(cut.reason, "0 of 1 shallow inflections flown in 100 s");
}

// Off the easy axis: slocum-g2 (lift-drag, calibrated on a real Slocum record) on the default
// 10-200 m mission, heading 045 with a 0.2 m/s current across the track. Its margin is still
// the recorded flight's least depth, and the same as heading north in still water: a uniform
// current moves the water, not the flight through it (Galilean invariance), and the
// inflection is the same at every heading (measured: the margins agree to 1e-7 m, the turns to
// the tick). A current that entered the flow with the wrong sign fails it.
TEST(ShallowInflection, AnotherGliderAtAnotherHeadingInACrossCurrent) {
  const auto run_for = [](const std::string& heading, const std::string& current) {
    return io::read_sim_run(io::load_run_text(
        "vehicle: {builtin: slocum-g2}\nocean: {builtin: east-sea-summer" + current +
            "}\nmission: {builtin: default}\n",
        "g2.yaml", {"vehicle.hull.displaced_volume_m3=0.06830", "mission.heading_deg=" + heading}));
  };
  const io::SimRun north = run_for("0", "");
  const io::SimRun across =
      run_for("45", ", current: {type: uniform, speed_m_s: 0.2, direction_deg: 135}");
  const ShallowInflection a = fly_shallow_inflection(north.model, 1, 1e5);
  const ShallowInflection b = fly_shallow_inflection(across.model, 1, 1e5);
  ASSERT_TRUE(a.flown) << a.reason;
  ASSERT_TRUE(b.flown) << b.reason;
  std::printf("slocum-g2: margin %.6f m north, %.6f m at 045 across 0.2 m/s; rise %.2f m\n",
              a.margin_m, b.margin_m, a.rise_m);
  const Recorded rec = recorded(across.model);
  ASSERT_FALSE(rec.broached);
  EXPECT_DOUBLE_EQ(b.margin_m, rec.least_depth_m[1]);
  EXPECT_GT(a.margin_m, 0.0);
  EXPECT_NEAR(b.margin_m, a.margin_m, 1e-4);
  EXPECT_NEAR(b.turn_time_s, a.turn_time_s, 1e-9);
}

// The constraint's effect on a search over the stroke at 35 deg. Without it the fastest
// stroke broaches in the 6-DOF (the steady search cannot see it); the verification rejects it
// and the better-on-paper designs after it, each with its broach, and returns the best design
// the 6-DOF flies. With it (the default) the optimum stays just under the surface and flies
// at the first attempt. Ranking the fallbacks the wrong way, or keeping a rejected design as
// the result, fails it.
TEST(ShallowInflection, TheConstrainedOptimumFliesAndTheFallbacksFindOneWithout) {
  const auto spec_for = [&](const std::string& extra) {
    const io::RunTree t = io::load_run_text(R"(
optimize:
  variables: [{key: vehicle.buoyancy_engine.range_m3, min: 0.0004, max: 0.0024}]
  objective: {maximize: horizontal_speed_m_s}
  search: {seed: 3, samples: 4, local_starts: 1, local_evaluations: 8}
)" + extra,
                                            "spec.yaml");
    cfg::Reader r = t.section("optimize");
    return read_optimize_section(r);
  };
  const OptimizeSpec free_spec =
      spec_for("  constraints: {engine_reverses: false}\n  verify: {fallbacks: 6}\n");
  const OptimizeResult free = optimize(short_band(), free_spec, {2, false});
  ASSERT_TRUE(free.feasible);
  ASSERT_TRUE(free.verified.ok) << free.verified.reason;
  ASSERT_FALSE(free.rejected.empty());
  // The first rejected design is the steady optimum.
  double steady_best = 0;
  for (const auto& e : free.history)
    if (e.feasible) steady_best = std::max(steady_best, e.objective);
  EXPECT_EQ(free.rejected.front().objective, steady_best);
  for (const auto& q : free.rejected) {
    EXPECT_NE(q.reason.find("broached"), std::string::npos) << q.reason;
    EXPECT_GT(q.objective, free.best.objective);  // better on paper, but it does not fly
    EXPECT_GT(q.x[0], free.best.x[0]);
  }
  for (std::size_t i = 1; i < free.rejected.size(); ++i) {
    EXPECT_GE(free.rejected[i - 1].objective, free.rejected[i].objective);
    // No near-copy flown twice: every two rejected designs differ by more than 1 % of the box.
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_GT(std::abs(free.rejected[i].x[0] - free.rejected[k].x[0]), 0.01 * 0.0020);
  }
  EXPECT_LE(free.rejected.size(), 7u);  // at most 1 + fallbacks flown
  const nlohmann::json j = to_json(free_spec, free);
  EXPECT_EQ(j["verified"]["rejected"].size(), free.rejected.size());
  EXPECT_EQ(j["variables"]["vehicle.buoyancy_engine.range_m3"]["value"].get<double>(),
            free.best.x[0]);

  // No fallbacks: the optimum alone is flown, and its own broach is the reason.
  const OptimizeResult none = optimize(
      short_band(), spec_for("  constraints: {engine_reverses: false}\n  verify: {fallbacks: 0}\n"),
      {2, false});
  ASSERT_TRUE(none.verified.ran);
  EXPECT_FALSE(none.verified.ok);
  ASSERT_EQ(none.rejected.size(), 1u);
  EXPECT_EQ(none.verified.reason, none.rejected.front().reason);
  EXPECT_EQ(none.rejected.front().objective, steady_best);

  // The speed asked is met by the steady figures (1.35 kn) but not by the 6-DOF's, whose
  // inflections take a quarter of this short band's cycle: the verification says so.
  const OptimizeResult held = optimize(
      short_band(), spec_for("  constraints: {min_speed_made_good_kn: 1.2}\n"), {2, false});
  ASSERT_TRUE(held.feasible) << held.infeasible_reason;
  ASSERT_TRUE(held.verified.ok) << held.verified.reason;
  EXPECT_TRUE(held.rejected.empty());
  EXPECT_LT(held.best.x[0], free.rejected.front().x[0]);
  double g = 1;
  for (const auto& [n, v] : held.best.g)
    if (n == "engine_reverses") g = v;
  EXPECT_LE(g, 0.0);
  EXPECT_GT(g, -0.3);  // active: the optimum is about the largest stroke that keeps 1 m
  EXPECT_GE(held.best.metrics["shallow_inflection_margin_m"].get<double>(), 1.0);
  ASSERT_TRUE(held.verified.meets_min_speed_made_good.has_value());
  EXPECT_FALSE(*held.verified.meets_min_speed_made_good);
  EXPECT_LT(held.verified.metrics["speed_made_good_kn"].get<double>(), 1.2);
  EXPECT_GE(held.best.metrics["speed_made_good_kn"].get<double>(), 1.2);
}

#endif

}  // namespace
}  // namespace glidekit::study
