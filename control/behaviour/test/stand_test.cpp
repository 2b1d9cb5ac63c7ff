// The stand behaviour on the point-mass test plant: standing still, push
// recovery on both feet and on one (with the largest impulse survived found
// by bisection and printed), the double -> single -> double support
// sequence with its ramps and touchdown detection, Feng's desired-CoM offset
// removing a CoM model error, upper-body trajectory tracking by (20), bad
// input, and no heap in the tick.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "control/behaviour/stand_behaviour.hpp"
#include "control/behaviour/test/lipm_plant.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::behaviour {
namespace {

constexpr double kDt = 0.002;

struct Rig {
  StandBehaviour stand;
  test_plant::LipmPlant plant;
  StandMeasurement m;
  StandReferences ref;
  Eigen::Vector3d com_bias = Eigen::Vector3d::Zero();  // model error of the CoM estimate
  double min_margin = 1e9;

  explicit Rig(const StandConfig& config = StandConfig{}) {
    plant.sole[0].p_W = Eigen::Vector3d(0, 0.1, 0);
    plant.sole[1].p_W = Eigen::Vector3d(0, -0.1, 0);
    plant.p = Eigen::Vector3d(0, 0, config.com_height_m);
    plant.force_z = {300.0, 300.0};
    Measure();
    EXPECT_TRUE(stand.Start(m, config, 0));
  }
  void Measure() {
    m.p_WCom = plant.p + com_bias;
    m.v_WCom = plant.v;
    m.sole = plant.sole;
    m.sole_force_z_N = plant.force_z;
    m.p_WCop = plant.cop;
  }
  bool Tick(const Eigen::Vector3d& push = Eigen::Vector3d::Zero()) {
    Measure();
    const bool ok = stand.Tick(m, kDt, ref);
    plant.Step(ref.momentum.p_WCmp, ref.momentum.f_W.z(), push, ref.contacts, kDt);
    if (ref.free_foot_active) plant.MoveFoot(ref.free_foot, ref.free_foot_ref.p_W, ref.free_foot_ref.R_W);
    Eigen::Vector2d unused;
    min_margin = std::min(min_margin, test_plant::SignedDistance(plant.SupportPolygon(), plant.cop.head<2>(), &unused));
    return ok;
  }
  void Run(double seconds) {
    for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) ASSERT_TRUE(Tick());
  }
  double DcmError() const { return (plant.Dcm(ref.dcm.omega) - ref.dcm.xi).head<2>().norm(); }
};

TEST(BehaviourStand, StandsStillThirtySecondsWithoutAllocating) {
  auto rig = std::make_unique<Rig>();
  const Eigen::Vector3d start = rig->plant.p;
  wbc::testing::AllocationCounter counter;
  rig->Run(30.0);
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_LT((rig->plant.p - start).norm(), 1e-4);
  EXPECT_EQ(rig->ref.state, StandState::kSteady);
  EXPECT_TRUE(rig->ref.valid);
}

// Pushes the standing plant with an impulse (0.1 s of constant force on the
// back, +x, or sideways) and reports whether it recovered: after 6 s the DCM is back
// within 5 mm of its reference.
bool SurvivesPush(bool single_support, double impulse_Ns, int lateral = 0) {
  auto rig = std::make_unique<Rig>();
  if (single_support) {
    EXPECT_TRUE(rig->stand.RequestSupport(Support::kLeft));
    rig->Run(4.0);
    EXPECT_EQ(rig->ref.state, StandState::kSteady);
    EXPECT_EQ(rig->ref.support, Support::kLeft);
  }
  const Eigen::Vector3d push = lateral == 0 ? Eigen::Vector3d(impulse_Ns / 0.1, 0, 0)
                                             : Eigen::Vector3d(0, lateral * impulse_Ns / 0.1, 0);
  for (int k = 0; k < static_cast<int>(0.1 / kDt); ++k) rig->Tick(push);
  for (int k = 0; k < static_cast<int>(6.0 / kDt); ++k) {
    rig->Tick();
    if (rig->DcmError() > 0.5) return false;  // fallen: the DCM ran away
  }
  return rig->DcmError() < 0.005;
}

double LargestSurvivedImpulse(bool single_support, int lateral = 0) {
  double lo = 0.0, hi = 200.0;  // N s
  EXPECT_FALSE(SurvivesPush(single_support, hi, lateral));
  for (int i = 0; i < 14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (SurvivesPush(single_support, mid, lateral) ? lo : hi) = mid;
  }
  return lo;
}

