// The whole-body pipeline behind the RobotController seam, fed synthetic
// cycle inputs (identity CAN order): what it commands before the robot is
// heard from, on a standing state, on a faulted joint and on non-finite
// input, and that Compute allocates nothing once running.
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "codegen/fixed/forward_kinematics.hpp"
#include "codegen/fixed/rnea.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::central {
namespace {

using Model = robots::default_robot::Model;
constexpr int kNj = Model::kNumJoints;
using Controller = WholeBodyRobotController<Model>;

void CopyName(char (&dst)[whole_body::kNameLength], const char* src) {
  std::snprintf(dst, whole_body::kNameLength, "%s", src);
}

// The tasks of a standing robot, as controller.yaml has them, in code: this
// test also runs on aarch64, where the YAML loader is not built.
WholeBodyRobotSetup<Model> StandSetup() {
  WholeBodyRobotSetup<Model> setup;
  whole_body::ControllerConfig& c = setup.controller;
  const int soles[2] = {Model::kFrame_l_sole, Model::kFrame_r_sole};
  const char* names[2] = {"l_sole", "r_sole"};
  c.num_contacts = 2;
  for (int s = 0; s < 2; ++s) {
    whole_body::ContactConfig& k = c.contacts[static_cast<size_t>(s)];
    CopyName(k.name, names[s]);
    k.frame = soles[s];
    k.num_corners = 0;
    for (const auto& p : Model::kContactPoints) {
      if (p.frame != soles[s] || k.num_corners == whole_body::kMaxCorners) continue;
      k.corners[static_cast<size_t>(k.num_corners++)] = {p.p_FC[0], p.p_FC[1], p.p_FC[2]};
    }
    k.friction = 0.7;
    k.max_normal_force = 1500;
  }
  auto add = [&c](const char* name, whole_body::TaskType type, double weight, double kp, double kd) {
    whole_body::TaskConfig& t = c.tasks[static_cast<size_t>(c.num_tasks++)];
    CopyName(t.name, name);
    t.type = type;
    t.weight = weight;
    t.kp.fill(kp);
    t.kd.fill(kd);
    return &t;
  };
  add("com", whole_body::TaskType::kCenterOfMass, 100, 50, 14);
  add("posture", whole_body::TaskType::kPosture, 0.1, 20, 9);
  whole_body::TaskConfig* split = add("split", whole_body::TaskType::kWeightDistribution, 1e-3, 0, 0);
  split->contact = 0;
  split->contact_b = 1;
  add("reg_qdd", whole_body::TaskType::kRegularizeAcceleration, 1e-6, 0, 0);
  add("reg_tau", whole_body::TaskType::kRegularizeTorque, 1e-9, 0, 0);
  add("reg_force", whole_body::TaskType::kRegularizeForce, 1e-9, 0, 0);
  output::JointOutputConfig gains;
  gains.mode = hal::JointMode::kImpedance;
  gains.stiffness_Nm_per_rad = 10;
  gains.damping_Nms_per_rad = 2;
  gains.safe_damping_Nms_per_rad = 3;
  setup.joint_output = output::MakeJointOutputTable<Model>(gains);
  setup.estimator.dt = c.dt;
  setup.estimator.imu_frame = Model::kFrame_imu;
  for (int k = 0; k < kNj; ++k) {
    const std::string name = Model::kJoints[static_cast<size_t>(k)].name;
    double q = 0.0;
    if (name.find("hip_pitch") != std::string::npos || name.find("ankle_pitch") != std::string::npos) q = -0.25;
    if (name.find("knee_pitch") != std::string::npos) q = 0.5;
    setup.posture_rad[static_cast<size_t>(k)] = q;
  }
  return setup;
}

int JointIndex(const std::string& name) {
  for (int k = 0; k < kNj; ++k) {
    if (name == Model::kJoints[static_cast<size_t>(k)].name) return k;
  }
  return -1;
}

std::array<int, kNj> IdentityOrder() {
  std::array<int, kNj> order{};
  for (int k = 0; k < kNj; ++k) order[static_cast<size_t>(k)] = k;
  return order;
}

// A robot standing still on flat ground in its posture: joints, an upright
// IMU that reads gravity, feet loaded.
struct StandingInput {
  std::vector<JointSnapshot> joints = std::vector<JointSnapshot>(kNj);
  std::vector<uint8_t> health = std::vector<uint8_t>(kNj, kJointHealthy);
  RobotInput input;
  explicit StandingInput(const WholeBodyRobotSetup<Model>& setup) {
    for (int k = 0; k < kNj; ++k) {
      JointSnapshot& s = joints[static_cast<size_t>(k)];
      s.state.mode = hal::JointMode::kImpedance;
      s.state.position_rad = static_cast<float>(setup.posture_rad[static_cast<size_t>(k)]);
      s.fresh = true;
      s.ever_received = true;
    }
    input.joints = &joints;
    input.joint_health = &health;
    input.imu.valid = true;
    input.imu.specific_force_I_m_per_s2[2] = 9.81f;
    for (auto& w : input.sole_wrench) {
      w.valid = true;
      w.force_S_N[2] = 300.0f;
    }
  }
};

bool AllFinite(const std::vector<hal::JointCommand>& commands) {
  for (const auto& c : commands) {
    if (!std::isfinite(c.position_rad) || !std::isfinite(c.velocity_rad_per_s) ||
        !std::isfinite(c.feedforward_torque_Nm) || !std::isfinite(c.stiffness_Nm_per_rad) ||
        !std::isfinite(c.damping_Nms_per_rad)) {
      return false;
    }
  }
  return true;
}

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

// Two 0.1 m steps starting two ticks after the command: the short walks these tests tick through.
WalkCommand TwoShortSteps(double transfer_s, double swing_s) {
  WalkCommand walk;
  walk.steps = 2;
  walk.distance = 0.1;
  walk.start_after_s = 0.002;
  walk.timing.transfer_duration_s = transfer_s;
  walk.timing.swing_duration_s = swing_s;
  return walk;
}

// Two 0.1 m steps (0.2 s transfers, 0.2 s swings) asked for and five ticks run: in walk mode.
void StartTwoShortSteps(Controller& controller, const RobotInput& input, std::vector<hal::JointCommand>& commands) {
  ASSERT_TRUE(controller.ConfigOk()) << controller.ConfigError();
  ASSERT_TRUE(controller.Walk(TwoShortSteps(0.2, 0.2)));
  for (int i = 0; i < 5; ++i) controller.Compute(input, commands);
  ASSERT_EQ(controller.Mode(), BehaviourMode::kWalk);
}

// The stand setup with the tasks the walk mode drives: momentum rates and the swing soles.
WholeBodyRobotSetup<Model> WalkSetup() {
  auto setup = StandSetup();
  whole_body::ControllerConfig& c = setup.controller;
  auto task = [&c](const char* name, whole_body::TaskType type, double weight, double kp, double kd, bool enabled) {
    whole_body::TaskConfig& t = c.tasks[static_cast<size_t>(c.num_tasks++)];
    CopyName(t.name, name);
    t.type = type;
    t.weight = weight;
    t.kp.fill(kp);
    t.kd.fill(kd);
    t.enabled = enabled;
    return &t;
  };
  task("linear_momentum", whole_body::TaskType::kLinearMomentumRate, 0.03, 0, 0, false);
  task("angular_momentum", whole_body::TaskType::kAngularMomentumRate, 1e-3, 0, 1, false);
  task("l_swing", whole_body::TaskType::kFramePose, 100, 400, 40, false)->frame = Model::kFrame_l_sole;
  task("r_swing", whole_body::TaskType::kFramePose, 100, 400, 40, false)->frame = Model::kFrame_r_sole;
  return setup;
}

TEST(WholeBodyRobotController, WalkModeStartsStepsAndRefusesWithoutMomentumTasks) {
  const auto setup = WalkSetup();
  Controller controller(setup, IdentityOrder());
  ASSERT_TRUE(controller.ConfigOk()) << controller.ConfigError();
  WalkCommand walk;
  walk.kind = WalkCommand::Kind::kStraight;
  walk.steps = 2;
  walk.distance = 0.1;
  walk.start_after_s = 0.01;
  ASSERT_TRUE(controller.Walk(walk));
  EXPECT_FALSE(controller.Walk(walk));  // one walk at a time
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  for (int i = 0; i < 20; ++i) controller.Compute(in.input, commands);
  EXPECT_EQ(controller.Mode(), BehaviourMode::kWalk);
  EXPECT_EQ(controller.WalkRefs().phase, behaviour::StepPhase::kDoubleSupport);
  EXPECT_TRUE(AllFinite(commands));
  // Without the momentum-rate tasks there is no DCM balance, hence no walk.
  Controller stand_only(StandSetup(), IdentityOrder());
  ASSERT_TRUE(stand_only.Walk(walk));
  for (int i = 0; i < 20; ++i) stand_only.Compute(in.input, commands);
  EXPECT_EQ(stand_only.Mode(), BehaviourMode::kStand);
  EXPECT_EQ(stand_only.WalksRefused(), 1u);
  // A non-finite command is refused outright.
  WalkCommand bad = walk;
  bad.distance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Controller(setup, IdentityOrder()).Walk(bad));
}

