// Minimum-jerk polynomials (boundary conditions, derivatives), the swing-foot
// and orientation trajectories, contact ramps (continuity), Feng's
// integrators, upper-body joint trajectories and the PD law (20).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/behaviour/contact_ramp.hpp"
#include "control/behaviour/feng_integrators.hpp"
#include "control/behaviour/joint_trajectory.hpp"
#include "control/behaviour/min_jerk.hpp"
#include "control/behaviour/swing_trajectory.hpp"

namespace wbc::behaviour {
namespace {

TEST(BehaviourQuintic, MeetsBoundaryConditionsAndItsOwnDerivatives) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double T = 0.2 + std::abs(u(rng));
    const AxisState a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)};
    Quintic q;
    ASSERT_TRUE(q.Configure(T, a, b));
    const AxisState s0 = q.Evaluate(0.0), s1 = q.Evaluate(T);
    EXPECT_NEAR(s0.p, a.p, 1e-12);
    EXPECT_NEAR(s0.v, a.v, 1e-12);
    EXPECT_NEAR(s0.a, a.a, 1e-12);
    EXPECT_NEAR(s1.p, b.p, 1e-9);
    EXPECT_NEAR(s1.v, b.v, 1e-9);
    EXPECT_NEAR(s1.a, b.a, 1e-8);
    // v and a are the derivatives of p and v (central differences).
    const double t = 0.37 * T, h = 1e-6;
    EXPECT_NEAR((q.Evaluate(t + h).p - q.Evaluate(t - h).p) / (2 * h), q.Evaluate(t).v, 1e-5);
    EXPECT_NEAR((q.Evaluate(t + h).v - q.Evaluate(t - h).v) / (2 * h), q.Evaluate(t).a, 1e-4);
  }
  Quintic q;
  EXPECT_FALSE(q.Configure(0.0, {}, {}));
  EXPECT_FALSE(q.Configure(1.0, {std::nan(""), 0, 0}, {}));
}

TEST(BehaviourQuintic, RestToRestIsTheMinimumJerkProfile) {
  Quintic q;
  ASSERT_TRUE(q.Configure(2.0, {1.0, 0, 0}, {3.0, 0, 0}));
  for (double t = 0.0; t <= 2.0; t += 0.1) {
    const double s = t / 2.0;
    EXPECT_NEAR(q.Evaluate(t).p, 1.0 + 2.0 * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5)), 1e-12);
    EXPECT_NEAR(MinJerkPhase(t, 2.0).p, 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5), 1e-12);
  }
  EXPECT_NEAR(q.Evaluate(1.0).v, 2.0 * 1.875 / 2.0, 1e-12);  // peak speed 15/8 * distance / T
}

