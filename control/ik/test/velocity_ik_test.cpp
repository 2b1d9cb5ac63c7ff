// The velocity-level IK (Feng et al. 2014, IV) on the default robot: hand
// reaching with both feet held, joint and Cartesian limits with unreachable
// targets, the leaky anchoring of eq. (3) with its time constant, refusal of
// NaN input, bit-identical runs and a tick without heap allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "control/ik/default_robot_ik.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::ik {
namespace {

using Model = wbc::robots::default_robot::Model;
using Ik = DefaultRobotIk;
constexpr double kDt = 0.002;

/// Standing: legs slightly bent, arms slightly bent, soles on z = 0.
Ik::Config StandingPose() {
  Ik::Config q = Ik::Config::Zero();
  q(6) = 1.0;  // identity quaternion (x y z w)
  auto j = [&](int joint) -> double& { return q(7 + joint); };
  j(2) = -0.3;   // l_hip_pitch
  j(3) = 0.6;    // l_knee_pitch
  j(4) = -0.3;   // l_ankle_pitch
  j(8) = -0.3;   // r_hip_pitch
  j(9) = 0.6;    // r_knee_pitch
  j(10) = -0.3;  // r_ankle_pitch
  j(19) = -0.5;  // l_elbow_pitch
  j(26) = -0.5;  // r_elbow_pitch
  wbc::model::Data<Model, double> data;
  wbc::model::ForwardKinematics(data, q);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  wbc::model::FramePose(data, Model::kFrame_l_sole, R, p);
  q(2) -= p.z();
  return q;
}

struct Rig {
  std::unique_ptr<Ik> ik;
  int left = -1, right = -1, hand = -1;
};

/// Both soles as contacts (no leak unless asked), a light posture task.
Rig MakeRig(double anchor_time_constant = 0.0) {
  Rig rig;
  Ik::Options options;
  options.dt = kDt;
  rig.ik = std::make_unique<Ik>(options);
  Ik& ik = *rig.ik;
  EXPECT_TRUE(ik.Initialize(StandingPose()));
  rig.left = ik.AddContact(Model::kFrame_l_sole, 100.0, 20.0, anchor_time_constant);
  rig.right = ik.AddContact(Model::kFrame_r_sole, 100.0, 20.0, anchor_time_constant);
  EXPECT_TRUE(ik.SetContactActive(rig.left, true));
  EXPECT_TRUE(ik.SetContactActive(rig.right, true));
  EXPECT_TRUE(ik.SetPostureTask(1e-4, 2.0, StandingPose().tail<Model::kNumJoints>()));
  return rig;
}

Eigen::Vector3d FramePosition(const Ik& ik, int frame) {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  ik.FramePoseOf(frame, R, p);
  return p;
}

bool WithinJointLimits(const Ik& ik, double tol) {
  for (int j = 0; j < Model::kNumJoints; ++j) {
    const auto& jd = Model::kJoints[static_cast<std::size_t>(j)];
    const double q = ik.q_d()(7 + j);
    if (q < jd.lower - tol || q > jd.upper + tol) return false;
  }
  return true;
}

TEST(ik_velocity, ConvergesToReachableHandTargetWithFeetFixed) {
  Rig rig = MakeRig();
  Ik& ik = *rig.ik;
  const Eigen::Vector3d p_l0 = FramePosition(ik, Model::kFrame_l_sole);
  const Eigen::Vector3d p_r0 = FramePosition(ik, Model::kFrame_r_sole);
  const Eigen::Vector3d p_hand0 = FramePosition(ik, Model::kFrame_r_palm);
  const Eigen::Vector3d target = p_hand0 + Eigen::Vector3d(0.15, -0.05, 0.20);
  rig.hand = ik.AddFrameTask(Model::kFrame_r_palm, FrameTaskKind::kPosition, 1.0, 5.0);
  ASSERT_GE(rig.hand, 0);
  ASSERT_TRUE(ik.SetFrameTarget(rig.hand, target, Eigen::Matrix3d::Identity()));
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(ik.Tick(), IkStatus::kOk) << "tick " << k;
    ASSERT_TRUE(WithinJointLimits(ik, 1e-9)) << "tick " << k;
  }
  EXPECT_LT((FramePosition(ik, Model::kFrame_r_palm) - target).norm(), 1e-3);
  EXPECT_LT((FramePosition(ik, Model::kFrame_l_sole) - p_l0).norm(), 1e-4);
  EXPECT_LT((FramePosition(ik, Model::kFrame_r_sole) - p_r0).norm(), 1e-4);
  // At rest: the velocity output has settled.
  EXPECT_LT(ik.qd_d().norm(), 1e-3);
  // q_d is a unit quaternion configuration.
  EXPECT_NEAR(ik.q_d().segment<4>(3).norm(), 1.0, 1e-12);
  EXPECT_EQ(ik.counters().solve_failures, 0u);
}

