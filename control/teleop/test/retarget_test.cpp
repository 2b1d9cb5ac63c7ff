// Retargeting (joint map, torso sum, variation, limits, rate, waist ratio,
// CoM normalised offset), footstep retargeting on the synthetic four steps,
// the support polygon, the ZMP correction on a LIPM (the ZMP stays in the
// polygon with it and leaves without; a LIPM plant that can only produce a
// ZMP inside the polygon falls without it), the state machine, and the
// session (bad input never reaches the command, the stream stopping makes
// it hold the safe posture, no allocation per tick).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "control/teleop/synthetic_motion.hpp"
#include "control/teleop/teleop_session.hpp"
#include "tests/harness/allocation_counter.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::teleop {
namespace {

// A 6-joint robot: 0 waist_pitch, 1 neck_yaw, 2 l_shoulder_pitch, 3 l_elbow, 4 r_shoulder_roll, 5 knee (unmapped).
RetargetConfig SmallRobot() {
  RetargetConfig c;
  c.num_robot_joints = 6;
  for (int j = 0; j < 6; ++j) {
    c.lower_rad[j] = -2.0;
    c.upper_rad[j] = 2.0;
    c.velocity_limit_rps[j] = 100.0;
  }
  c.upper_rad[0] = 0.5;  // the waist bends forward only so far
  const auto add = [&](int robot, std::initializer_list<HumanJoint> human, EulerAxis axis, UpperBodyGroup group) {
    JointMapEntry& e = c.map[c.num_map++];
    e.robot_joint = robot;
    for (const HumanJoint h : human) e.human_joints[e.num_human_joints++] = Index(h);
    e.axis = axis;
    e.group = group;
  };
  add(0, {HumanJoint::kL5S1, HumanJoint::kL4L3, HumanJoint::kL1T12, HumanJoint::kT9T8}, EulerAxis::kPitch,
      UpperBodyGroup::kTorso);
  add(1, {HumanJoint::kT1C7, HumanJoint::kC1Head}, EulerAxis::kYaw, UpperBodyGroup::kHead);
  add(2, {HumanJoint::kLeftShoulder}, EulerAxis::kPitch, UpperBodyGroup::kLeftArm);
  add(3, {HumanJoint::kLeftElbow}, EulerAxis::kPitch, UpperBodyGroup::kLeftArm);
  add(4, {HumanJoint::kRightShoulder}, EulerAxis::kRoll, UpperBodyGroup::kRightArm);
  return c;
}

RobotStart SmallRobotStart() {
  RobotStart r;
  r.posture_rad[3] = -0.3;
  r.posture_rad[5] = 0.4;
  r.base_height_m = 0.6;
  r.half_sole_distance_m = 0.1;
  return r;
}

HumanMotionFrame NPoseFrame() {
  SyntheticMotion m;
  m.Add({MotionSegmentKind::kStill, 1.0, 1, 0.0});
  return m.Frame(0.0);
}

void SetAngle(HumanMotionFrame& f, HumanJoint j, double pitch, double roll, double yaw) {
  f.q_parent_child[static_cast<std::size_t>(Index(j))] = QuaternionFromEulerYxz(pitch, roll, yaw);
}

TEST(TeleopRetargeting, JointsFollowTheVariationFromTheStart) {
  Retargeter r;
  const char* error = nullptr;
  ASSERT_TRUE(r.Configure(SmallRobot(), &error)) << error;
  HumanMotionFrame start = NPoseFrame();
  SetAngle(start, HumanJoint::kLeftElbow, -0.2, 0.0, 0.0);  // operator's elbow starts bent a little
  r.Start(start, SmallRobotStart());
  HumanMotionFrame now = start;
  SetAngle(now, HumanJoint::kLeftShoulder, -0.8, 0.2, 0.1);
  SetAngle(now, HumanJoint::kLeftElbow, -0.9, 0.0, 0.0);
  SetAngle(now, HumanJoint::kL5S1, 0.05, 0.0, 0.0);
  SetAngle(now, HumanJoint::kL4L3, 0.05, 0.0, 0.0);
  SetAngle(now, HumanJoint::kL1T12, 0.05, 0.0, 0.0);
  SetAngle(now, HumanJoint::kT9T8, 0.05, 0.0, 0.0);
  SetAngle(now, HumanJoint::kT1C7, 0.0, 0.0, 0.2);
  SetAngle(now, HumanJoint::kC1Head, 0.0, 0.0, 0.3);
  SetAngle(now, HumanJoint::kRightShoulder, 0.0, -1.0, 0.0);
  RetargetOutput out;
  r.Update(now, 0.01, out);
  EXPECT_NEAR(out.posture_rad[0], 0.2, 1e-9);         // torso: the sum of the four vertebrae
  EXPECT_NEAR(out.posture_rad[1], 0.5, 1e-9);         // neck: T1C7 + C1Head yaw
  EXPECT_NEAR(out.posture_rad[2], -0.8, 1e-9);        // the pitch of a 3-angle shoulder reads back
  EXPECT_NEAR(out.posture_rad[3], -0.3 - 0.7, 1e-9);  // start -0.3 plus the variation -0.7
  EXPECT_NEAR(out.posture_rad[4], -1.0 - (-0.1), 1e-9);
  EXPECT_NEAR(out.posture_rad[5], 0.4, 1e-12);        // unmapped: the start posture
  EXPECT_FALSE(out.mapped[5]);
  EXPECT_TRUE(out.mapped[0]);
  // Beyond the limit (waist upper 0.5, margin 0.05): clamped and counted.
  for (const HumanJoint j : {HumanJoint::kL5S1, HumanJoint::kL4L3, HumanJoint::kL1T12, HumanJoint::kT9T8}) {
    SetAngle(now, j, 0.3, 0.0, 0.0);
  }
  r.Update(now, 0.01, out);
  EXPECT_NEAR(out.posture_rad[0], 0.45, 1e-12);
  EXPECT_GE(out.clamped_to_limits, 1u);
}

TEST(TeleopRetargeting, JointRateIsBoundedByTheVelocityLimit) {
  RetargetConfig c = SmallRobot();
  c.velocity_limit_rps[2] = 2.0;
  Retargeter r;
  ASSERT_TRUE(r.Configure(c, nullptr));
  const HumanMotionFrame start = NPoseFrame();
  r.Start(start, SmallRobotStart());
  HumanMotionFrame now = start;
  SetAngle(now, HumanJoint::kLeftShoulder, -1.5, 0.0, 0.0);
  RetargetOutput out;
  r.Update(now, 0.01, out);
  EXPECT_NEAR(out.posture_rad[2], -0.02, 1e-12);  // 2 rad/s * 10 ms
  EXPECT_EQ(out.rate_limited, 1u);
  for (int k = 0; k < 100; ++k) r.Update(now, 0.01, out);
  EXPECT_NEAR(out.posture_rad[2], -1.5, 1e-12);
}

TEST(TeleopRetargeting, WaistHeightByTheRatioAndComByNormalisedOffset) {
  Retargeter r;
  ASSERT_TRUE(r.Configure(SmallRobot(), nullptr));
  const HumanMotionFrame start = NPoseFrame();  // pelvis 0.95, ankles 0.08: 0.87 above the feet
  r.Start(start, SmallRobotStart());           // robot base 0.6 above the soles
  HumanMotionFrame now = start;
  now.p_W_pelvis.z() -= 0.1;
  now.p_W_com = Eigen::Vector3d(0.065, -0.05, 0.8);  // half the foot length ahead, half way to the right foot
  RetargetOutput out;
  r.Update(now, 0.01, out);
  EXPECT_NEAR(out.base_height_offset_m, -0.1 * 0.6 / 0.87, 1e-9);
  EXPECT_NEAR(out.com_offset_normalised.x(), 0.5, 1e-9);
  EXPECT_NEAR(out.com_offset_normalised.y(), -0.5, 1e-9);
  EXPECT_NEAR(out.com_offset_m.x(), 0.5 * 0.12, 1e-9);
  EXPECT_NEAR(out.com_offset_m.y(), -0.5 * 0.1, 1e-9);
  // A deep squat is clamped to the configured band.
  now.p_W_pelvis.z() = 0.4;
  r.Update(now, 0.01, out);
  EXPECT_NEAR(out.base_height_offset_m, -0.15, 1e-12);
}

TEST(TeleopRetargeting, BadConfigurationsAreRefused) {
  Retargeter r;
  const char* error = nullptr;
  RetargetConfig c = SmallRobot();
  c.map[0].robot_joint = 6;
  EXPECT_FALSE(r.Configure(c, &error));
  EXPECT_NE(error, nullptr);
  c = SmallRobot();
  c.map[1].num_human_joints = 0;
  EXPECT_FALSE(r.Configure(c, &error));
  c = SmallRobot();
  c.lower_rad[2] = 3.0;
  EXPECT_FALSE(r.Configure(c, &error));
}

SyntheticMotion FourSteps() {
  SyntheticMotion m;
  m.Add({MotionSegmentKind::kStill, 1.0, 1, 0.0});
  m.Add({MotionSegmentKind::kSteps, 4.8, 4, 0.25});
  m.Add({MotionSegmentKind::kStill, 1.5, 1, 0.0});
  return m;
}

TEST(TeleopSteps, FourHumanStepsBecomeFourRobotStepsTheLastAligning) {
  StepRetargeter steps;
  steps.Configure(StepRetargetConfig{});
  const SyntheticMotion m = FourSteps();
  steps.Start(m.Frame(0.0));
  bool ready_before_end = false;
  for (int k = 1; k <= static_cast<int>(m.Duration() * 100); ++k) {
    steps.Update(m.Frame(k / 100.0));
    if (k / 100.0 < 5.8 && steps.WalkReady()) ready_before_end = true;
  }
  EXPECT_FALSE(ready_before_end);  // the walk waits for the operator to stand still
  EXPECT_TRUE(steps.WalkingDetected());
  ASSERT_EQ(steps.StepsCounted(), 4);
  EXPECT_TRUE(steps.WalkReady());
  // Human displacements 0.25, 0.5, 0.5, 0.25 (to the detection's lag, < 1 mm); (5)-(6) with [0.1, 0.7] -> [0.05, 0.30].
  const double expected_first = 0.05 + (0.25 - 0.1) / 0.6 * 0.25;
  const double expected_middle = 0.05 + (0.5 - 0.1) / 0.6 * 0.25;
  EXPECT_NEAR(steps.Step(0).human_displacement_m, 0.25, 1e-3);
  EXPECT_NEAR(steps.Step(0).robot_displacement_m, expected_first, 1e-3);
  EXPECT_NEAR(steps.Step(1).robot_displacement_m, expected_middle, 1e-3);
  EXPECT_EQ(steps.Step(0).foot, behaviour::Foot::kLeft);
  EXPECT_EQ(steps.Step(1).foot, behaviour::Foot::kRight);
  behaviour::FootstepPlan plan;
  ASSERT_TRUE(steps.BuildPlan(0.1, plan));
  ASSERT_EQ(plan.num_steps, 4);
  EXPECT_EQ(behaviour::CheckPlan(plan), behaviour::PlanCheck::kOk);
  EXPECT_NEAR(plan[0].target.p_W.x(), expected_first, 1e-3);
  EXPECT_NEAR(plan[1].target.p_W.x(), expected_middle, 1e-3);
  EXPECT_NEAR(plan[2].target.p_W.x(), expected_first + expected_middle, 1e-3);
  EXPECT_NEAR(plan[3].target.p_W.x(), plan[2].target.p_W.x(), 1e-12);  // the last step aligns the feet
  EXPECT_NEAR(plan[0].target.p_W.y(), 0.1, 1e-12);
  EXPECT_NEAR(plan[1].target.p_W.y(), -0.1, 1e-12);
  steps.ConsumeWalk();
  EXPECT_FALSE(steps.WalkReady());
}

TEST(TeleopSteps, RetargetedLengthStaysInTheRobotRange) {
  StepRetargeter steps;
  steps.Configure(StepRetargetConfig{});
  EXPECT_NEAR(steps.RetargetLength(0.05), 0.05, 1e-12);
  EXPECT_NEAR(steps.RetargetLength(1.5), 0.30, 1e-12);
  EXPECT_NEAR(steps.RetargetLength(-0.4), -(0.05 + 0.3 / 0.6 * 0.25), 1e-12);
}

SupportPolygon TwoFeet() {
  // Soles 0.24 x 0.12 at y = +-0.1.
  std::array<Eigen::Vector2d, 8> p;
  int n = 0;
  for (const double y0 : {0.1, -0.1}) {
    for (const double dx : {0.12, -0.12}) {
      for (const double dy : {0.06, -0.06}) p[n++] = Eigen::Vector2d(dx, y0 + dy);
    }
  }
  SupportPolygon polygon;
  EXPECT_TRUE(BuildSupportPolygon(p.data(), n, polygon));
  return polygon;
}

TEST(TeleopSupportPolygon, HullOfTwoSolesIsTheirBox) {
  const SupportPolygon polygon = TwoFeet();
  EXPECT_EQ(polygon.count, 4);
  EXPECT_NEAR(polygon.Depth(Eigen::Vector2d::Zero()), 0.12, 1e-12);
  EXPECT_NEAR(polygon.Depth(Eigen::Vector2d(0.0, 0.15)), 0.01, 1e-12);
  EXPECT_LT(polygon.Depth(Eigen::Vector2d(0.13, 0.0)), 0.0);
  // Staggered feet: a hexagon.
  std::array<Eigen::Vector2d, 8> p = {Eigen::Vector2d(0.32, 0.16), {0.32, 0.04}, {0.08, 0.04}, {0.08, 0.16},
                                      Eigen::Vector2d(0.12, -0.04), {0.12, -0.16}, {-0.12, -0.16}, {-0.12, -0.04}};
  SupportPolygon staggered;
  ASSERT_TRUE(BuildSupportPolygon(p.data(), 8, staggered));
  EXPECT_EQ(staggered.count, 6);
  EXPECT_TRUE(staggered.Contains(Eigen::Vector2d(0.1, 0.0)));
  EXPECT_FALSE(staggered.Contains(Eigen::Vector2d(-0.1, 0.15)));
  // Degenerate input.
  std::array<Eigen::Vector2d, 3> line = {Eigen::Vector2d(0, 0), {1, 0}, {2, 0}};
  EXPECT_FALSE(BuildSupportPolygon(line.data(), 3, staggered));
}

/// The retargeted CoM of a forward reach that goes 0.16 m ahead (past the toes at 0.12).
Eigen::Vector2d ReachDesired(double t) {
  const double s = std::clamp((t - 0.5) / 1.0, 0.0, 1.0);
  return {0.16 * s * s * (3.0 - 2.0 * s), 0.0};
}
/// A fast sideways sway inside the feet (0.08 m at 1.5 Hz): its LIPM ZMP swings far out.
Eigen::Vector2d SwayDesired(double t) { return {0.0, 0.08 * std::sin(2.0 * 3.14159265358979 * 1.5 * t)}; }

struct LipmResult {
  double max_zmp_outside = 0.0;  ///< of the commanded trajectory's ZMP
  double max_com_outside = 0.0;  ///< of the plant's CoM, beyond the polygon
  bool plant_fell = false;
};

/// A LIPM plant tracking the command with a ZMP it can only place inside the polygon (a robot's feet).
template <class Desired>
LipmResult RunLipm(Desired desired, bool correction, double duration) {
  const SupportPolygon polygon = TwoFeet();
  ZmpCorrection zmp;
  ZmpCorrectionConfig config;
  config.com_height_m = 0.8;
  zmp.Configure(config);
  zmp.Reset(Eigen::Vector2d::Zero());
  const double dt = 0.002, omega2 = 9.81 / 0.8;
  Eigen::Vector2d p = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
  Eigen::Vector2d cmd_prev = Eigen::Vector2d::Zero(), cmd_v_prev = Eigen::Vector2d::Zero();
  LipmResult r;
  ZmpCorrectionOutput out;
  for (int k = 1; k * dt <= duration; ++k) {
    const Eigen::Vector2d des = desired(k * dt);
    EXPECT_TRUE(zmp.Update(des, polygon, dt, 0.8, out));
    const Eigen::Vector2d cmd = correction ? out.p_com : des;
    const Eigen::Vector2d cmd_v = (cmd - cmd_prev) / dt;
    const Eigen::Vector2d cmd_a = (cmd_v - cmd_v_prev) / dt;
    cmd_prev = cmd;
    cmd_v_prev = cmd_v;
    const Eigen::Vector2d cmd_zmp = cmd - cmd_a / omega2;
    if (k > 2) r.max_zmp_outside = std::max(r.max_zmp_outside, -polygon.Depth(cmd_zmp));
    // Plant: feed-forward ZMP plus a capture-point feedback, clamped into the feet.
    const double omega = std::sqrt(omega2);
    const Eigen::Vector2d xi = p + v / omega, xi_cmd = cmd + cmd_v / omega;
    Eigen::Vector2d z = cmd_zmp + 2.0 * (xi - xi_cmd);
    for (int it = 0; it < 4 && polygon.Depth(z) < 0.0; ++it) {
      for (int i = 0; i < polygon.count; ++i) {
        const double excess = polygon.normal[i].dot(z) - polygon.offset[i];
        if (excess > 0.0) z -= excess * polygon.normal[i];
      }
    }
    v += dt * omega2 * (p - z);
    p += dt * v;
    r.max_com_outside = std::max(r.max_com_outside, -polygon.Depth(p));
    if (-polygon.Depth(p) > 0.2) {
      r.plant_fell = true;
      break;
    }
  }
  return r;
}

TEST(TeleopZmpCorrection, ReachPastTheToesStaysInsideWithTheCorrectionAndFallsWithout) {
  const LipmResult with = RunLipm(ReachDesired, true, 4.0);
  EXPECT_LE(with.max_zmp_outside, 1e-6);
  EXPECT_LE(with.max_com_outside, 0.0);
  EXPECT_FALSE(with.plant_fell);
  const LipmResult without = RunLipm(ReachDesired, false, 4.0);
  EXPECT_GT(without.max_com_outside, 0.03);  // the command itself leaves the support
  EXPECT_TRUE(without.plant_fell);
}

TEST(TeleopZmpCorrection, FastSwayKeepsItsZmpInsideOnlyWithTheCorrection) {
  const LipmResult with = RunLipm(SwayDesired, true, 3.0);
  EXPECT_LE(with.max_zmp_outside, 1e-6);
  EXPECT_FALSE(with.plant_fell);
  const LipmResult without = RunLipm(SwayDesired, false, 3.0);
  EXPECT_GT(without.max_zmp_outside, 0.2);  // 0.08 (1 + (3 pi)^2 / omega^2) - 0.16
}

TEST(TeleopZmpCorrection, SlowMotionInsideIsNotChanged) {
  const SupportPolygon polygon = TwoFeet();
  ZmpCorrection zmp;
  zmp.Configure(ZmpCorrectionConfig{});
  zmp.Reset(Eigen::Vector2d::Zero());
  ZmpCorrectionOutput out;
  double worst = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const double t = k * 0.002;
    const Eigen::Vector2d des(0.03 * std::sin(0.5 * t), 0.05 * std::sin(0.3 * t));
    ASSERT_TRUE(zmp.Update(des, polygon, 0.002, 0.8, out));
    if (t > 1.0) worst = std::max(worst, (out.p_com - des).norm());
  }
  EXPECT_LT(worst, 2e-3);  // the tracking lag of a slow motion only
  EXPECT_EQ(zmp.Statistics().qp_failures, 0u);
}