TEST(WholeBodyRobotController, WalkTickDoesNotAllocate) {
  // Through double support, lift-off, single support and (the soles read
  // loaded all along) the heel strike and the replan of the next step.
  const auto setup = WalkSetup();
  Controller controller(setup, IdentityOrder());
  const WalkCommand walk = TwoShortSteps(0.1, 0.2);
  ASSERT_TRUE(controller.Walk(walk));
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  for (int i = 0; i < 5; ++i) controller.Compute(in.input, commands);
  ASSERT_EQ(controller.Mode(), BehaviourMode::kWalk);
  const int ticks = 1400;  // 1 s first transfer (stretched from standing), 0.1 s to the heel strike, 0.1 s DS
  uint64_t lift_offs = 0;
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < ticks; ++i) {
    controller.Compute(in.input, commands);
    if (controller.WalkRefs().events & behaviour::kLiftOff) ++lift_offs;
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_GE(controller.Statistics().walk_steps_started, 1u);
  EXPECT_GE(controller.Statistics().walk_heel_strikes, 1u);
  EXPECT_TRUE(AllFinite(commands));
}

TEST(WholeBodyRobotController, WalkDrivesTheContactRampsFromTheStepMachine) {
  // One ramp per foot: the WBC's force-bound ramp is the step machine's
  // (SetContactRamp), zero while the foot swings, through unloading,
  // lift-off and the reloading after the heel strike. The machine runs
  // after the WBC laid out this tick's contacts (its measurement needs the
  // model update), so the QP uses the machine's ramp of the previous tick.
  const auto setup = WalkSetup();
  Controller controller(setup, IdentityOrder());
  const WalkCommand walk = TwoShortSteps(0.2, 0.2);
  ASSERT_TRUE(controller.Walk(walk));
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  int partial = 0, zero = 0;
  bool walked = false;
  std::array<double, 2> previous{1.0, 1.0};
  for (int i = 0; i < 1600; ++i) {
    controller.Compute(in.input, commands);
    if (controller.Mode() != BehaviourMode::kWalk) {
      if (walked) break;  // the walk ended
      continue;
    }
    walked = true;
    for (int s = 0; s < 2; ++s) {
      const auto su = static_cast<size_t>(s);
      const behaviour::FootContact& c = controller.WalkRefs().contacts[su];
      const double expected = previous[su];
      previous[su] = c.mode == behaviour::ContactMode::kSwing ? 0.0 : c.ramp;
      ASSERT_DOUBLE_EQ(controller.LastOutputs().ramp[su], expected) << "tick " << i << " foot " << s;
      if (expected > 0.0 && expected < 1.0) ++partial;
      if (expected == 0.0) ++zero;
    }
  }
  EXPECT_GT(partial, 50);  // the unloading and reloading ramps ran
  EXPECT_GT(zero, 50);     // and a foot swung
}