TEST(ik_velocity, RespectsJointLimitsWithUnreachableTarget) {
  Rig rig = MakeRig();
  Ik& ik = *rig.ik;
  // Two metres ahead of the left hand: the arm stretches until joints stop it.
  const Eigen::Vector3d target = FramePosition(ik, Model::kFrame_l_palm) + Eigen::Vector3d(2.0, 1.0, 0.5);
  rig.hand = ik.AddFrameTask(Model::kFrame_l_palm, FrameTaskKind::kPosition, 1.0, 5.0);
  ASSERT_TRUE(ik.SetFrameTarget(rig.hand, target, Eigen::Matrix3d::Identity()));
  int at_limit = 0;
  for (int k = 0; k < 1500; ++k) {
    ASSERT_EQ(ik.Tick(), IkStatus::kOk) << "tick " << k;
    ASSERT_TRUE(WithinJointLimits(ik, 1e-9)) << "tick " << k;
    for (int j = 0; j < Model::kNumJoints; ++j) {
      const double vmax = Model::kJoints[static_cast<std::size_t>(j)].velocity_limit;
      ASSERT_LE(std::abs(ik.qd_d()(6 + j)), vmax * (1.0 + 1e-9)) << "joint " << j;
    }
  }
  for (int j = 0; j < Model::kNumJoints; ++j) {
    const auto& jd = Model::kJoints[static_cast<std::size_t>(j)];
    const double q = ik.q_d()(7 + j);
    if (std::abs(q - jd.lower) < 1e-6 || std::abs(q - jd.upper) < 1e-6) ++at_limit;
  }
  EXPECT_GE(at_limit, 1) << "an unreachable target should drive some joint onto its limit";
  EXPECT_GT((FramePosition(ik, Model::kFrame_l_palm) - target).norm(), 0.3);
}

TEST(ik_velocity, StartOutsideJointLimitsReturnsAtTheVelocityLimit) {
  // A measured state beyond the limits (an encoder offset, a fall): the IK
  // must bring q_ik back into range without exceeding the velocity limits.
  Ik::Config q = StandingPose();
  q(7 + 3) = -0.2;   // l_knee_pitch below its lower limit 0 (8 rad/s)
  q(7 + 19) = 0.5;   // l_elbow_pitch above its upper limit 0.1 (7 rad/s)
  Ik::Options options;
  options.dt = kDt;
  auto ik = std::make_unique<Ik>(options);
  ASSERT_TRUE(ik->Initialize(q));
  ASSERT_EQ(ik->Tick(), IkStatus::kOk);
  EXPECT_NEAR(ik->qd_d()(6 + 3), 8.0, 1e-9);    // full speed up
  EXPECT_NEAR(ik->qd_d()(6 + 19), -7.0, 1e-9);  // full speed down
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(ik->Tick(), IkStatus::kOk);
    for (int j = 0; j < Model::kNumJoints; ++j) {
      ASSERT_LE(std::abs(ik->qd_d()(6 + j)), Model::kJoints[static_cast<std::size_t>(j)].velocity_limit * (1 + 1e-9));
    }
  }
  EXPECT_TRUE(WithinJointLimits(*ik, 1e-9));
}

TEST(ik_velocity, RespectsCartesianLimit) {
  Rig rig = MakeRig();
  Ik& ik = *rig.ik;
  const Eigen::Vector3d p0 = FramePosition(ik, Model::kFrame_r_palm);
  const double z_max = p0.z() + 0.05;
  const double inf = std::numeric_limits<double>::infinity();
  ASSERT_GE(ik.AddCartesianLimit(Model::kFrame_r_palm, Eigen::Vector3d::Constant(-inf),
                                 Eigen::Vector3d(inf, inf, z_max)),
            0);
  rig.hand = ik.AddFrameTask(Model::kFrame_r_palm, FrameTaskKind::kPosition, 1.0, 5.0);
  ASSERT_TRUE(ik.SetFrameTarget(rig.hand, p0 + Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Matrix3d::Identity()));
  for (int k = 0; k < 1500; ++k) {
    ASSERT_EQ(ik.Tick(), IkStatus::kOk);
    // The bound is linearised over one step (Feng IV-B): the overshoot is the
    // second-order term, here below 2e-5 m while the hand moves at 1.5 m/s.
    ASSERT_LE(FramePosition(ik, Model::kFrame_r_palm).z(), z_max + 5e-5) << "tick " << k;
  }
  EXPECT_NEAR(FramePosition(ik, Model::kFrame_r_palm).z(), z_max, 1e-4);
}