TEST(BehaviourStand, PushRecoveryOnBothFeetAndOnOne) {
  const double both = LargestSurvivedImpulse(false);
  const double one = LargestSurvivedImpulse(true);
  std::printf("[stand push recovery, point mass 61 kg, CoM 0.85 m, 0.24 x 0.12 m soles] largest impulse survived: "
              "double support %.2f N s, single support %.2f N s\n",
              both, one);
  // For the point mass an impulse J moves the DCM by J / (m omega); it is
  // recovered while the CoP (held inside the support) can still pull the DCM
  // back, i.e. roughly while J / (m omega) is below the distance to the
  // support edge, less the PI law's overshoot.
  // Pushed from the back, both stances have the same 12 cm from the DCM to
  // the toe edge of the soles (the feet are side by side), and the same limit.
  EXPECT_NEAR(both, one, 0.05 * both);
  // Pushed sideways (towards the right, away from the left stance foot) the
  // double support has 16 cm to the edge, the single support 6 cm.
  const double side_both = LargestSurvivedImpulse(false, -1);
  const double side_one = LargestSurvivedImpulse(true, -1);
  std::printf("[stand push recovery, sideways] double support %.2f N s, single support (left foot) %.2f N s\n",
              side_both, side_one);
  EXPECT_GT(side_both, 2.0 * side_one);
  EXPECT_GT(side_one, 1.0);
  // Kept at a margin below the bisected limits.
  EXPECT_TRUE(SurvivesPush(false, 0.8 * both));
  EXPECT_TRUE(SurvivesPush(true, 0.8 * one));
  EXPECT_TRUE(SurvivesPush(true, 0.8 * side_one, -1));
}

TEST(BehaviourStand, DoubleToSingleToDoubleSupport) {
  auto rig = std::make_unique<Rig>();
  ASSERT_TRUE(rig->stand.RequestSupport(Support::kLeft));
  EXPECT_FALSE(rig->stand.RequestSupport(Support::kRight));  // busy
  std::array<double, 2> prev{1.0, 1.0};
  double max_step = 0.0;
  bool saw_unloading = false, saw_lifting = false;
  for (int k = 0; k < static_cast<int>(4.0 / kDt); ++k) {
    ASSERT_TRUE(rig->Tick());
    for (std::size_t f = 0; f < 2; ++f) {
      max_step = std::max(max_step, std::abs(rig->ref.contacts[f].ramp - prev[f]));
      prev[f] = rig->ref.contacts[f].ramp;
    }
    saw_unloading = saw_unloading || rig->ref.state == StandState::kUnloading;
    if (rig->ref.state == StandState::kLifting) {
      saw_lifting = true;
      EXPECT_EQ(rig->ref.contacts[1].ramp, 0.0);  // lifted only once unloaded
    }
  }
  EXPECT_TRUE(saw_unloading && saw_lifting);
  EXPECT_EQ(rig->ref.support, Support::kLeft);
  EXPECT_EQ(rig->ref.contacts[1].mode, ContactMode::kSwing);
  EXPECT_NEAR(rig->plant.sole[1].p_W.z(), 0.05, 1e-9);  // the free foot is up
  EXPECT_LT((rig->plant.p.head<2>() - rig->plant.sole[0].p_W.head<2>()).norm(), 2e-3);  // CoM over the stance sole
  EXPECT_LE(max_step, 1.5 * kDt / 0.2 + 1e-9);  // ramps continuous
  rig->Run(2.0);  // balancing on one foot
  EXPECT_LT(rig->DcmError(), 1e-3);

  ASSERT_TRUE(rig->stand.RequestSupport(Support::kDouble));
  bool saw_loading = false;
  for (int k = 0; k < static_cast<int>(5.0 / kDt); ++k) {
    ASSERT_TRUE(rig->Tick());
    saw_loading = saw_loading || rig->ref.state == StandState::kLoading;
  }
  EXPECT_TRUE(saw_loading);  // touchdown detected from the sole force
  EXPECT_EQ(rig->ref.support, Support::kDouble);
  EXPECT_EQ(rig->ref.state, StandState::kSteady);
  EXPECT_DOUBLE_EQ(rig->ref.contacts[1].ramp, 1.0);
  EXPECT_LT(rig->plant.p.head<2>().norm(), 2e-3);  // back between the feet
  EXPECT_GE(rig->min_margin, -1e-9);
}

TEST(BehaviourStand, FengOffsetRemovesACoMModelError) {
  // The CoM estimate is 2 cm ahead and 1 cm left of the true CoM. The
  // controller places the CoP under the estimate, so the true CoM drifts
  // until the DCM integral holds the CoP under the true CoM: k_Xi I =
  // omega b (0.1 m s here, hence the wider anti-windup limit). The estimate
  // then sits on the target and the true CoM is off by b.
  const Eigen::Vector3d bias(0.02, 0.01, 0.0);
  StandConfig without;
  without.tracker.integral_limit_ms = Eigen::Vector3d::Constant(0.2);
  without.com_offset_integrator = false;
  auto a = std::make_unique<Rig>(without);
  a->com_bias = bias;
  a->Run(30.0);
  // Without it the true CoM settles off the target by the model error.
  EXPECT_NEAR((a->plant.p.head<2>() + bias.head<2>()).norm(), 0.0, 1e-3);
  // Feng V-A.3 compares the target with the measured CoP (the true CoM when
  // static) and moves the target by b.
  StandConfig with = without;
  with.com_offset_integrator = true;
  with.com_offset_gain_per_s = 0.5;
  auto b = std::make_unique<Rig>(with);
  b->com_bias = bias;
  b->Run(30.0);
  EXPECT_LT(b->plant.p.head<2>().norm(), 1e-3);  // the true CoM is over the middle of the feet
  EXPECT_LT((b->ref.com_offset - bias.head<2>()).norm(), 1e-3);
}