TEST(BehaviourOrientation, ReachesTheTargetWithConsistentAngularVelocity) {
  const Eigen::Matrix3d R0 = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Matrix3d R1 = Eigen::AngleAxisd(-1.2, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  MinJerkOrientation o;
  ASSERT_TRUE(o.Configure(1.5, R0, R1));
  EXPECT_LT((o.Evaluate(0.0).R - R0).norm(), 1e-12);
  EXPECT_LT((o.Evaluate(1.5).R - R1).norm(), 1e-9);
  EXPECT_LT(o.Evaluate(0.0).w.norm() + o.Evaluate(1.5).w.norm(), 1e-12);
  // w (world): R' = [w]x R.
  const double t = 0.6, h = 1e-6;
  const Eigen::Matrix3d Rdot = (o.Evaluate(t + h).R - o.Evaluate(t - h).R) / (2 * h);
  const Eigen::Matrix3d W = Rdot * o.Evaluate(t).R.transpose();
  const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
  EXPECT_LT((w - o.Evaluate(t).w).norm(), 1e-6);
  EXPECT_LT(((o.Evaluate(t + h).w - o.Evaluate(t - h).w) / (2 * h) - o.Evaluate(t).w_dot).norm(), 1e-5);
}

TEST(BehaviourSwing, EndsApexAndLateExtension) {
  SolePose a, b;
  a.p_W = Eigen::Vector3d(0.0, 0.1, 0.0);
  b.p_W = Eigen::Vector3d(0.35, 0.1, 0.02);
  b.q_W = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  SwingParameters p;
  p.duration_s = 1.0;
  p.apex_m = 0.09;
  p.touchdown_speed_mps = 0.05;
  p.max_extension_m = 0.04;
  SwingTrajectory s;
  ASSERT_TRUE(s.Configure(a, b, p));
  EXPECT_LT((s.Evaluate(0.0).p_W - a.p_W).norm(), 1e-12);
  EXPECT_LT(s.Evaluate(0.0).v_W.norm(), 1e-12);
  EXPECT_LT((s.Evaluate(1.0).p_W - b.p_W).norm(), 1e-9);
  EXPECT_NEAR(s.Evaluate(1.0).v_W.z(), -0.05, 1e-9);  // arrives with the touchdown speed
  EXPECT_NEAR(s.Evaluate(1.0).v_W.head<2>().norm(), 0.0, 1e-9);
  EXPECT_LT((s.Evaluate(1.0).R_W - b.q_W.toRotationMatrix()).norm(), 1e-9);
  // The apex: 0.09 above the higher end, at mid-swing, at rest vertically.
  EXPECT_NEAR(s.Evaluate(0.5).p_W.z(), 0.11, 1e-12);
  EXPECT_NEAR(s.Evaluate(0.5).v_W.z(), 0.0, 1e-12);
  double zmax = 0.0;
  for (double t = 0; t <= 1.0; t += 0.001) zmax = std::max(zmax, s.Evaluate(t).p_W.z());
  EXPECT_NEAR(zmax, 0.11, 1e-9);
  // Continuity in position and velocity everywhere, through the apex and
  // into the late extension.
  for (double t = 0.001; t <= 2.5; t += 0.001) {
    const SwingState x0 = s.Evaluate(t - 0.001), x1 = s.Evaluate(t);
    EXPECT_LT((x1.p_W - x0.p_W).norm(), 0.002) << t;
    if (std::abs(t - 1.8) > 0.002) {  // 1.8 s: the extension bound, where the foot stops
      EXPECT_LT((x1.v_W - x0.v_W).norm(), 0.01) << t;
    }
  }
  EXPECT_NEAR(s.Evaluate(1.4).p_W.z(), 0.02 - 0.02, 1e-12);  // 0.4 s late: 2 cm further down
  EXPECT_NEAR(s.Evaluate(5.0).p_W.z(), 0.02 - 0.04, 1e-12);  // bounded by max_extension
  EXPECT_EQ(s.Evaluate(5.0).v_W.z(), 0.0);
}

TEST(BehaviourContactRamp, ContinuousAndSettles) {
  ContactRamp r;
  r.Reset(1.0);
  r.RampTo(0.0, 0.2);
  double prev = r.Value(), max_step = 0.0;
  int k = 0;
  for (; k < 1000 && !r.Settled(); ++k) {
    const double v = r.Step(1e-3);
    max_step = std::max(max_step, std::abs(v - prev));
    prev = v;
    if (k == 60) r.RampTo(1.0, 0.2);  // a landing during the unloading: turns around, no jump
  }
  EXPECT_TRUE(r.Settled());
  EXPECT_DOUBLE_EQ(r.Value(), 1.0);
  EXPECT_LT(max_step, 1.5 * 1e-3 / 0.2 + 1e-12);  // smoothstep slope <= 1.5 times the linear rate
  EXPECT_NEAR(k, 122, 1);  // 61 ticks down (phase 1 -> 0.695), the same back up
  r.RampTo(0.0, 0.1);
  for (int i = 0; i < 200; ++i) r.Step(std::nan(""));  // bad dt: ignored
  EXPECT_DOUBLE_EQ(r.Value(), 1.0);
  for (int i = 0; i < 200; ++i) r.Step(1e-3);
  EXPECT_DOUBLE_EQ(r.Value(), 0.0);
}

TEST(BehaviourFeng, ComOffsetIntegratorMovesTheTrueComOntoTheTarget) {
  // A CoM model error b: the controller puts the model CoM on the target, so
  // the true CoM (= measured CoP when slow) sits at target - b + offset.
  const Eigen::Vector3d target(0.02, -0.01, 0.85), bias(0.015, -0.01, 0.0);
  ComOffsetIntegrator integrator(1.0, 0.05);
  Eigen::Vector3d desired = target;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d true_com = desired - bias;
    desired = integrator.Update(target, Eigen::Vector3d(true_com.x(), true_com.y(), 0.0), 1e-3, true);
  }
  EXPECT_LT(((desired - bias) - target).head<2>().norm(), 1e-6);
  EXPECT_NEAR(desired.z(), target.z(), 1e-15);  // horizontal only
  // Inactive: frozen. Bad input: counted, the offset kept.
  const Eigen::Vector2d frozen = integrator.Offset();
  integrator.Update(target, Eigen::Vector3d(1, 1, 0), 1e-3, false);
  EXPECT_EQ(integrator.Offset(), frozen);
  integrator.Update(target, Eigen::Vector3d(std::nan(""), 0, 0), 1e-3, true);
  EXPECT_EQ(integrator.Offset(), frozen);
  EXPECT_EQ(integrator.Rejected(), 1u);
  // Anti-windup.
  ComOffsetIntegrator small(1.0, 0.01);
  for (int k = 0; k < 10000; ++k) small.Update(target, Eigen::Vector3d(-1, 0, 0), 1e-3, true);
  EXPECT_NEAR(small.Offset().x(), 0.01, 1e-15);
}