TEST(ik_velocity, LeakPullsContactAnchorWithTimeConstantOfEq3) {
  const double tau = 0.1;
  Rig rig = MakeRig(tau);
  Ik& ik = *rig.ik;
  // The estimator says the robot stands 3 cm forward, 1 cm left of where the
  // IK thinks: both measured soles are offset by the same drift.
  const Eigen::Vector3d drift(0.03, 0.01, 0.0);
  Eigen::Matrix3d R_l, R_r;
  Eigen::Vector3d p_l, p_r;
  ik.FramePoseOf(Model::kFrame_l_sole, R_l, p_l);
  ik.FramePoseOf(Model::kFrame_r_sole, R_r, p_r);
  const Eigen::Vector3d anchor0 = ik.ContactAnchorPosition(rig.left);
  ASSERT_LT((anchor0 - p_l).norm(), 1e-15);  // starts at the IK's own value
  const int ticks_per_tau = static_cast<int>(std::lround(tau / kDt));
  for (int k = 1; k <= 10 * ticks_per_tau; ++k) {
    ASSERT_TRUE(ik.SetMeasuredContact(rig.left, p_l + drift, R_l));
    ASSERT_TRUE(ik.SetMeasuredContact(rig.right, p_r + drift, R_r));
    ASSERT_EQ(ik.Tick(), IkStatus::kOk);
    // x*_d - x_meas = (1 - alpha)^k (x*_d0 - x_meas) with alpha = 1 - exp(-dt/tau).
    const Eigen::Vector3d remaining = ik.ContactAnchorPosition(rig.left) - (p_l + drift);
    const double expected = std::exp(-k * kDt / tau);
    ASSERT_NEAR(remaining.norm() / drift.norm(), expected, 1e-9) << "tick " << k;
    if (k == ticks_per_tau) {
      EXPECT_NEAR(remaining.norm() / drift.norm(), std::exp(-1.0), 1e-9);
    }
  }
  // And the IK's own contact positions (its root) follow the anchors to the measurement.
  EXPECT_LT((FramePosition(ik, Model::kFrame_l_sole) - (p_l + drift)).norm(), 1e-3);
  EXPECT_LT((FramePosition(ik, Model::kFrame_r_sole) - (p_r + drift)).norm(), 1e-3);
  EXPECT_NEAR(ik.q_d()(0) - StandingPose()(0), drift.x(), 1e-3);
}

TEST(ik_velocity, OrientationAnchorLeaksAlongTheGeodesic) {
  const double tau = 0.05;
  Rig rig = MakeRig(tau);
  Ik& ik = *rig.ik;
  Eigen::Matrix3d R_l;
  Eigen::Vector3d p_l;
  ik.FramePoseOf(Model::kFrame_l_sole, R_l, p_l);
  const Eigen::Matrix3d R_meas = Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_l;
  for (int k = 1; k <= 100; ++k) {
    ASSERT_TRUE(ik.SetMeasuredContact(rig.left, p_l, R_meas));
    ASSERT_EQ(ik.Tick(), IkStatus::kOk);
    const double angle = math::Log<double>(R_meas * ik.ContactAnchorRotation(rig.left).transpose()).norm();
    ASSERT_NEAR(angle, 0.04 * std::exp(-k * kDt / tau), 1e-12) << "tick " << k;
  }
}

