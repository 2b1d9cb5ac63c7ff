// The toe-off contact geometry (toe_off.hpp): the toe strip of kToeShifted
// cut to a partial foothold, the toe line of kToePivot, and the toe pitch.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "control/behaviour/toe_off.hpp"

namespace wbc::behaviour {
namespace {

const CopBox kSole{-0.12, 0.12, -0.06, 0.06};
const CopBox kCopBox{-0.11, 0.11, -0.05, 0.05};  // 10 mm cop_margin

TEST(BehaviourToeOff, ToeStripIsTheBoxsFrontAndTheLineTheSolesToeEdge) {
  ToeOffConfig config;
  config.toe_strip_m = 0.04;
  const ToeOffContact c = ToeOffContactOf(kSole, kCopBox, nullptr, config);
  EXPECT_DOUBLE_EQ(c.box.x_min, 0.07);
  EXPECT_DOUBLE_EQ(c.box.x_max, 0.11);
  EXPECT_DOUBLE_EQ(c.box.y_min, -0.05);
  EXPECT_DOUBLE_EQ(c.box.y_max, 0.05);
  // The pivot: the corners' front edge (where the foot turns), across the box's width.
  EXPECT_DOUBLE_EQ(c.a_S.x(), 0.12);
  EXPECT_DOUBLE_EQ(c.b_S.x(), 0.12);
  EXPECT_DOUBLE_EQ(c.a_S.y(), -0.05);
  EXPECT_DOUBLE_EQ(c.b_S.y(), 0.05);
  // A strip longer than the box is the box; a negative or NaN one is the toe edge line.
  config.toe_strip_m = 1.0;
  EXPECT_DOUBLE_EQ(ToeOffContactOf(kSole, kCopBox, nullptr, config).box.x_min, -0.11);
  config.toe_strip_m = std::nan("");
  EXPECT_DOUBLE_EQ(ToeOffContactOf(kSole, kCopBox, nullptr, config).box.x_min, 0.11);
}

TEST(BehaviourToeOff, PartialFootholdCutsTheStripUnlessTheyDoNotOverlap) {
  ToeOffConfig config;
  config.toe_strip_m = 0.04;
  // Half the sole's width supported (the left half on a box's edge): the strip keeps that half.
  const CopBox left_half{-0.11, 0.11, 0.0, 0.05};
  ToeOffContact c = ToeOffContactOf(kSole, kCopBox, &left_half, config);
  EXPECT_DOUBLE_EQ(c.box.x_min, 0.07);
  EXPECT_DOUBLE_EQ(c.box.y_min, 0.0);
  EXPECT_DOUBLE_EQ(c.box.y_max, 0.05);
  EXPECT_DOUBLE_EQ(c.a_S.y(), 0.0);
  // The toe over a drop (support ends at x = 0.09): the strip ends there too.
  const CopBox heel_side{-0.11, 0.09, -0.05, 0.05};
  c = ToeOffContactOf(kSole, kCopBox, &heel_side, config);
  EXPECT_DOUBLE_EQ(c.box.x_min, 0.07);
  EXPECT_DOUBLE_EQ(c.box.x_max, 0.09);
  // No overlap (support all behind the strip): the strip itself.
  const CopBox heel_only{-0.11, 0.0, -0.05, 0.05};
  c = ToeOffContactOf(kSole, kCopBox, &heel_only, config);
  EXPECT_DOUBLE_EQ(c.box.x_min, 0.07);
  EXPECT_DOUBLE_EQ(c.box.x_max, 0.11);
}

TEST(BehaviourToeOff, ToePitchIsTheRotationAboutTheSolesYSinceTheStart) {
  const Eigen::Matrix3d start = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // walking at a heading
  const Eigen::Matrix3d heel_up = start * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(ToePitch(start, heel_up), 0.3, 1e-12);
  EXPECT_NEAR(ToePitch(start, start), 0.0, 1e-15);
  const Eigen::Matrix3d toe_up = start * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(ToePitch(start, toe_up), -0.2, 1e-12);
}

}  // namespace
}  // namespace wbc::behaviour
