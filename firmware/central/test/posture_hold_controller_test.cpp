// The interim posture-hold controller on the default robot: impedance
// commands about the posture with the configured gains, feed-forward that is
// the generated model's gravity torque on the arms and holds the body up on
// the legs (a bent knee needs an extending torque), damping for every joint
// the monitor marks or that is not fresh, and no heap in Compute.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "codegen/fixed/rnea.hpp"
#include "firmware/central/posture_hold_controller.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::central {
namespace {

using Model = robots::default_robot::Model;

int J(const char* name) {
  for (int k = 0; k < Model::kNumJoints; ++k) {
    if (std::string(Model::kJoints[static_cast<size_t>(k)].name) == name) return k;
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

struct Rig {
  Rig() {
    for (int k = 0; k < Model::kNumJoints; ++k) {
      can_index[static_cast<size_t>(k)] = Model::kNumJoints - 1 - k;  // any permutation: CAN order differs
      config.stiffness_Nm_per_rad[static_cast<size_t>(k)] = 100.0f + static_cast<float>(k);
      config.damping_Nms_per_rad[static_cast<size_t>(k)] = 3.0f;
    }
    config.posture_rad[static_cast<size_t>(J("l_knee_pitch"))] = 0.5;
    config.posture_rad[static_cast<size_t>(J("r_knee_pitch"))] = 0.5;
    config.posture_rad[static_cast<size_t>(J("l_hip_pitch"))] = -0.25;
    config.posture_rad[static_cast<size_t>(J("r_hip_pitch"))] = -0.25;
    config.posture_rad[static_cast<size_t>(J("l_ankle_pitch"))] = -0.25;
    config.posture_rad[static_cast<size_t>(J("r_ankle_pitch"))] = -0.25;
    config.posture_rad[static_cast<size_t>(J("l_elbow_pitch"))] = -0.6;
    joints.assign(Model::kNumJoints, JointSnapshot{});
    for (int k = 0; k < Model::kNumJoints; ++k) {
      JointSnapshot& j = joints[static_cast<size_t>(can_index[static_cast<size_t>(k)])];
      j.fresh = j.ever_received = true;
      j.state.position_rad = static_cast<float>(config.posture_rad[static_cast<size_t>(k)]);
    }
    health.assign(Model::kNumJoints, kJointHealthy);
    commands.assign(Model::kNumJoints, hal::JointCommand{});
    input.joints = &joints;
    input.joint_health = &health;
  }
  PostureHoldConfig<Model> config;
  std::array<int, Model::kNumJoints> can_index{};
  std::vector<JointSnapshot> joints;
  std::vector<uint8_t> health;
  std::vector<hal::JointCommand> commands;
  RobotInput input;
};

TEST(CentralPostureHold, ImpedanceAboutThePostureWithGravityFeedforward) {
  Rig rig;
  PostureHoldController<Model> controller(rig.config, rig.can_index);
  controller.Compute(rig.input, rig.commands);
  // The generated model's gravity torques at the same posture, base upright.
  static model::Data<Model, double> d;
  model::ConfigVector<Model, double> q = model::ConfigVector<Model, double>::Zero();
  q[6] = 1.0;
  for (int k = 0; k < Model::kNumJoints; ++k) q[7 + k] = static_cast<double>(static_cast<float>(rig.config.posture_rad[static_cast<size_t>(k)]));
  model::TangentVector<Model, double> g;
  model::GravityTorques(d, q, g);
  for (int k = 0; k < Model::kNumJoints; ++k) {
    const hal::JointCommand& c = rig.commands[static_cast<size_t>(rig.can_index[static_cast<size_t>(k)])];
    EXPECT_EQ(c.mode, hal::JointMode::kImpedance);
    EXPECT_FLOAT_EQ(c.position_rad, static_cast<float>(rig.config.posture_rad[static_cast<size_t>(k)]));
    EXPECT_FLOAT_EQ(c.stiffness_Nm_per_rad, 100.0f + static_cast<float>(k));
    EXPECT_FLOAT_EQ(c.damping_Nms_per_rad, 3.0f);
  }
  // Arms: the sole forces do not reach them, feed-forward = gravity torque.
  const int elbow = J("l_elbow_pitch");
  const hal::JointCommand& e = rig.commands[static_cast<size_t>(rig.can_index[static_cast<size_t>(elbow)])];
  EXPECT_NEAR(e.feedforward_torque_Nm, g[6 + elbow], 1e-4);
  EXPECT_GT(std::fabs(g[6 + elbow]), 0.1);  // a bent elbow carries its forearm
  // Legs: a bent knee under the body needs an extending (negative) torque of
  // roughly half the weight times the knee's lever (tens of N m), where the
  // hanging-leg gravity torque alone is small and of the other sign.
  const int knee = J("l_knee_pitch");
  const float tau_knee = rig.commands[static_cast<size_t>(rig.can_index[static_cast<size_t>(knee)])].feedforward_torque_Nm;
  EXPECT_LT(tau_knee, -10.0f);
  EXPECT_GT(tau_knee, -80.0f);
  EXPECT_GT(g[6 + knee], tau_knee + 10.0);
  // Symmetric posture, symmetric support: both knees alike.
  const float tau_knee_r =
      rig.commands[static_cast<size_t>(rig.can_index[static_cast<size_t>(J("r_knee_pitch"))])].feedforward_torque_Nm;
  EXPECT_NEAR(tau_knee, tau_knee_r, 0.5);
}

TEST(CentralPostureHold, MarkedOrSilentJointsAreDamped) {
  Rig rig;
  PostureHoldController<Model> controller(rig.config, rig.can_index);
  rig.health[static_cast<size_t>(rig.can_index[3])] = kJointStuckEncoder;
  rig.joints[static_cast<size_t>(rig.can_index[20])].fresh = false;
  controller.Compute(rig.input, rig.commands);
  EXPECT_EQ(rig.commands[static_cast<size_t>(rig.can_index[3])].mode, hal::JointMode::kDamping);
  EXPECT_EQ(rig.commands[static_cast<size_t>(rig.can_index[20])].mode, hal::JointMode::kDamping);
  EXPECT_GT(rig.commands[static_cast<size_t>(rig.can_index[20])].damping_Nms_per_rad, 0.0f);
  EXPECT_EQ(rig.commands[static_cast<size_t>(rig.can_index[4])].mode, hal::JointMode::kImpedance);
}

TEST(CentralPostureHold, ShiftingSupportLoadsOneLeg) {
  Rig rig;
  PostureHoldController<Model> controller(rig.config, rig.can_index);
  controller.SetSupportFractionLeft(0.9);
  controller.Compute(rig.input, rig.commands);
  const float left = rig.commands[static_cast<size_t>(rig.can_index[static_cast<size_t>(J("l_knee_pitch"))])].feedforward_torque_Nm;
  const float right = rig.commands[static_cast<size_t>(rig.can_index[static_cast<size_t>(J("r_knee_pitch"))])].feedforward_torque_Nm;
  EXPECT_LT(left, 3.0f * right);  // both negative; the left knee carries far more
}

TEST(CentralPostureHold, ComputeAllocatesNothing) {
  Rig rig;
  PostureHoldController<Model> controller(rig.config, rig.can_index);
  controller.Compute(rig.input, rig.commands);
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) controller.Compute(rig.input, rig.commands);
  EXPECT_EQ(counter.Count(), 0u);
}

}  // namespace
}  // namespace wbc::central