TEST(ik_velocity, OrientationTaskConverges) {
  Rig rig = MakeRig();
  Ik& ik = *rig.ik;
  const int torso = ik.AddFrameTask(Model::kFrame_torso, FrameTaskKind::kOrientation, 1.0, 5.0);
  Eigen::Matrix3d R0;
  Eigen::Vector3d p0;
  ik.FramePoseOf(Model::kFrame_torso, R0, p0);
  const Eigen::Matrix3d R_target =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, 1.0, 0.2).normalized()).toRotationMatrix() * R0;
  ASSERT_TRUE(ik.SetFrameTarget(torso, p0, R_target));
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(ik.Tick(), IkStatus::kOk);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  ik.FramePoseOf(Model::kFrame_torso, R, p);
  EXPECT_LT(math::Log<double>(R_target * R.transpose()).norm(), 1e-3);
}

TEST(ik_velocity, ReestablishedContactAnchorsAtTheIkPose) {
  Rig rig = MakeRig(0.0);
  Ik& ik = *rig.ik;
  // Lift the right foot 5 cm as a swing task, then put it down there.
  ASSERT_TRUE(ik.SetContactActive(rig.right, false));
  const int swing = ik.AddFrameTask(Model::kFrame_r_sole, FrameTaskKind::kPose, 10.0, 10.0);
  Eigen::Matrix3d R0;
  Eigen::Vector3d p0;
  ik.FramePoseOf(Model::kFrame_r_sole, R0, p0);
  ASSERT_TRUE(ik.SetFrameTarget(swing, p0 + Eigen::Vector3d(0.05, 0.0, 0.05), R0));
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(ik.Tick(), IkStatus::kOk);
  ASSERT_TRUE(ik.SetFrameTaskWeight(swing, 0.0));
  ASSERT_TRUE(ik.SetContactActive(rig.right, true));
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  ik.FramePoseOf(Model::kFrame_r_sole, R, p);
  EXPECT_LT((p - (p0 + Eigen::Vector3d(0.05, 0.0, 0.05))).norm(), 1e-3);
  EXPECT_EQ((ik.ContactAnchorPosition(rig.right) - p).norm(), 0.0);
  // Held there with both feet as contacts.
  for (int k = 0; k < 200; ++k) ASSERT_EQ(ik.Tick(), IkStatus::kOk);
  ik.FramePoseOf(Model::kFrame_r_sole, R, p);
  EXPECT_LT((ik.ContactAnchorPosition(rig.right) - p).norm(), 1e-4);
}

TEST(ik_velocity, WithoutLeakTheAnchorStays) {
  Rig rig = MakeRig(0.0);
  Ik& ik = *rig.ik;
  const Eigen::Vector3d anchor0 = ik.ContactAnchorPosition(rig.left);
  for (int k = 0; k < 50; ++k) {
    ASSERT_TRUE(ik.SetMeasuredContact(rig.left, anchor0 + Eigen::Vector3d(0.05, 0, 0), Eigen::Matrix3d::Identity()));
    ASSERT_EQ(ik.Tick(), IkStatus::kOk);
  }
  EXPECT_EQ((ik.ContactAnchorPosition(rig.left) - anchor0).norm(), 0.0);
}

TEST(ik_velocity, RefusesNonFiniteInputAndOutputStaysFinite) {
  Rig rig = MakeRig(0.1);
  Ik& ik = *rig.ik;
  rig.hand = ik.AddFrameTask(Model::kFrame_r_palm, FrameTaskKind::kPose, 1.0, 5.0);
  const Eigen::Vector3d p0 = FramePosition(ik, Model::kFrame_r_palm);
  ASSERT_TRUE(ik.SetFrameTarget(rig.hand, p0, Eigen::Matrix3d::Identity()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ik.SetFrameTarget(rig.hand, Eigen::Vector3d(nan, 0, 0), Eigen::Matrix3d::Identity()));
  EXPECT_FALSE(ik.SetMeasuredContact(rig.left, Eigen::Vector3d(0, nan, 0), Eigen::Matrix3d::Identity()));
  EXPECT_FALSE(ik.SetComTarget(Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity())));
  Ik::Config bad = StandingPose();
  bad(10) = nan;
  EXPECT_FALSE(ik.Initialize(bad));
  EXPECT_EQ(ik.counters().rejected_inputs, 4u);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(ik.Tick(), IkStatus::kOk);
  EXPECT_TRUE(ik.q_d().allFinite());
  EXPECT_TRUE(ik.qd_d().allFinite());
}