// The estimator's edge rule (LoadedContacts, estimator_edge_margin_m) reads
// the WHOLE sole even when the QP's CoP box is inset by cop_margin; only the
// partial foothold starts from the inset box. 6e5f5ed had put both on the
// inset box (fixed in fc30c65): then a sole whose measured CoP is 15 mm
// inside its toe edge, 10 mm past the 0.01 m edge margin, was dropped from
// the estimator because it is only 5 mm inside the inset box.
TEST(WholeBodyRobotController, WalkEstimatorEdgeRuleReadsTheWholeSoleNotTheCopBox) {
  auto setup = WalkSetup();
  for (int s = 0; s < 2; ++s) setup.controller.contacts[static_cast<size_t>(s)].cop_margin = 0.01;
  ASSERT_DOUBLE_EQ(setup.walking.estimator_edge_margin_m, 0.01);
  const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(setup.controller.contacts[0]);
  for (const double inside_m : {0.015, 0.005}) {
    Controller controller(setup, IdentityOrder());
    ASSERT_TRUE(controller.ConfigOk()) << controller.ConfigError();
    WalkCommand walk;
    walk.steps = 2;
    walk.distance = 0.1;
    walk.start_after_s = 0.002;
    ASSERT_TRUE(controller.Walk(walk));
    StandingInput in(setup);
    // Left sole: CoP inside_m behind its toe edge (x = -τy / fz); right sole: CoP at its origin.
    const double fz = in.input.sole_wrench[0].force_S_N[2];
    in.input.sole_wrench[0].torque_S_Nm[1] = static_cast<float>(-(sole.x_max - inside_m) * fz);
    std::vector<hal::JointCommand> commands(kNj);
    for (int i = 0; i < 30; ++i) controller.Compute(in.input, commands);
    ASSERT_EQ(controller.Mode(), BehaviourMode::kWalk);
    ASSERT_EQ(controller.WalkRefs().phase, behaviour::StepPhase::kDoubleSupport);
    // 15 mm inside the sole: standing on it; 5 mm: on its edge (the rule is live).
    EXPECT_EQ(controller.EstimatorFeet()[0], inside_m > 0.01) << inside_m;
    EXPECT_TRUE(controller.EstimatorFeet()[1]) << inside_m;
  }
}