TEST(BehaviourFeng, SwingFootIntegratorRemovesAConstantTrackingError) {
  // Feng (4): the foot ends where the position controller leaves it, 1 cm short.
  SwingFootIntegrator integrator(5.0, 0.05);
  const Eigen::Vector3d desired(0.3, 0.1, 0.05), sag(0.0, 0.0, -0.01);
  Eigen::Vector3d command = desired;
  for (int k = 0; k < 5000; ++k) command = integrator.Update(desired, command + sag, 1e-3);
  EXPECT_LT(((command + sag) - desired).norm(), 1e-6);
  integrator.Reset();
  EXPECT_EQ(integrator.Error(), Eigen::Vector3d::Zero());
}

TEST(BehaviourJointTrajectory, KnotsAndPdLaw) {
  JointVector q0 = JointVector::Zero(), q1 = JointVector::Zero(), q2 = JointVector::Zero();
  q1.head(3) << 0.5, -0.2, 1.0;
  q2.head(3) << 0.0, 0.3, 1.0;
  JointTrajectory traj;
  ASSERT_TRUE(traj.Reset(3, q0));
  ASSERT_TRUE(traj.Append(1.0, q1));
  ASSERT_TRUE(traj.Append(3.0, q2));
  EXPECT_FALSE(traj.Append(2.0, q2));  // not increasing
  EXPECT_LT((traj.Evaluate(1.0).q - q1).norm(), 1e-12);
  EXPECT_LT((traj.Evaluate(3.0).q - q2).norm(), 1e-12);
  EXPECT_LT((traj.Evaluate(9.0).q - q2).norm(), 1e-12);
  EXPECT_LT(traj.Evaluate(1.0).qd.norm(), 1e-12);
  EXPECT_NEAR(traj.Evaluate(2.0).q(1), 0.05, 1e-12);  // mid-way
  // (20): q''_d = q''_r + kq (q_r - q) + bq (q'_r - q').
  const JointReference r = traj.Evaluate(0.4);
  JointVector q = JointVector::Zero(), qd = JointVector::Zero();
  q(0) = 0.1;
  qd(1) = 0.2;
  const JointVector a = JointPdAcceleration(r, q, qd, 15.0, 10.0, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a(i), r.qdd(i) + 15.0 * (r.q(i) - q(i)) + 10.0 * (r.qd(i) - qd(i)), 1e-12);
  }
  EXPECT_EQ(a.tail(kMaxTrajectoryJoints - 3).norm(), 0.0);
}

}  // namespace
}  // namespace wbc::behaviour