TEST(TeleopStateMachine, FollowsTheStreamAndTheWalkerPhases) {
  TeleopStateMachine sm;
  TeleopStateInputs in;
  EXPECT_EQ(sm.Tick(in), TeleopState::kIdle);  // no stream yet
  in.stream_fresh = true;
  EXPECT_EQ(sm.Tick(in), TeleopState::kDoubleSupport);
  in.walker = WalkerPhase::kDoubleSupport;
  EXPECT_EQ(sm.Tick(in), TeleopState::kWalkingDoubleSupport);
  for (int step = 0; step < 4; ++step) {
    in.walker = WalkerPhase::kSingleSupport;
    in.swing_progress = 0.1;
    EXPECT_EQ(sm.Tick(in), TeleopState::kFootLiftoff);
    in.swing_progress = 0.6;
    EXPECT_EQ(sm.Tick(in), TeleopState::kFootTouchdown);
    in.walker = WalkerPhase::kDoubleSupport;
    EXPECT_EQ(sm.Tick(in), TeleopState::kWalkingDoubleSupport);
  }
  in.walker = WalkerPhase::kStanding;
  EXPECT_EQ(sm.Tick(in), TeleopState::kDoubleSupport);
  EXPECT_EQ(sm.Statistics().steps_completed, 4u);
  EXPECT_FALSE(sm.Holding());
  in.stream_fresh = false;
  EXPECT_EQ(sm.Tick(in), TeleopState::kDoubleSupport);
  EXPECT_TRUE(sm.Holding());
}