// Reactive toe-off in the pipeline: a trailing knee outside its soft range
// (the posture's 0.5 rad under a soft minimum of 0.6) takes that foot
// through kToeShifted and kToePivot in double support, and the WBC really
// gets them: the QP's CoP of that sole on the toe strip, then the sole
// pivoting about its toe edge with its CoP on it; the pivoting foot is no
// estimator foot; back to flat soles once it swings; nothing allocated.
void WalkThroughToeOffs(const WholeBodyRobotSetup<Model>& setup) {
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  std::vector<hal::JointCommand> commands(kNj);
  ASSERT_NO_FATAL_FAILURE(StartTwoShortSteps(controller, in.input, commands));
  const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(setup.controller.contacts[0]);
  const double strip_x_min = sole.x_max - setup.walking.toe_off.toe_strip_m;
  int shifted = 0, pivoted = 0, flat_again = 0;
  std::array<behaviour::ContactMode, 2> previous{behaviour::ContactMode::kFull, behaviour::ContactMode::kFull};
  std::array<bool, 2> swung_after_toe_off{false, false};
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 1600 && controller.Mode() == BehaviourMode::kWalk; ++i) {
    controller.Compute(in.input, commands);
    const auto& o = controller.LastOutputs();
    for (int s = 0; s < 2; ++s) {
      const auto su = static_cast<size_t>(s);
      // The QP of this tick ran on the contact lines and boxes the machine
      // gave this tick (Outputs::pivoting: the rows this solve used).
      const behaviour::ContactMode mode = controller.WalkRefs().contacts[su].mode;
      const bool loaded = o.active[su] && o.wrench_local[su](2) > 1.0;
      if (mode == behaviour::ContactMode::kToeShifted && loaded) {
        ++shifted;
        EXPECT_FALSE(o.pivoting[su]) << i;
        EXPECT_GE(o.cop[su].x(), strip_x_min - 1e-6) << "tick " << i << " foot " << s;
      }
      if (mode == behaviour::ContactMode::kToePivot && o.active[su]) {
        EXPECT_TRUE(o.pivoting[su]) << i;
        if (loaded) {
          ++pivoted;
          EXPECT_NEAR(o.cop[su].x(), sole.x_max, 1e-6) << "tick " << i << " foot " << s;
        }
      }
      if (mode == behaviour::ContactMode::kSwing && previous[su] == behaviour::ContactMode::kToePivot) {
        swung_after_toe_off[su] = true;
      }
      if (swung_after_toe_off[su] && previous[su] == behaviour::ContactMode::kFull && o.active[su]) {
        EXPECT_FALSE(o.pivoting[su]) << i;  // landed: a flat sole again
        ++flat_again;
      }
      if (mode == behaviour::ContactMode::kToePivot) {
        EXPECT_FALSE(controller.EstimatorFeet()[su]) << i;
      }
      previous[su] = mode;
    }
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_GT(shifted, 20);   // toe_pivot_delay_s = 50 ms of toe strip
  EXPECT_GT(pivoted, 100);  // then the pivot, to the lift-off
  EXPECT_GT(flat_again, 50);  // the landed foot is flat again
  EXPECT_GE(controller.Statistics().walk_toe_offs, 2u);
  EXPECT_GE(controller.Statistics().walk_toe_pivots, 2u);
  EXPECT_TRUE(AllFinite(commands));
}

