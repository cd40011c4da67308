// glidekit propulsion: the real binary against a head current faster than the glide.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace glidekit {
namespace {

constexpr double kKnotMs = 1852.0 / 3600.0;

TEST(PropulsionCli, RequiresACurrentSpeed) {
  const auto r = testing::run_glidekit("propulsion --json");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST(PropulsionCli, GlideFailsAgainstAFastHeadCurrentAndTheThrusterRestoresHeadway) {
  const auto r = testing::run_glidekit(
      "propulsion --current-speed-kn 0,2.0 --thruster-v 0,1 --cycles 2 "
      "--retry-climb-depths-m 20,30,40,50,60,80,100 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["currents"].size(), 2u);
  const auto& still = j["currents"][0]["points"];
  const auto& head = j["currents"][1]["points"];
  ASSERT_EQ(still.size(), 2u);
  ASSERT_EQ(head.size(), 2u);
  for (const auto* pts : {&still, &head})
    for (const auto& p : *pts) ASSERT_TRUE(p["feasible"].get<bool>()) << p.dump();
  const double glide_speed = still[0]["speed_made_good_m_s"];
  ASSERT_GT(glide_speed, 0.0);
  ASSERT_LT(glide_speed, 2.0 * kKnotMs) << "the test needs a current faster than the glide";
  EXPECT_GT(still[0]["energy_per_km_made_good_j"].get<double>(), 0.0);
  // Glide only against 2.0 kn (the glide makes ~0.49 m/s = 0.95 kn since the drag build-up;
  // against 2.5 kn, chosen for the earlier 1.5 kn glide, 1 V no longer makes headway): pushed back,
  // no energy per km made good.
  EXPECT_LE(head[0]["speed_made_good_m_s"].get<double>(), 0.0);
  EXPECT_FALSE(head[0]["headway"].get<bool>());
  EXPECT_TRUE(head[0]["energy_per_km_made_good_j"].is_null());
  // The thruster at 1 V restores headway at a finite, positive cost.
  EXPECT_GT(head[1]["speed_made_good_m_s"].get<double>(), 0.0);
  EXPECT_TRUE(head[1]["headway"].get<bool>());
  const double e = head[1]["energy_per_km_made_good_j"];
  EXPECT_TRUE(std::isfinite(e));
  EXPECT_GT(e, 0.0);
  EXPECT_EQ(j["currents"][1]["best_thruster_v"].get<double>(), 1.0);
  // Headway limit between the two current speeds, near the glide speed.
  const double lim = j["glide_only_headway_limit_m_s"];
  EXPECT_GT(lim, 0.0);
  EXPECT_LT(lim, 2.0 * kKnotMs);
  EXPECT_NEAR(lim, glide_speed, 0.05);
  EXPECT_FALSE(j["headway_limit_extrapolated"].get<bool>());
}

}  // namespace
}  // namespace glidekit
