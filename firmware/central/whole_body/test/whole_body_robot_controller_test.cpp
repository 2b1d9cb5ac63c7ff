// The whole-body pipeline behind the RobotController seam, fed synthetic
// cycle inputs (identity CAN order): what it commands before the robot is
// heard from, on a standing state, on a faulted joint and on non-finite
// input, and that Compute allocates nothing once running.
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "firmware/central/whole_body/test/pipeline_fixtures.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::central {
namespace {

using namespace pipeline_test;  // NOLINT(google-build-using-namespace): the test fixtures

TEST(WholeBodyRobotController, AcceptsTheStandingConfiguration) {
  const Controller controller(StandSetup(), IdentityOrder());
  EXPECT_TRUE(controller.ConfigOk()) << controller.ConfigError();
}

TEST(WholeBodyRobotController, DampsEveryJointUntilAllAreHeardFrom) {
  const auto setup = StandSetup();
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  in.joints[5].ever_received = false;
  in.joints[5].fresh = false;
  std::vector<hal::JointCommand> commands(kNj);
  controller.Compute(in.input, commands);
  for (const auto& c : commands) EXPECT_EQ(c.mode, hal::JointMode::kDamping);
  EXPECT_EQ(controller.Statistics().waiting_ticks, 1u);
}

TEST(WholeBodyRobotController, StandingTorquesHoldTheRobotUp) {
  const auto setup = StandSetup();
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  for (int i = 0; i < 20; ++i) controller.Compute(in.input, commands);
  const auto& out = controller.LastOutputs();
  ASSERT_EQ(out.status, whole_body::SolveStatus::kOk) << whole_body::ToString(out.status);
  EXPECT_FALSE(out.safe_output);
  EXPECT_TRUE(AllFinite(commands));
  // At rest, the torques are the joint rows of gravity compensation with
  // the feet carrying the weight: g = S'tau + J'F, i.e. the normal forces
  // add up to the weight and the torques match what the QP's equation of
  // motion says (the controller's own check), and they reach the commands.
  const double weight = Model::kTotalMass * 9.81;
  EXPECT_NEAR(out.wrench_W[0](2) + out.wrench_W[1](2), weight, 1e-3 * weight);
  for (int k = 0; k < kNj; ++k) {
    EXPECT_EQ(commands[static_cast<size_t>(k)].mode, hal::JointMode::kImpedance);
    EXPECT_NEAR(commands[static_cast<size_t>(k)].feedforward_torque_Nm, out.tau(k), 1e-3 + 1e-5 * std::abs(out.tau(k)));
  }
  // The knees carry the body: their torque is far from zero and equal on both sides.
  const double l_knee = out.tau(JointIndex("l_knee_pitch")), r_knee = out.tau(JointIndex("r_knee_pitch"));
  EXPECT_GT(std::abs(l_knee), 5.0);
  EXPECT_NEAR(l_knee, r_knee, 0.05 * std::abs(l_knee));
}

// With the momentum-rate tasks present the DCM balance takes over the
// horizontal CoM rows: a standing robot at rest still gets the gravity
// torques, the balance references are valid and the DCM sits over the feet.
TEST(WholeBodyRobotController, DcmBalanceStandsAtRest) {
  auto setup = StandSetup();
  whole_body::ControllerConfig& c = setup.controller;
  whole_body::TaskConfig& lin = c.tasks[static_cast<size_t>(c.num_tasks++)];
  CopyName(lin.name, "linear_momentum");
  lin.type = whole_body::TaskType::kLinearMomentumRate;
  lin.weight = 0.03;
  lin.enabled = false;  // the pipeline enables it
  whole_body::TaskConfig& ang = c.tasks[static_cast<size_t>(c.num_tasks++)];
  CopyName(ang.name, "angular_momentum");
  ang.type = whole_body::TaskType::kAngularMomentumRate;
  ang.weight = 1e-3;
  ang.kd.fill(1.0);
  Controller controller(setup, IdentityOrder());
  ASSERT_TRUE(controller.ConfigOk()) << controller.ConfigError();
  EXPECT_TRUE(controller.DcmBalance());
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  for (int i = 0; i < 20; ++i) controller.Compute(in.input, commands);
  const auto& out = controller.LastOutputs();
  ASSERT_EQ(out.status, whole_body::SolveStatus::kOk) << whole_body::ToString(out.status);
  const double weight = Model::kTotalMass * 9.81;
  EXPECT_NEAR(out.wrench_W[0](2) + out.wrench_W[1](2), weight, 1e-2 * weight);
  ASSERT_TRUE(controller.StandRefs().valid);
  // At rest the DCM equals the CoM, and the law asks for no horizontal momentum change beyond
  // what the CoM's offset from the middle of the feet calls for.
  const auto& m = controller.StandRefs().momentum;
  EXPECT_LT(std::abs(m.l_dot_W.y()), 0.5 * weight);
  EXPECT_TRUE(AllFinite(commands));
  // Without the tasks, no DCM balance.
  EXPECT_FALSE(Controller(StandSetup(), IdentityOrder()).DcmBalance());
}

TEST(WholeBodyRobotController, FaultedJointIsDampedTheOthersGoOn) {
  const auto setup = StandSetup();
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  controller.Compute(in.input, commands);
  in.health[3] = kJointStale;
  controller.Compute(in.input, commands);
  EXPECT_EQ(commands[3].mode, hal::JointMode::kDamping);
  EXPECT_FLOAT_EQ(commands[3].damping_Nms_per_rad, 3.0f);
  EXPECT_EQ(commands[4].mode, hal::JointMode::kImpedance);
  EXPECT_GE(controller.Statistics().faulted_joint_ticks, 1u);
}

TEST(WholeBodyRobotController, NonFiniteInputNeverReachesACommand) {
  const auto setup = StandSetup();
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  controller.Compute(in.input, commands);
  in.input.imu.angular_velocity_I_rad_per_s[0] = std::nanf("");
  controller.Compute(in.input, commands);
  EXPECT_TRUE(AllFinite(commands));
  in.input.imu.angular_velocity_I_rad_per_s[0] = 0.0f;
  in.joints[7].state.velocity_rad_per_s = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 3; ++i) controller.Compute(in.input, commands);
  EXPECT_TRUE(AllFinite(commands));
  EXPECT_GE(controller.Statistics().estimator_rejections, 1u);
}