TEST(TeleopTaskSets, ApplyCallsTheSetterForEachSettingAndCountsRefusals) {
  TaskSet set;
  const char* names[] = {"com", "posture", "nope"};
  for (const char* n : names) {
    TaskSetting& s = set.settings[set.count++];
    std::snprintf(s.task.data(), s.task.size(), "%s", n);
    s.weight = 2.0;
    s.level = 1;
  }
  int calls = 0;
  const int refused = ApplyTaskSet(set, [&](const char* name, bool enabled, double weight, int level) {
    ++calls;
    EXPECT_TRUE(enabled);
    EXPECT_EQ(weight, 2.0);
    EXPECT_EQ(level, 1);
    return std::string(name) != "nope";
  });
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(refused, 1);
}

// Session: a stream of the synthetic motion with bad messages mixed in.
struct SessionFixture {
  TeleopSessionConfig config;
  std::unique_ptr<TeleopSession> session;
  HmacSha256 mac;
  RobotFeedback robot;
  MessageBuffer buffer{};
  uint64_t sequence = 1;
  static constexpr uint8_t kKey[] = "session key";
  SessionFixture() : mac(kKey, sizeof kKey - 1) {
    config.retarget = SmallRobot();
    session = std::make_unique<TeleopSession>(config, kKey, sizeof kKey - 1);
    session->Begin(SmallRobotStart());
    const SupportPolygon polygon = TwoFeet();
    for (int i = 0; i < polygon.count; ++i) robot.support_points[i] = polygon.vertex[i];
    robot.num_support_points = polygon.count;
    robot.com_height_m = 0.6;
  }
  void Send(const HumanMotionFrame& f, double now) {
    EncodeMessage(f, sequence++, mac, buffer);
    session->Receive(buffer.data(), buffer.size(), now);
  }
};

