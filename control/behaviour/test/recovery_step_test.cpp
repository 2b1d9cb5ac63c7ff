// The recovery step (recovery_step.hpp): a lift-off whose stance sole cannot
// hold the measured DCM gets a shorter swing to a foothold moved with the
// predicted DCM error, clamped to the reach box; the step machine runs the
// shortened swing (its heel-strike window follows it).
#include <gtest/gtest.h>

#include <cmath>

#include "control/behaviour/recovery_step.hpp"
#include "control/behaviour/step_state_machine.hpp"

namespace wbc::behaviour {
namespace {

// The default robot's sole as a CoP box (robot.yaml contact corners: 0.24 x 0.12 m).
constexpr CopBox kSole{-0.12, 0.12, -0.06, 0.06};

RecoveryStepConfig Enabled() {
  RecoveryStepConfig c;
  c.enabled = true;
  c.stance_margin_m = 0.01;
  c.min_swing_s = 0.7;
  c.foothold_gain = 1.0;
  c.reach_x_min_m = -0.3;
  c.reach_x_max_m = 0.4;
  c.reach_y_min_m = 0.15;
  c.reach_y_max_m = 0.4;
  c.stance_cop_box_S = {kSole, kSole};
  return c;
}

// The left foot swings from beside the right stance foot (y = -0.1) to
// 0.175 m ahead; the plan's CoP and DCM are on the stance sole's centre.
RecoveryStepInput LeftSwing() {
  RecoveryStepInput in;
  in.stance_W.p_W = Eigen::Vector3d(0.35, -0.1, 0.0);
  in.swing_foot = Foot::kLeft;
  in.target_W.p_W = Eigen::Vector3d(0.525, 0.1, 0.0);
  in.swing_duration_s = 2.8;
  in.omega = 3.4;
  in.xi_ref_W = Eigen::Vector2d(0.35, -0.1);
  in.cop_ref_W = Eigen::Vector2d(0.35, -0.1);
  in.xi_ref_touchdown_W = Eigen::Vector2d(0.40, -0.05);
  in.xi_measured_W = in.xi_ref_W;
  return in;
}

TEST(BehaviourRecoveryStep, AStanceThatCanHoldTheDcmKeepsThePlannedStep) {
  RecoveryStepInput in = LeftSwing();
  in.xi_measured_W += Eigen::Vector2d(0.03, 0.04);  // p_hold 40 mm inwards: inside the 50 mm inset box
  const RecoveryStepDecision d = DecideRecoveryStep(in, Enabled());
  EXPECT_FALSE(d.recover);
  EXPECT_NEAR(d.excess_m, -0.01, 1e-12);  // 10 mm inside the inset box
  EXPECT_DOUBLE_EQ(d.swing_duration_s, 2.8);
  EXPECT_TRUE(d.target_W.p_W.isApprox(in.target_W.p_W));
}

TEST(BehaviourRecoveryStep, ADcmBeyondTheStanceSoleShortensTheSwingAndMovesTheFoothold) {
  // Seed 3 of walk_step_up at its lift-off: the DCM 71 mm inwards of the
  // stance sole's centre and 27 mm short of the plan's.
  RecoveryStepInput in = LeftSwing();
  in.xi_measured_W += Eigen::Vector2d(-0.027, 0.071);
  RecoveryStepConfig c = Enabled();
  c.min_swing_s = 0.5;  // (with 0.7 s the foothold would be at the reach box's edge)
  const RecoveryStepDecision d = DecideRecoveryStep(in, c);
  ASSERT_TRUE(d.recover);
  EXPECT_NEAR(d.excess_m, 0.021, 1e-12);  // beyond the inner edge's 50 mm inset
  EXPECT_DOUBLE_EQ(d.swing_duration_s, 0.5);
  // The predicted DCM at the touchdown: the CoP held at (-0.027, 0.05) on
  // the sole, the rest grows by exp(omega T).
  const double g = std::exp(3.4 * 0.5);
  const Eigen::Vector2d p_sat(0.35 - 0.027, -0.1 + 0.05);
  const Eigen::Vector2d xi_T = p_sat + g * (Eigen::Vector2d(0.35 - 0.027, -0.1 + 0.071) - p_sat);
  const Eigen::Vector2d expected = Eigen::Vector2d(0.525, 0.1) + (xi_T - in.xi_ref_touchdown_W);
  EXPECT_NEAR(d.target_W.p_W.x(), expected.x(), 1e-9);
  EXPECT_NEAR(d.target_W.p_W.y(), expected.y(), 1e-9);
  EXPECT_LT(d.target_W.p_W.x(), 0.525);  // back, with the DCM
  EXPECT_GT(d.target_W.p_W.y(), 0.1);    // out to the side the DCM runs to
  EXPECT_TRUE(d.foothold_shift_W.isApprox(d.target_W.p_W.head<2>() - in.target_W.p_W.head<2>()));
}

TEST(BehaviourRecoveryStep, TheFootholdStaysInTheReachBoxAndNeverCrossesTheStanceFoot) {
  RecoveryStepInput in = LeftSwing();
  // Far out to the left and forward: clamped to the box's outer corner.
  in.xi_measured_W += Eigen::Vector2d(0.3, 0.3);
  RecoveryStepDecision d = DecideRecoveryStep(in, Enabled());
  ASSERT_TRUE(d.recover);
  EXPECT_NEAR(d.target_W.p_W.x(), 0.35 + 0.4, 1e-12);
  EXPECT_NEAR(d.target_W.p_W.y(), -0.1 + 0.4, 1e-12);
  // To the right (the stance foot's outer side): the left foot stops
  // reach_y_min_m to the left of the stance sole instead of crossing it.
  in = LeftSwing();
  in.xi_measured_W += Eigen::Vector2d(0.0, -0.2);
  d = DecideRecoveryStep(in, Enabled());
  ASSERT_TRUE(d.recover);
  EXPECT_NEAR(d.target_W.p_W.y(), -0.1 + 0.15, 1e-12);
  // The same for a right swing (the box mirrored) with the stance yawed by 90 deg:
  // the left stance's y axis is world -x, so "to the right of it" is world +x.
  in = LeftSwing();
  in.swing_foot = Foot::kRight;
  in.stance_W.p_W = Eigen::Vector3d(0.0, 0.0, 0.0);
  in.stance_W.q_W = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  in.target_W.p_W = Eigen::Vector3d(0.2, 0.175, 0.0);
  in.cop_ref_W.setZero();
  in.xi_ref_W.setZero();
  in.xi_ref_touchdown_W = Eigen::Vector2d(0.1, 0.1);
  in.xi_measured_W = Eigen::Vector2d(-0.2, 0.0);  // towards the stance's left: its inner side is its right
  d = DecideRecoveryStep(in, Enabled());
  ASSERT_TRUE(d.recover);
  EXPECT_NEAR(d.target_W.p_W.x(), 0.15, 1e-12);  // reach_y_min_m to the stance's right, not across it
}

TEST(BehaviourRecoveryStep, AFootholdOnASlopeStaysOnItsPlane) {
  RecoveryStepInput in = LeftSwing();
  const double slope = 0.1;  // the target sole pitched: uphill along +x
  in.target_W.q_W = Eigen::Quaterniond(Eigen::AngleAxisd(-slope, Eigen::Vector3d::UnitY()));
  in.xi_measured_W += Eigen::Vector2d(-0.05, 0.071);
  const RecoveryStepDecision d = DecideRecoveryStep(in, Enabled());
  ASSERT_TRUE(d.recover);
  const double dx = d.foothold_shift_W.x();
  EXPECT_LT(dx, 0.0);
  EXPECT_NEAR(d.target_W.p_W.z(), std::tan(slope) * dx, 1e-9);
}

TEST(BehaviourRecoveryStep, OffOrBadInputKeepsThePlan) {
  RecoveryStepInput in = LeftSwing();
  in.xi_measured_W += Eigen::Vector2d(0.0, 0.2);
  RecoveryStepConfig c = Enabled();
  c.enabled = false;
  EXPECT_FALSE(DecideRecoveryStep(in, c).recover);
  EXPECT_TRUE(std::isnan(DecideRecoveryStep(in, c).excess_m));  // not tested, not "on the box's edge"
  c = Enabled();
  c.stance_cop_box_S[static_cast<std::size_t>(Index(Foot::kRight))] = CopBox{};  // not configured
  EXPECT_FALSE(DecideRecoveryStep(in, c).recover);
  EXPECT_TRUE(std::isnan(DecideRecoveryStep(in, c).excess_m));
  RecoveryStepInput bad = in;
  bad.xi_measured_W.x() = std::nan("");
  EXPECT_FALSE(DecideRecoveryStep(bad, Enabled()).recover);
  bad = in;
  bad.omega = 0.0;
  EXPECT_FALSE(DecideRecoveryStep(bad, Enabled()).recover);
  const RecoveryStepDecision d = DecideRecoveryStep(bad, Enabled());
  EXPECT_TRUE(d.target_W.p_W.isApprox(in.target_W.p_W));
  EXPECT_DOUBLE_EQ(d.swing_duration_s, 2.8);
  // The gain 0 keeps the foothold and only shortens the swing.
  c = Enabled();
  c.foothold_gain = 0.0;
  const RecoveryStepDecision t = DecideRecoveryStep(in, c);
  ASSERT_TRUE(t.recover);
  EXPECT_DOUBLE_EQ(t.swing_duration_s, 0.7);
  EXPECT_TRUE(t.target_W.p_W.isApprox(in.target_W.p_W));
}

TEST(BehaviourRecoveryStep, TheStepMachineRunsTheShortenedSwing) {
  FootstepPlan plan;
  plan.num_steps = 2;
  plan.steps[0].swing_foot = Foot::kLeft;
  plan.steps[0].target.p_W = Eigen::Vector3d(0.2, 0.1, 0.0);
  plan.steps[0].transfer_duration_s = 0.5;
  plan.steps[0].swing_duration_s = 2.0;
  plan.steps[1] = plan.steps[0];
  plan.steps[1].swing_foot = Foot::kRight;
  plan.steps[1].target.p_W = Eigen::Vector3d(0.4, -0.1, 0.0);
  StepMachineConfig config;
  StepStateMachine m;
  ASSERT_TRUE(m.Start(plan, config));
  StepMachineInput in;
  in.dt_s = 0.01;
  in.sole_force_z_N = {300.0, 300.0};
  in.knee_pitch_rad = {0.6, 0.6};
  StepMachineOutput out;
  for (int i = 0; i < 200 && out.phase != StepPhase::kSingleSupport; ++i) m.Tick(in, out);
  ASSERT_EQ(out.phase, StepPhase::kSingleSupport);
  ASSERT_NE(out.events & kLiftOff, 0u);
  // In the lift-off tick the swing may still be changed; later not.
  EXPECT_FALSE(m.SetSwingDuration(0, 0.0));
  EXPECT_FALSE(m.SetSwingDuration(0, std::nan("")));
  EXPECT_TRUE(m.SetSwingDuration(0, 0.6));
  in.sole_force_z_N = {0.0, 600.0};
  m.Tick(in, out);
  EXPECT_DOUBLE_EQ(out.phase_duration_s, 0.6);
  EXPECT_FALSE(m.SetSwingDuration(0, 2.0));  // swinging: too late
  EXPECT_TRUE(m.SetSwingDuration(1, 1.5));   // the next step is still free
  // A load at 0.35 s is past half of the 0.6 s swing: a heel strike, on time
  // by the new duration at 0.6 s (with the planned 2 s it would not count before 1 s).
  for (int i = 0; i < 33; ++i) m.Tick(in, out);
  EXPECT_EQ(out.phase, StepPhase::kSingleSupport);
  in.sole_force_z_N = {300.0, 300.0};
  m.Tick(in, out);
  EXPECT_EQ(out.phase, StepPhase::kDoubleSupport);
  EXPECT_NE(out.events & kHeelStrikeEarly, 0u);
  EXPECT_DOUBLE_EQ(m.Plan()[0].swing_duration_s, 0.6);
  EXPECT_DOUBLE_EQ(m.Plan()[1].swing_duration_s, 1.5);
}

TEST(BehaviourRecoveryStep, ASwingUnderWayCanBeRetargetedButNotIntoThePast) {
  FootstepPlan plan;
  plan.num_steps = 1;
  plan.steps[0].swing_foot = Foot::kLeft;
  plan.steps[0].target.p_W = Eigen::Vector3d(0.2, 0.1, 0.0);
  plan.steps[0].transfer_duration_s = 0.5;
  plan.steps[0].swing_duration_s = 2.0;
  StepStateMachine m;
  SolePose target;
  target.p_W = Eigen::Vector3d(0.1, 0.3, 0.0);
  EXPECT_FALSE(m.RetargetSwing(1.0, target));  // not started
  ASSERT_TRUE(m.Start(plan, StepMachineConfig{}));
  StepMachineInput in;
  in.dt_s = 0.01;
  in.sole_force_z_N = {300.0, 300.0};
  StepMachineOutput out;
  EXPECT_FALSE(m.RetargetSwing(1.0, target));  // double support
  for (int i = 0; i < 200 && out.phase != StepPhase::kSingleSupport; ++i) m.Tick(in, out);
  ASSERT_EQ(out.phase, StepPhase::kSingleSupport);
  in.sole_force_z_N = {0.0, 600.0};
  for (int i = 0; i < 50; ++i) m.Tick(in, out);  // 0.5 s into the swing
  EXPECT_FALSE(m.RetargetSwing(0.4, target));    // would have ended already
  SolePose bad = target;
  bad.p_W.x() = std::nan("");
  EXPECT_FALSE(m.RetargetSwing(1.0, bad));
  EXPECT_TRUE(m.RetargetSwing(1.0, target));
  EXPECT_TRUE(m.Plan()[0].target.p_W.isApprox(target.p_W));
  m.Tick(in, out);
  EXPECT_DOUBLE_EQ(out.phase_duration_s, 1.0);
  // Past the new end the machine counts the swing late.
  for (int i = 0; i < 50; ++i) m.Tick(in, out);
  EXPECT_TRUE(out.late);
}

}  // namespace
}  // namespace wbc::behaviour