WholeBodyRobotSetup<Model> ToeOffSetup() {
  auto setup = WalkSetup();
  setup.walking.machine.enable_toe_off = true;
  setup.walking.machine.knee_soft_min_rad = 0.6;
  return setup;
}

TEST(WholeBodyRobotController, WalkToeOffShiftsThenPivotsTheTrailingSole) { WalkThroughToeOffs(ToeOffSetup()); }

// The landing soles' edge contacts on, any pitch counting (tilt -1: the
// level test input), for `window_s` after each swing; no partial foothold
// (the test inputs keep the CoP on the toes, which would cut the boxes).
WholeBodyRobotSetup<Model> WithLandingEdgeContacts(WholeBodyRobotSetup<Model> setup, double window_s) {
  setup.walking.edge_contact.enabled = true;
  setup.walking.edge_contact.tilt_rad = -1.0;
  setup.walking.edge_contact.landing_window_s = window_s;
  setup.walking.partial_foothold.enabled = false;
  return setup;
}

// The same with the landing soles' edge contacts on, their landing window
// reaching into the trailing sole's toe-off (tilt -1: the level input counts
// as pitched): the toe-off keeps its toe strip and pivot line (the pipeline
// applies it after the edge contacts, so a box narrowed beside a landing
// pivot cannot replace them).
TEST(WholeBodyRobotController, WalkToeOffKeepsItsToeStripBesideALandingPivot) {
  WalkThroughToeOffs(WithLandingEdgeContacts(ToeOffSetup(), 0.2));
}