TEST(WholeBodyRobotController, ActuatorFeedForwardAddsRotorInertiaTimesQdd) {
  // The coefficients from the model's actuator data.
  const auto c = ActuatorFeedForward<Model>(8.0, 1.0, 0.5);
  const auto hip = static_cast<size_t>(JointIndex("l_hip_pitch"));
  const auto waist = static_cast<size_t>(JointIndex("waist_pitch"));
  const auto& jh = Model::kJoints[hip];
  const auto& jw = Model::kJoints[waist];
  ASSERT_GT(jh.spring_stiffness, 0.0);
  ASSERT_EQ(jw.spring_stiffness, 0.0);
  EXPECT_DOUBLE_EQ(c[hip], jh.rotor_inertia * jh.gear_ratio * jh.gear_ratio / 9.0);
  EXPECT_DOUBLE_EQ(c[waist], 0.5 * jw.rotor_inertia * jw.gear_ratio * jw.gear_ratio);
  // Sent: the ID torque plus c q̈ (the QP itself is the same with and without).
  auto setup = StandSetup();
  Controller plain(setup, IdentityOrder());
  setup.tau_per_qdd = ActuatorFeedForward<Model>(0.0, 20.0, 20.0);
  Controller compensated(setup, IdentityOrder());
  StandingInput in(setup);
  in.joints[hip].state.velocity_rad_per_s = 0.5f;  // something for the QP to accelerate
  std::vector<hal::JointCommand> a(kNj), b(kNj);
  int checked = 0;
  for (int i = 0; i < 5; ++i) {
    plain.Compute(in.input, a);
    compensated.Compute(in.input, b);
  }
  const auto& qdd = compensated.LastOutputs().qdd;
  for (int k = 0; k < kNj; ++k) {
    const auto ku = static_cast<size_t>(k);
    const double expected = a[ku].feedforward_torque_Nm + setup.tau_per_qdd[ku] * qdd(6 + k);
    if (std::abs(expected) >= Model::kJoints[ku].torque_limit) continue;  // clamped by the output stage
    EXPECT_NEAR(b[ku].feedforward_torque_Nm, expected, 1e-3 + 1e-5 * std::abs(expected)) << Model::kJoints[ku].name;
    if (std::abs(setup.tau_per_qdd[ku] * qdd(6 + k)) > 0.01) ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(WholeBodyRobotController, TheTorqueLeadLeadsWhatIsSentAndAllocatesNothing) {
  // The lags from the model's actuator data: 2 zeta sqrt(J_r N^2 / (k (1 + kp)))
  // on a series-elastic joint, none on a rigid one.
  const auto lag = ForceLoopLag<Model>(8.0, 0.8, 0.5);
  const auto hip = static_cast<size_t>(JointIndex("l_hip_pitch"));
  const auto waist = static_cast<size_t>(JointIndex("waist_pitch"));
  const auto& jh = Model::kJoints[hip];
  EXPECT_DOUBLE_EQ(lag[hip], 0.5 * 1.6 * std::sqrt(jh.rotor_inertia * jh.gear_ratio * jh.gear_ratio /
                                                   (jh.spring_stiffness * 9.0)));
  EXPECT_GT(lag[hip], 0.005);  // 19 ms for the whole lag: the default robot's hip
  EXPECT_EQ(lag[waist], 0.0);
  // Sent: plain in the first tick (the lead starts from its input), then
  // plain + (T / T_f)(tau - its low-pass): the led controller's QP sees the
  // same inputs, so its torques are the plain one's and the lead can be
  // recomputed from them.
  auto setup = StandSetup();
  Controller plain(setup, IdentityOrder());
  setup.tau_lead_s = lag;
  setup.tau_lead_filter_s = 0.002;
  Controller led(setup, IdentityOrder());
  ASSERT_TRUE(led.ConfigOk()) << led.ConfigError();
  StandingInput in(setup);
  in.joints[hip].state.velocity_rad_per_s = 0.5f;
  std::vector<hal::JointCommand> a(kNj), b(kNj);
  const double alpha = setup.controller.dt / (0.002 + setup.controller.dt), gain = lag[hip] / 0.002;
  double low_pass = 0.0, moved = 0.0;
  for (int i = 0; i < 6; ++i) {
    plain.Compute(in.input, a);
    led.Compute(in.input, b);
    const double x = a[hip].feedforward_torque_Nm;
    low_pass = i == 0 ? x : low_pass + alpha * (x - low_pass);
    EXPECT_NEAR(b[hip].feedforward_torque_Nm, x + gain * (x - low_pass), 1e-3) << i;
    EXPECT_FLOAT_EQ(b[waist].feedforward_torque_Nm, a[waist].feedforward_torque_Nm) << i;
    moved = std::max(moved, std::abs(static_cast<double>(b[hip].feedforward_torque_Nm - a[hip].feedforward_torque_Nm)));
  }
  EXPECT_GT(moved, 1e-3);  // the QP's torques changed, and the lead with them
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) led.Compute(in.input, b);
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_TRUE(AllFinite(b));
  // The QP's safe output (every joint at 15 rad/s: the position limits'
  // rows cannot all be met; decayed torques, q̈ = 0) is sent as it is, not
  // led: a lead would turn its decay into a reversal.
  for (int i = 0; i < 10; ++i) plain.Compute(in.input, a);
  for (int k = 0; k < kNj; ++k) in.joints[static_cast<size_t>(k)].state.velocity_rad_per_s = 15.0f;
  int safe_ticks = 0;
  for (int i = 0; i < 3; ++i) {
    plain.Compute(in.input, a);
    led.Compute(in.input, b);
    if (!led.LastOutputs().safe_output) continue;
    ++safe_ticks;
    for (int k = 0; k < kNj; ++k) {
      EXPECT_FLOAT_EQ(b[static_cast<size_t>(k)].feedforward_torque_Nm, a[static_cast<size_t>(k)].feedforward_torque_Nm)
          << Model::kJoints[static_cast<size_t>(k)].name << " tick " << i;
    }
  }
  EXPECT_GT(safe_ticks, 0) << "the bad velocity did not reach the QP's safe output";
  // A lead it cannot run is a configuration error, not a silent default.
  setup.tau_lead_s[hip] = -0.01;
  const Controller refused(setup, IdentityOrder());
  EXPECT_FALSE(refused.ConfigOk());
  EXPECT_NE(std::string(refused.ConfigError()).find("torque lead"), std::string::npos);
}

TEST(WholeBodyRobotController, ComputeDoesNotAllocate) {
  const auto setup = StandSetup();
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  for (int i = 0; i < 3; ++i) controller.Compute(in.input, commands);
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) controller.Compute(in.input, commands);
  EXPECT_EQ(counter.Count(), 0u);
}

}  // namespace
}  // namespace wbc::central
