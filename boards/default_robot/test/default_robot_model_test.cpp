// The checked-in generated model of the default robot on this target (host
// and aarch64 under qemu): left sole pose and left-leg gravity torques, in
// double and float, against the generic model's values computed on the host
// (expected_leg_values.hpp), plus the dimensions the issue asks for.
#include <gtest/gtest.h>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "boards/default_robot/test/expected_leg_values.hpp"
#include "codegen/fixed/forward_kinematics.hpp"
#include "codegen/fixed/rnea.hpp"

namespace {

using Model = wbc::robots::default_robot::Model;
namespace expected = wbc::robots::default_robot::expected;

static_assert(Model::kNumJoints == 30);
static_assert(Model::kNq == 37 && Model::kNv == 36);
static_assert(Model::kFloatingBase);

template <typename S>
void CheckLeg(double tolerance_m, double tolerance_nm) {
  static wbc::model::Data<Model, S> d;
  for (const expected::LegCase& c : expected::kLegCases) {
    wbc::model::ConfigVector<Model, S> q = wbc::model::ConfigVector<Model, S>::Zero();
    q(2) = S(1);
    q(6) = S(1);
    for (int k = 0; k < 6; ++k) q(7 + expected::kLegJoints[k]) = static_cast<S>(c.q_leg[k]);
    wbc::model::ForwardKinematics(d, q);
    Eigen::Matrix<S, 3, 3> R;
    Eigen::Matrix<S, 3, 1> p;
    wbc::model::FramePose(d, expected::kSoleFrame, R, p);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(static_cast<double>(p(i)), c.p_W_sole[i], tolerance_m);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(static_cast<double>(R(i / 3, i % 3)), c.R_W_sole[i], tolerance_m);
    wbc::model::TangentVector<Model, S> g;
    wbc::model::GravityTorques(d, q, g);
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(static_cast<double>(g(6 + expected::kLegJoints[k])), c.gravity_leg[k], tolerance_nm);
    }
  }
}

TEST(DefaultRobotModel, DoubleMatchesHostValues) { CheckLeg<double>(1e-12, 1e-9); }
TEST(DefaultRobotModel, FloatMatchesHostValues) { CheckLeg<float>(1e-5, 2e-3); }

TEST(DefaultRobotModel, NamedFramesExist) {
  EXPECT_STREQ(Model::kFrames[Model::kFrame_l_sole].name, "l_sole");
  EXPECT_EQ(Model::kContactPoints.size(), 8u);
  EXPECT_EQ(Model::kGroup_left_leg.size(), 6u);
  EXPECT_GT(Model::kCollisionShapes.size(), 10u);
}

}  // namespace
