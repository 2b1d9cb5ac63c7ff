// Footholds on unmodelled terrain (terrain_footholds.hpp) and the step
// machine's foothold update: the plane under a landed sole, a planned
// foothold moved onto it (height and tilt, yaw kept), the deadbands that
// keep flat ground untouched, the bounds, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "control/behaviour/step_state_machine.hpp"
#include "control/behaviour/terrain_footholds.hpp"

namespace wbc::behaviour {
namespace {

SolePose Pose(const Eigen::Vector3d& p, double roll, double pitch, double yaw) {
  SolePose s;
  s.p_W = p;
  s.q_W = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  return s;
}

TEST(BehaviourTerrainFootholds, UphillSlopeRaisesAndTiltsTheFootholdsAhead) {
  // A sole on a 5 deg incline rising along +x (pitched nose up: -5 deg about y).
  const double a = 5.0 * M_PI / 180.0;
  TerrainFootholdConfig config;
  config.enabled = true;
  GroundPlane ground;
  ASSERT_TRUE(GroundUnderSole(Pose({0.3, 0.1, 0.01}, 0.0, -a, 0.0), config, ground));
  EXPECT_NEAR(ground.n_W.x(), -std::sin(a), 1e-12);
  EXPECT_NEAR(ground.n_W.z(), std::cos(a), 1e-12);
  // 0.35 m further and 0.2 m to the side: 0.35 tan(5 deg) higher.
  const SolePose planned = Pose({0.65, -0.1, 0.0}, 0.0, 0.0, 0.0);
  const SolePose moved = FootholdOnGround(planned, ground, config);
  EXPECT_NEAR(moved.p_W.z(), 0.01 + 0.35 * std::tan(a), 1e-9);
  EXPECT_DOUBLE_EQ(moved.p_W.x(), 0.65);
  EXPECT_DOUBLE_EQ(moved.p_W.y(), -0.1);
  // The sole lies in the plane: its normal is the plane's.
  EXPECT_LT((moved.q_W * Eigen::Vector3d::UnitZ() - ground.n_W).norm(), 1e-9);
}

TEST(BehaviourTerrainFootholds, YawIsKeptOnATiltedPlane) {
  TerrainFootholdConfig config;
  GroundPlane ground;
  ASSERT_TRUE(GroundUnderSole(Pose({0.0, 0.0, 0.0}, 0.08, 0.0, 0.3), config, ground));  // rolled 4.6 deg
  const SolePose moved = FootholdOnGround(Pose({0.2, 0.0, 0.0}, 0.0, 0.0, 0.6), ground, config);
  EXPECT_NEAR(Yaw(moved.q_W), 0.6, 0.01);
  EXPECT_LT((moved.q_W * Eigen::Vector3d::UnitZ() - ground.n_W).norm(), 1e-9);
  EXPECT_NEAR(moved.q_W.norm(), 1.0, 1e-12);
}

TEST(BehaviourTerrainFootholds, ALevelStepMovesTheFootholdsByItsHeight) {
  TerrainFootholdConfig config;
  GroundPlane ground;
  ASSERT_TRUE(GroundUnderSole(Pose({0.5, 0.1, 0.01}, 0.0, 0.0, 0.0), config, ground));
  const SolePose planned = Pose({0.85, -0.1, 0.0}, 0.0, 0.0, 0.2);
  const SolePose moved = FootholdOnGround(planned, ground, config);
  EXPECT_NEAR(moved.p_W.z(), 0.01, 1e-12);
  EXPECT_TRUE(moved.q_W.isApprox(planned.q_W));  // level: the orientation as planned
}

TEST(BehaviourTerrainFootholds, DeadbandsKeepFlatGroundAsPlanned) {
  // Sub-millimetre kinematic noise and a sole tilted by less than the
  // deadband change nothing.
  TerrainFootholdConfig config;
  GroundPlane ground;
  ASSERT_TRUE(GroundUnderSole(Pose({0.3, 0.1, 0.0008}, 0.02, -0.025, 0.0), config, ground));
  EXPECT_EQ(ground.n_W, Eigen::Vector3d::UnitZ());
  const SolePose planned = Pose({0.65, -0.1, 0.0}, 0.0, 0.0, 0.1);
  const SolePose moved = FootholdOnGround(planned, ground, config);
  EXPECT_EQ(moved.p_W, planned.p_W);
  EXPECT_TRUE(moved.q_W.isApprox(planned.q_W, 1e-15));
  // The 1.5 mm a loaded stance sole sits above the plan on flat ground is
  // the ground the next swing lands on (a slower touchdown, session 13);
  // the foothold stays level.
  ASSERT_TRUE(GroundUnderSole(Pose({0.3, 0.1, 0.0015}, 0.02, -0.025, 0.0), config, ground));
  const SolePose raised = FootholdOnGround(planned, ground, config);
  EXPECT_NEAR(raised.p_W.z(), 0.0015, 1e-12);
  EXPECT_EQ(raised.p_W.head<2>(), planned.p_W.head<2>());
  EXPECT_TRUE(raised.q_W.isApprox(planned.q_W, 1e-15));
}

TEST(BehaviourTerrainFootholds, TiltAndHeightChangeAreBounded) {
  TerrainFootholdConfig config;
  GroundPlane ground;
  // A sole on its edge (30 deg): the plane's tilt is clamped, same direction.
  ASSERT_TRUE(GroundUnderSole(Pose({0.0, 0.0, 0.0}, 0.0, -0.52, 0.0), config, ground));
  EXPECT_NEAR(std::acos(ground.n_W.z()), config.max_tilt_rad, 1e-9);
  EXPECT_LT(ground.n_W.x(), 0.0);
  // Far ahead the plane would be 0.4 m up: the foothold moves by at most max_height_change_m.
  const SolePose moved = FootholdOnGround(Pose({2.0, 0.0, 0.0}, 0.0, 0.0, 0.0), ground, config);
  EXPECT_NEAR(moved.p_W.z(), config.max_height_change_m, 1e-12);
}

TEST(BehaviourTerrainFootholds, RefusesBadSoles) {
  TerrainFootholdConfig config;
  GroundPlane ground;
  ground.p_W = Eigen::Vector3d(1, 2, 3);
  SolePose nan = Pose({0, 0, 0}, 0, 0, 0);
  nan.p_W.x() = std::nan("");
  EXPECT_FALSE(GroundUnderSole(nan, config, ground));
  EXPECT_FALSE(GroundUnderSole(Pose({0, 0, 0}, M_PI, 0, 0), config, ground));  // upside down
  EXPECT_EQ(ground.p_W, Eigen::Vector3d(1, 2, 3));                              // unchanged
}

TEST(BehaviourTerrainFootholds, MachineMovesOnlyFootholdsNotYetSwinging) {
  StanceFeet feet;
  feet.sole[0].p_W = Eigen::Vector3d(0, 0.1, 0);
  feet.sole[1].p_W = Eigen::Vector3d(0, -0.1, 0);
  GaitTiming timing;
  timing.transfer_duration_s = 0.2;
  timing.swing_duration_s = 0.5;
  FootstepPlan plan;
  ASSERT_TRUE(WalkStraight(feet, 3, 0.2, timing, plan));
  StepStateMachine machine;
  StepMachineConfig config;
  config.contact_ramp_s = 0.05;
  ASSERT_TRUE(machine.Start(plan, config));
  SolePose raised = plan[0].target;
  raised.p_W.z() = 0.01;
  EXPECT_TRUE(machine.SetFoothold(0, raised));  // double support before step 0: still free
  EXPECT_DOUBLE_EQ(machine.Plan()[0].target.p_W.z(), 0.01);
  StepMachineInput in;
  in.dt_s = 1e-3;
  in.knee_pitch_rad = {0.6, 0.6};
  StepMachineOutput out;
  for (int k = 0; k < 1000 && machine.Phase() != StepPhase::kSingleSupport; ++k) machine.Tick(in, out);
  ASSERT_EQ(machine.Phase(), StepPhase::kSingleSupport);
  EXPECT_TRUE(machine.SetFoothold(0, raised));  // the lift-off tick: the swing is built from it now
  machine.Tick(in, out);
  EXPECT_FALSE(machine.SetFoothold(0, plan[0].target));  // swinging: its trajectory is set
  EXPECT_DOUBLE_EQ(machine.Plan()[0].target.p_W.z(), 0.01);
  EXPECT_TRUE(machine.SetFoothold(1, raised));
  EXPECT_FALSE(machine.SetFoothold(3, raised));  // no such step
  SolePose bad = raised;
  bad.q_W.coeffs() << 0.0, 0.0, 0.0, 2.0;  // not unit
  EXPECT_FALSE(machine.SetFoothold(2, bad));
  bad = raised;
  bad.p_W.z() = std::nan("");
  EXPECT_FALSE(machine.SetFoothold(2, bad));
}

}  // namespace
}  // namespace wbc::behaviour
