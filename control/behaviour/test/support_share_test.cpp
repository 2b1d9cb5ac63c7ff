// The weight split under an offset CoM (control/behaviour/support_share.hpp).
#include "control/behaviour/support_share.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace wbc::behaviour {
namespace {

const Eigen::Vector3d kLeft(0.03, 0.1, 0.0), kRight(0.03, -0.1, 0.0);

TEST(SupportShare, NoOffsetKeepsTheSplitExactly) {
  for (double f : {0.0, 0.2, 0.5, 0.8, 1.0}) EXPECT_EQ(SupportShareLeft(f, kLeft, kRight, Eigen::Vector2d::Zero()), f);
}

// Feet 0.2 m apart: 7 cm towards the right foot takes 35 % of the weight off
// the left one, which is what puts the CoM over the point dividing the soles
// in that ratio.
TEST(SupportShare, ASidewaysOffsetMovesTheSplitWithTheCom) {
  EXPECT_NEAR(SupportShareLeft(0.5, kLeft, kRight, {0.0, -0.07}), 0.15, 1e-12);
  EXPECT_NEAR(SupportShareLeft(0.5, kLeft, kRight, {0.0, 0.04}), 0.70, 1e-12);
  // Along the feet's normal (forward) an offset changes no share.
  EXPECT_NEAR(SupportShareLeft(0.5, kLeft, kRight, {0.05, 0.0}), 0.5, 1e-12);
  // Feet turned 90 deg (left ahead of right): a forward offset is the one that counts.
  EXPECT_NEAR(SupportShareLeft(0.5, {0.1, 0.0, 0.0}, {-0.1, 0.0, 0.0}, {0.05, 0.02}), 0.75, 1e-12);
  // The height of the soles does not count.
  EXPECT_NEAR(SupportShareLeft(0.5, {0.03, 0.1, 0.2}, kRight, {0.0, -0.07}), 0.15, 1e-12);
}

TEST(SupportShare, TheShareStaysWithinTheFeet) {
  EXPECT_EQ(SupportShareLeft(0.5, kLeft, kRight, {0.0, -0.3}), 0.0);
  EXPECT_EQ(SupportShareLeft(0.5, kLeft, kRight, {0.0, 0.3}), 1.0);
}

TEST(SupportShare, DegenerateInputKeepsTheSplit) {
  // Soles on top of each other: no line to project on.
  EXPECT_EQ(SupportShareLeft(0.3, kLeft, kLeft, {0.0, -0.07}), 0.3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(SupportShareLeft(0.3, kLeft, kRight, {nan, 0.0}), 0.3);
}

}  // namespace
}  // namespace wbc::behaviour