TEST(TeleopSession, BadInputNeverReachesTheCommand) {
  SessionFixture fx;
  const char* error = nullptr;
  ASSERT_TRUE(fx.session->ConfigOk(&error)) << error;
  HumanMotionFrame good = NPoseFrame();
  SetAngle(good, HumanJoint::kLeftShoulder, -0.5, 0.0, 0.0);
  TeleopCommand cmd;
  // The first frame is the starting posture of the variation.
  HumanMotionFrame first = NPoseFrame();
  first.time_s = 0.01;
  fx.Send(first, 0.0);
  fx.session->Tick(0.0, 0.01, fx.robot, cmd);
  EXPECT_EQ(cmd.state, TeleopState::kDoubleSupport);
  for (int k = 1; k < 100; ++k) {
    good.time_s = 0.01 * (k + 1);
    fx.Send(good, 0.01 * k);
    // Bad ones: wrong key, NaN, out of range, a replay of the last good one.
    HumanMotionFrame bad = good;
    bad.time_s += 0.001;
    const uint8_t other[] = "other";
    EncodeMessage(bad, fx.sequence++, HmacSha256(other, 5), fx.buffer);
    fx.session->Receive(fx.buffer.data(), fx.buffer.size(), 0.01 * k);
    SetAngle(bad, HumanJoint::kLeftShoulder, 2.0, 0.0, 0.0);
    bad.p_W_com.x() = std::numeric_limits<double>::quiet_NaN();
    fx.Send(bad, 0.01 * k);
    bad = good;
    bad.time_s += 0.002;
    SetAngle(bad, HumanJoint::kLeftElbow, -3.0, 0.0, 0.0);
    fx.Send(bad, 0.01 * k);
    fx.session->Tick(0.01 * k, 0.01, fx.robot, cmd);
    for (int j = 0; j < 6; ++j) ASSERT_TRUE(std::isfinite(cmd.posture_rad[j]));
    ASSERT_TRUE(cmd.com_offset_W.allFinite());
  }
  EXPECT_NEAR(cmd.posture_rad[2], -0.5, 1e-6);    // the good stream
  EXPECT_NEAR(cmd.posture_rad[3], -0.3, 1e-6);    // the out-of-range elbow never arrived
  const ChannelCounters& c = fx.session->Channel().Counters();
  EXPECT_EQ(c.accepted, 100u);
  EXPECT_EQ(c.bad_tag, 99u);
  EXPECT_EQ(c.non_finite, 99u);
  EXPECT_EQ(c.out_of_range, 99u);
}

