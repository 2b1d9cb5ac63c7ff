// A landing sole on its toe or heel edge (edge_contact.hpp): when it is a
// pivot, where the line is, the spring to flat, and when it ends.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "control/behaviour/edge_contact.hpp"

namespace wbc::behaviour {
namespace {

const CopBox kSole{-0.12, 0.12, -0.06, 0.06};
constexpr double kDt = 0.001;

Eigen::Matrix3d Pitched(double theta) { return Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

EdgeContactConfig Enabled() {
  EdgeContactConfig c;
  c.enabled = true;
  return c;
}

TEST(BehaviourEdgeContact, PitchAgainstTheLandingOrientationIsTheToePitchToeDownPositive) {
  const Eigen::Matrix3d yawed = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(ToePitch(yawed, yawed * Pitched(0.02)), 0.02, 1e-12);
  EXPECT_NEAR(ToePitch(yawed, yawed * Pitched(-0.03)), -0.03, 1e-12);
  // On a slope the landing orientation is the slope's: flat on it is 0.
  EXPECT_NEAR(ToePitch(Pitched(0.087), Pitched(0.087)), 0.0, 1e-12);
}

TEST(BehaviourEdgeContact, AToeFirstLandingPivotsOnTheToeEdgeWithTheSpringToFlat) {
  const EdgeContactConfig c = Enabled();
  SoleEdgeContact e;
  e.Swing(Eigen::Matrix3d::Identity());
  const EdgeContactOutput out = e.Update({0.118, 0.0}, 50.0, Pitched(0.02), kSole, c, kDt);
  ASSERT_TRUE(out.pivot);
  EXPECT_TRUE(e.Pivoting());
  EXPECT_DOUBLE_EQ(out.edge_x_S, kSole.x_max);
  EXPECT_NEAR(out.pitch_rad, 0.02, 1e-12);
  // α = -k (θ - θ*), θ* = -overshoot: towards flat and a little past it.
  EXPECT_NEAR(out.rotation_acceleration, -c.stiffness_per_s2 * (0.02 + c.overshoot_rad), 1e-9);
}

TEST(BehaviourEdgeContact, AHeelFirstLandingPivotsOnTheHeelEdge) {
  const EdgeContactConfig c = Enabled();
  SoleEdgeContact e;
  e.Swing(Eigen::Matrix3d::Identity());
  const EdgeContactOutput out = e.Update({-0.115, 0.01}, 80.0, Pitched(-0.03), kSole, c, kDt);
  ASSERT_TRUE(out.pivot);
  EXPECT_DOUBLE_EQ(out.edge_x_S, kSole.x_min);
  EXPECT_NEAR(out.rotation_acceleration, -c.stiffness_per_s2 * (-0.03 - c.overshoot_rad), 1e-9);
  EXPECT_GT(out.rotation_acceleration, 0.0);
}

TEST(BehaviourEdgeContact, AFlatLandingOrACopInsideTheSoleIsNoPivot) {
  const EdgeContactConfig c = Enabled();
  SoleEdgeContact e;
  e.Swing(Eigen::Matrix3d::Identity());
  // On the toe edge but level (the whole sole is down).
  EXPECT_FALSE(e.Update({0.119, 0.0}, 300.0, Pitched(0.001), kSole, c, kDt).pivot);
  // Pitched toe down but the CoP inside the band's reach: the heel carries too.
  EXPECT_FALSE(e.Update({0.10, 0.0}, 300.0, Pitched(0.02), kSole, c, kDt).pivot);
  // Toe down with the CoP on the heel edge: no edge the sole could be turning about.
  EXPECT_FALSE(e.Update({-0.119, 0.0}, 300.0, Pitched(0.02), kSole, c, kDt).pivot);
  // Too light, or no CoP (unloaded, a bad sample).
  EXPECT_FALSE(e.Update({0.119, 0.0}, 10.0, Pitched(0.02), kSole, c, kDt).pivot);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(e.Update({nan, nan}, 300.0, Pitched(0.02), kSole, c, kDt).pivot);
  EXPECT_FALSE(e.Update({0.119, 0.0}, nan, Pitched(0.02), kSole, c, kDt).pivot);
  // The same touch while disabled.
  EdgeContactConfig off = c;
  off.enabled = false;
  SoleEdgeContact d;
  d.Swing(Eigen::Matrix3d::Identity());
  EXPECT_FALSE(d.Update({0.118, 0.0}, 50.0, Pitched(0.02), kSole, off, kDt).pivot);
}

TEST(BehaviourEdgeContact, ThePivotEndsWhenTheOtherEdgeIsDownAndNotAgainInThisStance) {
  const EdgeContactConfig c = Enabled();
  SoleEdgeContact e;
  e.Swing(Eigen::Matrix3d::Identity());
  ASSERT_TRUE(e.Update({0.118, 0.0}, 50.0, Pitched(0.02), kSole, c, kDt).pivot);
  // Still turning on the toe, closer to flat: still a pivot.
  EXPECT_TRUE(e.Update({0.119, 0.0}, 120.0, Pitched(0.005), kSole, c, kDt).pivot);
  // The heel came down: the CoP left the toe edge.
  EXPECT_FALSE(e.Update({0.02, 0.0}, 400.0, Pitched(0.0), kSole, c, kDt).pivot);
  EXPECT_FALSE(e.Pivoting());
  // Rocking back onto the toe later in the same stance is not a landing.
  EXPECT_FALSE(e.Update({0.119, 0.0}, 300.0, Pitched(0.02), kSole, c, kDt).pivot);
  // After the next swing it is again.
  e.Swing(Eigen::Matrix3d::Identity());
  EXPECT_TRUE(e.Update({0.119, 0.0}, 60.0, Pitched(0.02), kSole, c, kDt).pivot);
}

TEST(BehaviourEdgeContact, ThePivotEndsPastTheSpringsRestAndWithTheLandingWindow) {
  EdgeContactConfig c = Enabled();
  SoleEdgeContact e;
  e.Swing(Eigen::Matrix3d::Identity());
  ASSERT_TRUE(e.Update({0.118, 0.0}, 50.0, Pitched(0.02), kSole, c, kDt).pivot);
  // Turned past θ* = -overshoot with the CoP still read on the toe: flat.
  EXPECT_FALSE(e.Update({0.118, 0.0}, 50.0, Pitched(-c.overshoot_rad - 1e-4), kSole, c, kDt).pivot);
  // A toe touch that lasts beyond the window is let go at its end.
  c.landing_window_s = 0.0105;  // 10 ticks (0.01 itself is 10 sums of 0.001 that round above it)
  SoleEdgeContact w;
  w.Swing(Eigen::Matrix3d::Identity());
  int pivots = 0;
  for (int i = 0; i < 30; ++i) pivots += w.Update({0.118, 0.0}, 50.0, Pitched(0.02), kSole, c, kDt).pivot ? 1 : 0;
  EXPECT_EQ(pivots, 10);
  EXPECT_FALSE(w.Pivoting());
}

TEST(BehaviourEdgeContact, ATiltIsMeasuredAgainstTheSwingsLandingOrientation) {
  const EdgeContactConfig c = Enabled();
  SoleEdgeContact e;
  // Landing on a 5 degree slope, toe down, at the slope's own orientation: flat on it, no pivot.
  e.Swing(Pitched(0.087));
  EXPECT_FALSE(e.Update({0.119, 0.0}, 200.0, Pitched(0.087), kSole, c, kDt).pivot);
  // The same sole landing 0.02 rad steeper than the slope: a pivot, its pitch against the slope.
  SoleEdgeContact f;
  f.Swing(Pitched(0.087));
  const EdgeContactOutput out = f.Update({0.119, 0.0}, 60.0, Pitched(0.107), kSole, c, kDt);
  ASSERT_TRUE(out.pivot);
  EXPECT_NEAR(out.pitch_rad, 0.02, 1e-9);
}

TEST(BehaviourEdgeContact, AToeOffTakesTheContactAndEndsTheLanding) {
  const EdgeContactConfig c = Enabled();
  SoleEdgeContact e;
  e.Swing(Eigen::Matrix3d::Identity());
  ASSERT_TRUE(e.Update({0.118, 0.0}, 50.0, Pitched(0.02), kSole, c, kDt).pivot);
  e.Yield();
  EXPECT_FALSE(e.Pivoting());
  EXPECT_FALSE(e.Update({0.118, 0.0}, 50.0, Pitched(0.02), kSole, c, kDt).pivot);
}

}  // namespace
}  // namespace wbc::behaviour
