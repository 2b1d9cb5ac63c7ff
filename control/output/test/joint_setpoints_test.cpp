// The output stage on the default robot's 30 joints: Hopkins (22) leaky
// integration, IK position setpoints, ID torque feed-forward, per-joint
// gains, clamps, the NaN/Inf guard and its safe command, no heap per tick.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/output/joint_setpoints.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::output {
namespace {

using Model = wbc::robots::default_robot::Model;
using Stage = JointSetpointStage<Model>;
using V = Stage::JointVector;
constexpr double kDt = 0.002;
constexpr int kKnee = 3;  // l_knee_pitch: limits [0, 2.4], 8 rad/s, 220 N m

JointOutputConfig Gains(double kp, double kd, double leak) {
  JointOutputConfig c;
  c.mode = hal::JointMode::kImpedance;
  c.stiffness_Nm_per_rad = kp;
  c.damping_Nms_per_rad = kd;
  c.leak_rate_per_s = leak;
  c.safe_damping_Nms_per_rad = 3.0;
  return c;
}

bool AllFinite(const Stage::Commands& out) {
  for (const hal::JointCommand& c : out) {
    if (!std::isfinite(c.position_rad) || !std::isfinite(c.velocity_rad_per_s) ||
        !std::isfinite(c.feedforward_torque_Nm) || !std::isfinite(c.stiffness_Nm_per_rad) ||
        !std::isfinite(c.damping_Nms_per_rad)) {
      return false;
    }
  }
  return true;
}

TEST(output_setpoints, WithoutLeakTheVelocityIsTheIntegralOfQdd) {
  Stage stage(MakeJointOutputTable<Model>(Gains(10, 1, 0.0)), kDt);
  ASSERT_TRUE(stage.configured());
  Stage::Commands out{};
  const V qdd = V::Constant(0.5);
  for (int k = 1; k <= 100; ++k) {
    stage.Update(V::Constant(0.3), qdd, V::Zero(), V::Constant(123.0), out);  // q_dot ignored at alpha = 0
    ASSERT_NEAR(stage.velocity_setpoints()(5), 0.5 * k * kDt, 1e-12);
  }
  EXPECT_FLOAT_EQ(out[5].velocity_rad_per_s, static_cast<float>(0.5 * 100 * kDt));
}

TEST(output_setpoints, LeakPullsTheSetpointTowardTheMeasuredVelocityEq22) {
  const double alpha = 75.0;  // Hopkins' lower-body leak rate
  Stage stage(MakeJointOutputTable<Model>(Gains(0, 2, alpha)), kDt);
  Stage::Commands out{};
  const double v_meas = 0.4;
  // q_ddot_a = 0: q_dot*_k = v (1 - (1 - alpha dt)^k), the discrete (22).
  for (int k = 1; k <= 200; ++k) {
    stage.Update(V::Constant(0.3), V::Zero(), V::Zero(), V::Constant(v_meas), out);
    ASSERT_NEAR(stage.velocity_setpoints()(kKnee), v_meas * (1.0 - std::pow(1.0 - alpha * kDt, k)), 1e-12);
  }
  // With a constant q_ddot_a the steady state is q_dot + q_ddot_a / alpha.
  for (int k = 0; k < 400; ++k) stage.Update(V::Constant(0.3), V::Constant(3.0), V::Zero(), V::Constant(v_meas), out);
  EXPECT_NEAR(stage.velocity_setpoints()(kKnee), v_meas + 3.0 / alpha, 1e-9);
}

TEST(output_setpoints, PositionFromIkTorqueFromIdGainsFromTheTable) {
  Stage::Table table = MakeJointOutputTable<Model>(Gains(100, 5, 0));
  table[kKnee] = Gains(0, 4, 75);
  table[kKnee].mode = hal::JointMode::kTorque;
  table[kKnee].position_lower = 0;
  table[kKnee].position_upper = 2.4;
  table[kKnee].velocity_limit = 8;
  table[kKnee].torque_limit = 220;
  table[kKnee].velocity_setpoint_scale = 0.625;  // Hopkins' gamma
  Stage stage(table, kDt);
  Stage::Commands out{};
  V q_d = V::Constant(0.2);
  q_d(kKnee) = 1.1;
  V tau = V::Constant(-1.5);
  tau(kKnee) = 42.0;
  stage.Update(q_d, V::Constant(10.0), tau, V::Zero(), out);
  EXPECT_EQ(out[0].mode, hal::JointMode::kImpedance);
  EXPECT_FLOAT_EQ(out[0].position_rad, 0.2f);
  EXPECT_FLOAT_EQ(out[0].feedforward_torque_Nm, -1.5f);
  EXPECT_FLOAT_EQ(out[0].stiffness_Nm_per_rad, 100.0f);
  EXPECT_FLOAT_EQ(out[0].damping_Nms_per_rad, 5.0f);
  EXPECT_EQ(out[kKnee].mode, hal::JointMode::kTorque);
  EXPECT_FLOAT_EQ(out[kKnee].position_rad, 1.1f);
  EXPECT_FLOAT_EQ(out[kKnee].feedforward_torque_Nm, 42.0f);
  EXPECT_FLOAT_EQ(out[kKnee].stiffness_Nm_per_rad, 0.0f);
  EXPECT_FLOAT_EQ(out[kKnee].damping_Nms_per_rad, 4.0f);
  EXPECT_FLOAT_EQ(out[kKnee].velocity_rad_per_s, static_cast<float>(0.625 * 10.0 * kDt));
}

TEST(output_setpoints, ClampsToTheModelLimitsWithoutWindUp) {
  Stage stage(MakeJointOutputTable<Model>(Gains(10, 1, 0)), kDt);
  Stage::Commands out{};
  V q_d = V::Constant(0.0);
  q_d(kKnee) = 3.0;  // above 2.4
  V tau = V::Zero();
  tau(kKnee) = -1000.0;  // beyond 220
  for (int k = 0; k < 2000; ++k) stage.Update(q_d, V::Constant(100.0), tau, V::Zero(), out);
  EXPECT_FLOAT_EQ(out[kKnee].position_rad, 2.4f);
  EXPECT_FLOAT_EQ(out[kKnee].feedforward_torque_Nm, -220.0f);
  EXPECT_FLOAT_EQ(out[kKnee].velocity_rad_per_s, 8.0f);
  for (int j = 0; j < Model::kNumJoints; ++j) {
    const auto& jd = Model::kJoints[static_cast<std::size_t>(j)];
    ASSERT_LE(std::abs(out[static_cast<std::size_t>(j)].velocity_rad_per_s), jd.velocity_limit);
    ASSERT_GE(out[static_cast<std::size_t>(j)].position_rad, static_cast<float>(jd.lower));
    ASSERT_LE(out[static_cast<std::size_t>(j)].position_rad, static_cast<float>(jd.upper));
  }
  // No wind-up: one tick of deceleration leaves the limit at once.
  stage.Update(q_d, V::Constant(-100.0), tau, V::Zero(), out);
  EXPECT_NEAR(out[kKnee].velocity_rad_per_s, 8.0 - 100.0 * kDt, 1e-5);
}

TEST(output_setpoints, NonFiniteInputGivesTheSafeCommandAndIsCounted) {
  Stage stage(MakeJointOutputTable<Model>(Gains(80, 2, 0)), kDt);
  Stage::Commands out{};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  V q_d = V::Constant(0.1);
  for (int k = 0; k < 10; ++k) stage.Update(q_d, V::Constant(1.0), V::Constant(2.0), V::Zero(), out);
  V q_bad = q_d, qdd_bad = V::Constant(1.0), tau_bad = V::Constant(2.0), qd_bad = V::Zero();
  q_bad(3) = nan;
  tau_bad(7) = inf;
  qdd_bad(12) = -inf;
  qd_bad(20) = nan;
  stage.Update(q_bad, qdd_bad, tau_bad, qd_bad, out);
  ASSERT_TRUE(AllFinite(out));
  for (int j : {3, 7, 12, 20}) {
    const hal::JointCommand& c = out[static_cast<std::size_t>(j)];
    EXPECT_EQ(c.mode, hal::JointMode::kDamping) << j;
    EXPECT_FLOAT_EQ(c.position_rad, 0.1f) << j;  // the last finite setpoint
    EXPECT_EQ(c.velocity_rad_per_s, 0.0f);
    EXPECT_EQ(c.feedforward_torque_Nm, 0.0f);
    EXPECT_EQ(c.stiffness_Nm_per_rad, 0.0f);
    EXPECT_FLOAT_EQ(c.damping_Nms_per_rad, 3.0f);
    EXPECT_EQ(stage.counters().non_finite[static_cast<std::size_t>(j)], 1u);
    EXPECT_EQ(stage.velocity_setpoints()(j), 0.0);  // integrator restarted
  }
  EXPECT_EQ(stage.counters().non_finite_total, 4u);
  EXPECT_EQ(out[0].mode, hal::JointMode::kImpedance);  // the others carry on
  EXPECT_FLOAT_EQ(out[0].feedforward_torque_Nm, 2.0f);
  // Recovery on the next finite tick.
  stage.Update(q_d, V::Constant(1.0), V::Constant(2.0), V::Zero(), out);
  EXPECT_EQ(out[3].mode, hal::JointMode::kImpedance);
  EXPECT_FLOAT_EQ(out[3].velocity_rad_per_s, static_cast<float>(1.0 * kDt));
}

TEST(output_setpoints, ValueBeyondFloatRangeIsCaughtWhereNoLimitClampsIt) {
  Stage::Table table = MakeJointOutputTable<Model>(Gains(10, 1, 0));
  table[0].position_lower = 1.0;  // lower > upper: unlimited joint
  table[0].position_upper = -1.0;
  Stage stage(table, kDt);
  Stage::Commands out{};
  V q_d = V::Zero();
  q_d(0) = 1e300;
  stage.Update(q_d, V::Zero(), V::Zero(), V::Zero(), out);
  EXPECT_TRUE(AllFinite(out));
  EXPECT_EQ(out[0].mode, hal::JointMode::kDamping);
  EXPECT_EQ(stage.counters().non_finite_total, 1u);
}

TEST(output_setpoints, InvalidTableEntryIsReplacedByDamping) {
  Stage::Table table = MakeJointOutputTable<Model>(Gains(10, 1, 0));
  table[4].stiffness_Nm_per_rad = -5.0;
  table[5].damping_Nms_per_rad = std::numeric_limits<double>::quiet_NaN();
  table[6].velocity_setpoint_scale = 1.5;
  Stage stage(table, kDt);
  EXPECT_FALSE(stage.configured());
  Stage::Commands out{};
  stage.Update(V::Zero(), V::Constant(1.0), V::Constant(1.0), V::Zero(), out);
  EXPECT_TRUE(AllFinite(out));
  for (int j : {4, 5, 6}) EXPECT_EQ(out[static_cast<std::size_t>(j)].mode, hal::JointMode::kDamping);
  EXPECT_EQ(stage.velocity_setpoints().norm(), 0.0);  // integrators frozen
}

TEST(output_setpoints, SafeCommandsForEveryJoint) {
  Stage stage(MakeJointOutputTable<Model>(Gains(10, 1, 0)), kDt);
  Stage::Commands out{};
  stage.Update(V::Constant(0.05), V::Constant(1.0), V::Constant(1.0), V::Zero(), out);
  stage.SafeCommands(out);
  for (const hal::JointCommand& c : out) {
    EXPECT_EQ(c.mode, hal::JointMode::kDamping);
    EXPECT_EQ(c.feedforward_torque_Nm, 0.0f);
  }
  EXPECT_EQ(stage.counters().safe_ticks, 1u);
}

TEST(output_setpoints, ResetStartsTheIntegratorAtTheMeasuredVelocity) {
  Stage stage(MakeJointOutputTable<Model>(Gains(10, 1, 75)), kDt);
  V qd = V::Constant(0.7);
  qd(2) = std::numeric_limits<double>::quiet_NaN();
  stage.Reset(V::Zero(), qd);
  EXPECT_EQ(stage.velocity_setpoints()(0), 0.7);
  EXPECT_EQ(stage.velocity_setpoints()(2), 0.0);
}

TEST(output_setpoints, UpdateAllocatesNothing) {
  Stage stage(MakeJointOutputTable<Model>(Gains(10, 1, 75)), kDt);
  Stage::Commands out{};
  V q = V::Constant(0.1);
  wbc::testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    q(k % Model::kNumJoints) = (k % 7 == 0) ? std::numeric_limits<double>::quiet_NaN() : 0.1;
    stage.Update(q, V::Constant(0.5), V::Constant(1.0), V::Zero(), out);
  }
  EXPECT_EQ(counter.Count(), 0u);
}

}  // namespace
}  // namespace wbc::output