TEST(TeleopSession, StreamStoppingHoldsTheSafePosture) {
  SessionFixture fx;
  HumanMotionFrame f = NPoseFrame();
  TeleopCommand cmd;
  for (int k = 0; k < 50; ++k) {
    f.time_s = 0.01 * (k + 1);
    if (k > 5) SetAngle(f, HumanJoint::kLeftShoulder, -0.6, 0.0, 0.0);
    f.p_W_com.y() = k > 5 ? 0.05 : 0.0;
    fx.Send(f, 0.01 * k);
    fx.session->Tick(0.01 * k, 0.01, fx.robot, cmd);
  }
  EXPECT_NEAR(cmd.posture_rad[2], -0.6, 1e-6);
  EXPECT_GT(cmd.com_offset_W.y(), 0.03);
  // The stream stops: after the timeout the command blends to the start posture.
  const int ticks = wbc::testing::CasesForThisBuild(200, 200, 200);
  for (int k = 50; k < 50 + ticks; ++k) fx.session->Tick(0.01 * k, 0.01, fx.robot, cmd);
  EXPECT_TRUE(cmd.holding);
  EXPECT_FALSE(cmd.streaming);
  EXPECT_NEAR(cmd.posture_rad[2], 0.0, 1e-9);
  EXPECT_NEAR(cmd.posture_rad[3], -0.3, 1e-9);
  EXPECT_LT(cmd.com_offset_W.norm(), 0.01);
  EXPECT_EQ(fx.session->Channel().Counters().stream_timeouts, 1u);
  // It comes back: restarted from the operator's pose then, nothing jumps.
  f.time_s = 10.0;
  fx.Send(f, 0.01 * (50 + ticks));
  fx.session->Tick(0.01 * (50 + ticks), 0.01, fx.robot, cmd);
  EXPECT_TRUE(cmd.streaming);
  EXPECT_NEAR(cmd.posture_rad[2], 0.0, 1e-9);
  EXPECT_EQ(fx.session->Statistics().restarts, 2u);
}

TEST(TeleopSession, TickAllocatesNothing) {
  SessionFixture fx;
  const SyntheticMotion m = FourSteps();
  TeleopCommand cmd;
  fx.Send(m.Frame(0.001), 0.0);
  fx.session->Tick(0.0, 0.01, fx.robot, cmd);
  wbc::testing::AllocationCounter counter;
  for (int k = 1; k < 300; ++k) {
    HumanMotionFrame f = m.Frame(0.02 * k);
    f.time_s = 0.001 + 0.02 * k;
    fx.Send(f, 0.02 * k);
    fx.session->Tick(0.02 * k, 0.02, fx.robot, cmd);
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(fx.session->Steps().StepsCounted(), 4);
}

}  // namespace
}  // namespace wbc::teleop