TEST(BehaviourStand, TracksUpperBodyJointTrajectories) {
  StandConfig config;
  auto rig = std::make_unique<Rig>(config);
  const int n = 18;  // the default robot's upper body: waist, arms, neck
  rig->m.q_upper.setZero();
  ASSERT_TRUE(rig->stand.Start(rig->m, config, n));
  JointTrajectory traj;
  JointVector q0 = JointVector::Zero(), q1 = JointVector::Zero();
  for (int i = 0; i < n; ++i) q1(i) = 0.05 * (i + 1) * (i % 2 == 0 ? 1.0 : -1.0);
  ASSERT_TRUE(traj.Reset(n, q0));
  ASSERT_TRUE(traj.Append(2.0, q1));
  ASSERT_TRUE(rig->stand.SetUpperBodyTrajectory(traj));
  // The joints as double integrators driven by (20) (an ideal QP).
  JointVector q = JointVector::Zero(), qd = JointVector::Zero();
  double worst = 0.0;
  for (int k = 0; k < static_cast<int>(4.0 / kDt); ++k) {
    rig->m.q_upper = q;
    rig->m.qd_upper = qd;
    ASSERT_TRUE(rig->stand.Tick(rig->m, kDt, rig->ref));
    qd += kDt * rig->ref.qdd_upper;
    q += kDt * qd;
    worst = std::max(worst, (q - traj.Evaluate((k + 1) * kDt).q).head(n).cwiseAbs().maxCoeff());
  }
  EXPECT_LT((q - q1).head(n).norm(), 1e-3);
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(rig->ref.qdd_upper.tail(kMaxTrajectoryJoints - n).norm(), 0.0);
}

// The soles measure no CoP when both are unloaded or their sensor frames are
// lost (the pipeline's NetMeasuredCop_W is NaN then): the balance goes on and
// Feng's integrator holds its offset.
TEST(BehaviourStand, AMissingMeasuredCopHoldsTheIntegratorOnly) {
  StandConfig config;
  config.com_offset_integrator = true;
  auto rig = std::make_unique<Rig>(config);
  rig->com_bias = Eigen::Vector3d(0.02, 0.0, 0.0);
  rig->Run(2.0);
  const Eigen::Vector2d offset = rig->ref.com_offset;
  ASSERT_GT(offset.norm(), 1e-3);  // it was integrating
  for (int k = 0; k < 100; ++k) {
    rig->Measure();
    rig->m.p_WCop = Eigen::Vector3d::Constant(std::nan(""));
    ASSERT_TRUE(rig->stand.Tick(rig->m, kDt, rig->ref));
    EXPECT_TRUE(rig->ref.valid);
    EXPECT_TRUE(rig->ref.momentum.f_W.allFinite());
  }
  EXPECT_EQ(rig->ref.com_offset, offset);
}

// A squat: the DCM reference's height and ω follow the CoM height asked for
// (before, the reference stayed at the start height and pulled the CoM back up).
TEST(BehaviourStand, ALoweredComMovesTheDcmHeightAndOmega) {
  EXPECT_FALSE(StandBehaviour{}.SetComHeight(0.8));  // not started
  auto rig = std::make_unique<Rig>();
  rig->Run(0.5);
  EXPECT_NEAR(rig->ref.dcm.omega, std::sqrt(9.81 / 0.85), 1e-12);
  ASSERT_TRUE(rig->stand.SetComHeight(0.75));
  rig->Tick();
  EXPECT_NEAR(rig->ref.dcm.omega, std::sqrt(9.81 / 0.75), 1e-12);
  EXPECT_NEAR(rig->ref.dcm.xi.z(), 0.75, 1e-12);      // the soles are at z = 0
  EXPECT_NEAR(rig->ref.dcm.p_WCop.z(), 0.0, 1e-12);   // the CoP stays on the ground
  for (double bad : {std::nan(""), 0.05, -0.8}) EXPECT_FALSE(rig->stand.SetComHeight(bad));
  rig->Tick();
  EXPECT_NEAR(rig->ref.dcm.omega, std::sqrt(9.81 / 0.75), 1e-12);
}

TEST(BehaviourStand, BadInputIsNeverApplied) {
  auto rig = std::make_unique<Rig>();
  rig->Run(0.1);
  const StandReferences good = rig->ref;
  rig->m.p_WCom.x() = std::nan("");
  EXPECT_FALSE(rig->stand.Tick(rig->m, kDt, rig->ref));
  EXPECT_FALSE(rig->ref.valid);
  EXPECT_EQ(rig->ref.momentum.f_W, good.momentum.f_W);
  EXPECT_FALSE(rig->stand.RequestSupport(Support::kDouble));  // already there
}

}  // namespace
}  // namespace wbc::behaviour