TEST(ik_velocity, InfeasibleLimitsGiveTheSafeOutput) {
  Rig rig = MakeRig();
  Ik& ik = *rig.ik;
  // Two Cartesian limits on the right hand that exclude each other: z below
  // its height and z 10 cm above it.
  const Eigen::Vector3d p0 = FramePosition(ik, Model::kFrame_r_palm);
  const double inf = std::numeric_limits<double>::infinity();
  ASSERT_GE(ik.AddCartesianLimit(Model::kFrame_r_palm, Eigen::Vector3d::Constant(-inf),
                                 Eigen::Vector3d(inf, inf, p0.z())),
            0);
  ASSERT_GE(ik.AddCartesianLimit(Model::kFrame_r_palm, Eigen::Vector3d(-inf, -inf, p0.z() + 0.1),
                                 Eigen::Vector3d::Constant(inf)),
            0);
  const Ik::Config before = ik.q_d();
  EXPECT_EQ(ik.Tick(), IkStatus::kSolveFailed);
  EXPECT_EQ(ik.counters().solve_failures, 1u);
  EXPECT_EQ((ik.q_d() - before).norm(), 0.0);  // q_d held
  EXPECT_EQ(ik.qd_d().norm(), 0.0);            // zero velocity
}

/// A scripted run: reaching with a moving target and a leaking anchor.
Ik::Config ScriptedRun(Ik::Tangent* qd_out) {
  Rig rig = MakeRig(0.2);
  Ik& ik = *rig.ik;
  rig.hand = ik.AddFrameTask(Model::kFrame_l_palm, FrameTaskKind::kPose, 1.0, 5.0);
  EXPECT_TRUE(ik.SetComTask(10.0, 5.0));
  const Eigen::Vector3d p0 = FramePosition(ik, Model::kFrame_l_palm);
  const Eigen::Vector3d com0 = ik.CenterOfMass();
  Eigen::Matrix3d R_l;
  Eigen::Vector3d p_l;
  ik.FramePoseOf(Model::kFrame_l_sole, R_l, p_l);
  for (int k = 0; k < 300; ++k) {
    const double t = k * kDt;
    ik.SetFrameTarget(rig.hand, p0 + Eigen::Vector3d(0.1 * std::sin(3 * t), 0.05 * t, 0.1 * t),
                      Eigen::Matrix3d::Identity());
    ik.SetComTarget(com0 + Eigen::Vector3d(0.01 * t, 0, 0));
    ik.SetMeasuredContact(rig.left, p_l + Eigen::Vector3d(0.002 * std::cos(t), 0, 0), R_l);
    EXPECT_EQ(ik.Tick(), IkStatus::kOk);
  }
  *qd_out = ik.qd_d();
  return ik.q_d();
}

TEST(ik_velocity, DeterministicBitIdenticalRuns) {
  Ik::Tangent qd_a, qd_b;
  const Ik::Config a = ScriptedRun(&qd_a);
  const Ik::Config b = ScriptedRun(&qd_b);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * Ik::kNq), 0);
  EXPECT_EQ(std::memcmp(qd_a.data(), qd_b.data(), sizeof(double) * Ik::kNv), 0);
}

TEST(ik_velocity, TickAllocatesNothing) {
  Rig rig = MakeRig(0.1);
  Ik& ik = *rig.ik;
  rig.hand = ik.AddFrameTask(Model::kFrame_r_palm, FrameTaskKind::kPose, 1.0, 5.0);
  ik.SetComTask(1.0, 5.0);
  ik.SetComTarget(ik.CenterOfMass());
  const double inf = std::numeric_limits<double>::infinity();
  ik.AddCartesianLimit(Model::kFrame_r_palm, Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf));
  const Eigen::Vector3d p0 = FramePosition(ik, Model::kFrame_r_palm);
  ik.SetFrameTarget(rig.hand, p0 + Eigen::Vector3d(0.1, 0, 0.1), Eigen::Matrix3d::Identity());
  for (int k = 0; k < 5; ++k) ik.Tick();  // warm-up
  wbc::testing::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) {
    ik.SetMeasuredContact(rig.left, Eigen::Vector3d(0, 0.1, 0), Eigen::Matrix3d::Identity());
    ASSERT_EQ(ik.Tick(), IkStatus::kOk);
  }
  EXPECT_EQ(counter.Count(), 0u);
}

TEST(ik_velocity, AllocationCounterSeesAnAllocation) {
  wbc::testing::AllocationCounter counter;
  auto p = std::make_unique<Ik>();
  EXPECT_GT(counter.Count(), 0u);
}

}  // namespace
}  // namespace wbc::ik
