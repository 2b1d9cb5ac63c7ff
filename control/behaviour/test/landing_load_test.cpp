// LandingLoad (landing_load.hpp): the QP's split after a heel strike is the
// measured one, its weight fades to 0 over the window, and nothing is asked
// outside the window, with the feature off, or from bad or too small forces.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "control/behaviour/landing_load.hpp"

namespace wbc::behaviour {
namespace {

TEST(BehaviourLandingLoad, MeasuredSplitWithAFadingWeightInsideTheWindowOnly) {
  LandingLoadConfig config;
  config.duration_s = 0.05;
  config.weight = 0.02;
  const std::array<double, 2> f{300.0, 500.0};  // the landing (left) foot already carries 300 N
  const LandingLoadTarget at_strike = LandingLoad(config, 0.0, f);
  ASSERT_TRUE(at_strike.active);
  EXPECT_NEAR(at_strike.share_left, 300.0 / 800.0, 1e-12);
  EXPECT_NEAR(at_strike.weight, 0.02, 1e-12);
  const LandingLoadTarget half = LandingLoad(config, 0.025, f);
  ASSERT_TRUE(half.active);
  EXPECT_NEAR(half.weight, 0.01, 1e-12);
  EXPECT_FALSE(LandingLoad(config, 0.05, f).active);   // the window is over
  EXPECT_FALSE(LandingLoad(config, -1.0, f).active);   // no landing under way
  EXPECT_FALSE(LandingLoad(config, std::numeric_limits<double>::quiet_NaN(), f).active);
  // A negative sensor reading (noise on an unloaded sole) counts as 0 N.
  const LandingLoadTarget one_foot = LandingLoad(config, 0.01, {-5.0, 600.0});
  ASSERT_TRUE(one_foot.active);
  EXPECT_EQ(one_foot.share_left, 0.0);
}

TEST(BehaviourLandingLoad, OffOrBadInputAsksForNothing) {
  LandingLoadConfig off;  // the default: duration 0
  EXPECT_FALSE(LandingLoad(off, 0.0, {300.0, 300.0}).active);
  LandingLoadConfig config;
  config.duration_s = 0.05;
  config.weight = 0.0;
  EXPECT_FALSE(LandingLoad(config, 0.0, {300.0, 300.0}).active);
  config.weight = 0.02;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(LandingLoad(config, 0.0, {nan, 300.0}).active);
  EXPECT_FALSE(LandingLoad(config, 0.0, {300.0, std::numeric_limits<double>::infinity()}).active);
  EXPECT_FALSE(LandingLoad(config, 0.0, {40.0, 40.0}).active);  // below min_total_force_N
  config.duration_s = nan;
  EXPECT_FALSE(LandingLoad(config, 0.0, {300.0, 300.0}).active);
}

}  // namespace
}  // namespace wbc::behaviour