// A landing sole the F/T sensor reads on its toe edge (edge_contact.hpp;
// tilt -1: the level test input counts as pitched) is a line contact at
// the toe for the landing window: the QP's CoP of that sole on the edge,
// the other sole's CoP kept other_sole_margin_m off its edges meanwhile,
// then a flat sole again; the feet that did not swing never pivot; nothing
// allocated.
TEST(WholeBodyRobotController, WalkLandingOnTheToeEdgeIsALineContactForTheLandingWindow) {
  const auto setup = WithLandingEdgeContacts(WalkSetup(), 0.05);
  Controller controller(setup, IdentityOrder());
  StandingInput in(setup);
  const whole_body::SoleRectangle sole = whole_body::SoleRectangleOf(setup.controller.contacts[0]);
  for (auto& w : in.input.sole_wrench) w.torque_S_Nm[1] = static_cast<float>(-(sole.x_max - 0.002) * w.force_S_N[2]);
  std::vector<hal::JointCommand> commands(kNj);
  ASSERT_NO_FATAL_FAILURE(StartTwoShortSteps(controller, in.input, commands));
  std::array<bool, 2> swung{false, false};
  std::array<int, 2> pivot_ticks{0, 0};
  int pivots_before_a_swing = 0, flat_after_landing = 0, narrowed_ticks = 0;
  const whole_body::SoleRectangle cop_box = whole_body::CopRectangleOf(setup.controller.contacts[0]);
  const double margin = setup.walking.edge_contact.other_sole_margin_m;
  ASSERT_GT(margin, 0.0);
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 1600 && controller.Mode() == BehaviourMode::kWalk; ++i) {
    controller.Compute(in.input, commands);
    const auto& o = controller.LastOutputs();
    for (int s = 0; s < 2; ++s) {
      const auto su = static_cast<size_t>(s);
      if (controller.WalkRefs().contacts[su].mode == behaviour::ContactMode::kSwing) swung[su] = true;
      if (!o.active[su]) continue;
      // The sole beside a landing one keeps its CoP other_sole_margin_m off its edges.
      const auto ou = static_cast<size_t>(1 - s);
      if (o.pivoting[ou] && !o.pivoting[su] && o.wrench_local[su](2) > 1.0) {
        ++narrowed_ticks;
        EXPECT_LE(o.cop[su].x(), cop_box.x_max - margin + 1e-6) << "tick " << i << " foot " << s;
        EXPECT_GE(o.cop[su].x(), cop_box.x_min + margin - 1e-6) << "tick " << i << " foot " << s;
      }
      if (o.pivoting[su]) {
        if (!swung[su]) ++pivots_before_a_swing;
        ++pivot_ticks[su];
        if (o.wrench_local[su](2) > 1.0) {
          EXPECT_NEAR(o.cop[su].x(), sole.x_max, 1e-6) << "tick " << i << " foot " << s << " status " << static_cast<int>(o.status) << " fz " << o.wrench_local[su](2) << " phase " << static_cast<int>(controller.WalkRefs().phase) << " mode " << static_cast<int>(controller.WalkRefs().contacts[su].mode) << " ticks " << pivot_ticks[su];
        }
      } else if (swung[su] && pivot_ticks[su] > 0) {
        ++flat_after_landing;
      }
    }
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(pivots_before_a_swing, 0);
  for (int s = 0; s < 2; ++s) {
    // One landing each, 50 ms of 1 ms ticks (the QP sees the line from the tick after it is set).
    EXPECT_GE(pivot_ticks[static_cast<size_t>(s)], 45) << s;
    EXPECT_LE(pivot_ticks[static_cast<size_t>(s)], 51) << s;
  }
  EXPECT_GT(flat_after_landing, 50);
  EXPECT_GT(narrowed_ticks, 80);
  EXPECT_EQ(controller.Statistics().walk_edge_pivots, 2u);
  EXPECT_TRUE(AllFinite(commands));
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
