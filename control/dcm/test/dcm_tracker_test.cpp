// The DCM tracking law of Hopkins II-B on a point-mass plant driven by the
// momentum rate objective (19): convergence after a push, the integral term
// removing the steady error of a constant bias force (and its absence
// leaving one), tracking of a time-varying plan from a wrong start, angular
// momentum damping, bad-input handling, and no heap in the tick.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/dcm/dcm_tracker.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::dcm {
namespace {

constexpr double kG = 9.81;
constexpr double kMass = 61.0;

// Point mass: m x'' = f + d; the controller's net force is applied as is.
struct PointMass {
  Eigen::Vector3d p, v;
  void Step(const Eigen::Vector3d& f, const Eigen::Vector3d& d, double dt) {
    const Eigen::Vector3d a = (f + d) / kMass - kG * Eigen::Vector3d::UnitZ();
    p += dt * v + 0.5 * dt * dt * a;
    v += dt * a;
  }
};

DcmReference Standing(double height) {
  DcmReference r;
  r.omega = std::sqrt(kG / height);
  r.omega_dot = 0.0;
  r.xi = Eigen::Vector3d(0, 0, height);
  r.xi_dot.setZero();
  r.p_WVrp = r.xi;
  r.p_WCom = r.xi;
  return r;
}

// Runs the standing tracker for `seconds` and returns the final DCM error.
double StandAgainstBias(const DcmTrackerGains& gains, const Eigen::Vector3d& bias, double seconds,
                        const Eigen::Vector3d& initial_velocity) {
  DcmTracker tracker(gains);
  PointMass plant{Eigen::Vector3d(0, 0, 0.9), initial_velocity};
  DcmTrackerInput in;
  in.reference = Standing(0.9);
  in.mass_kg = kMass;
  DcmTrackerOutput out;
  const double dt = 1e-3;
  for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
    in.p_WCom = plant.p;
    in.v_WCom = plant.v;
    EXPECT_TRUE(tracker.Update(in, dt, out));
    plant.Step(out.f_W, bias, dt);
  }
  return (out.xi - in.reference.xi).norm();
}

TEST(DcmTracker, ConvergesAfterAPush) {
  DcmTrackerGains gains;
  gains.integral_limit_ms = Eigen::Vector3d::Constant(1.0);
  // A push: 0.4 m/s forward, 0.2 m/s sideways (xi error 0.14 m). Error
  // dynamics e' = -k e - K int e: with THOR's gains s^2 + 2.5 s + 0.75, the
  // slow pole at -0.35 /s, so 30 s take the error below 1e-4.
  const double e = StandAgainstBias(gains, Eigen::Vector3d::Zero(), 30.0, Eigen::Vector3d(0.4, 0.2, 0.0));
  EXPECT_LT(e, 1e-4);
}

TEST(DcmTracker, IntegralRemovesAConstantBias) {
  const Eigen::Vector3d bias(15.0, -10.0, 20.0);  // N: unmodelled force (model mass error, a cable)
  DcmTrackerGains proportional;
  proportional.k_integral.setZero();
  const double e_p = StandAgainstBias(proportional, bias, 40.0, Eigen::Vector3d::Zero());
  // P only: k_xi e = bias / (m (omega^2 - omega')) * (omega - omega'/omega): a steady error remains.
  const double w2 = kG / 0.9;
  const double expected_xy = std::hypot(15.0, 10.0) / (kMass * w2) * std::sqrt(w2) / 2.5;
  EXPECT_GT(e_p, 0.5 * expected_xy);
  DcmTrackerGains pi;
  pi.integral_limit_ms = Eigen::Vector3d::Constant(1.0);
  const double e_pi = StandAgainstBias(pi, bias, 40.0, Eigen::Vector3d::Zero());
  EXPECT_LT(e_pi, 0.01 * e_p);
}

TEST(DcmTracker, TracksAWalkingPlanFromAWrongStart) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  DcmPlanRequest req;
  const double h = 0.9;
  const Eigen::Vector3d f0(0, 0, 0), f1(0.3, 0.1, 0), f2(0.6, -0.1, 0), f3(0.6, 0, 0);
  auto seg = [](double T, Eigen::Vector3d a, Eigen::Vector3d b, double z) {
    VrpSegment s;
    s.duration_s = T;
    s.p_WCopStart = a;
    s.p_WCopEnd = b;
    s.com_z_end_W = z;
    return s;
  };
  int n = 0;
  req.segments[n++] = seg(0.5, f0, f1, h);
  req.segments[n++] = seg(0.8, f1, f1, h + 0.05);
  req.segments[n++] = seg(0.3, f1, f2, h);
  req.segments[n++] = seg(0.8, f2, f2, h - 0.05);
  req.segments[n++] = seg(0.4, f2, f3, h);
  req.segments[n++] = seg(3.0, f3, f3, h);
  req.num_segments = n;
  req.p_WComStart = Eigen::Vector3d(0, 0, h);
  ASSERT_EQ(planner->Plan(req), DcmPlanStatus::kOk);

  DcmTrackerGains gains;
  gains.integral_limit_ms = Eigen::Vector3d::Constant(1.0);
  DcmTracker tracker(gains);
  PointMass plant{Eigen::Vector3d(0.03, -0.02, h), Eigen::Vector3d::Zero()};
  DcmTrackerInput in;
  in.mass_kg = kMass;
  DcmTrackerOutput out;
  const double dt = 1e-3;
  // The closed-loop error must follow the linear error dynamics
  // e' = -k e - K int e per axis, whatever omega(t) does: integrate that
  // system beside the plant and compare.
  Eigen::Vector3d e_model = Eigen::Vector3d::Zero(), int_model = Eigen::Vector3d::Zero();
  double worst = 0.0, e_start = 0.0;
  for (int k = 0; k * dt < planner->Duration(); ++k) {
    ASSERT_TRUE(planner->Evaluate(k * dt, in.reference));
    in.p_WCom = plant.p;
    in.v_WCom = plant.v;
    ASSERT_TRUE(tracker.Update(in, dt, out));
    const Eigen::Vector3d e = out.xi - in.reference.xi;
    if (k == 0) {
      e_model = e;
      e_start = e.norm();
    }
    worst = std::max(worst, (e - e_model).norm());
    plant.Step(out.f_W, Eigen::Vector3d::Zero(), dt);
    int_model += dt * e_model;  // same order as the tracker: the integral first
    e_model += dt * (-gains.k_xi.cwiseProduct(e_model) - gains.k_integral.cwiseProduct(int_model));
  }
  EXPECT_GT(e_start, 0.03);
  EXPECT_LT(worst, 0.02 * e_start) << "closed loop vs linear error dynamics";
  EXPECT_LT((out.xi - in.reference.xi).norm(), 0.15 * e_start);
}

TEST(DcmTracker, FeedForwardAloneReproducesThePlannedVrp) {
  DcmTracker tracker;
  DcmTrackerInput in;
  in.reference = Standing(0.9);
  in.reference.omega_dot = 0.4;  // a time-varying instant
  in.reference.xi_dot = Eigen::Vector3d(0.1, 0.0, 0.02);
  const double a = in.reference.omega - in.reference.omega_dot / in.reference.omega;
  in.reference.p_WVrp = in.reference.xi - in.reference.xi_dot / a;
  in.mass_kg = kMass;
  in.p_WCom = Eigen::Vector3d(0.01, 0, 0.9);
  in.v_WCom = (in.reference.xi - in.p_WCom) * in.reference.omega;  // measured DCM = reference
  in.k_WCom = Eigen::Vector3d(0.0, 2.0, -1.0);
  DcmTrackerGains gains;
  gains.angular_momentum_damping = 3.0;
  tracker.SetGains(gains);
  DcmTrackerOutput out;
  ASSERT_TRUE(tracker.Update(in, 0.0, out));
  EXPECT_LT((out.p_WVrp - in.reference.p_WVrp).norm(), 1e-12);
  const double c = in.reference.omega * in.reference.omega - in.reference.omega_dot;
  EXPECT_LT((out.l_dot_W - kMass * c * (in.p_WCom - out.p_WVrp)).norm(), 1e-9);  // (19)
  EXPECT_LT((out.k_dot_W - Eigen::Vector3d(0.0, -6.0, 3.0)).norm(), 1e-12);      // (19), -b_k k
  EXPECT_NEAR(out.p_WCmp.z(), out.p_WVrp.z() - kG / c, 1e-12);                    // (5)
}

TEST(DcmTracker, BadInputIsCountedAndNeverApplied) {
  DcmTracker tracker;
  DcmTrackerInput in;
  in.reference = Standing(0.9);
  in.mass_kg = kMass;
  in.p_WCom = Eigen::Vector3d(0, 0, 0.9);
  DcmTrackerOutput out;
  ASSERT_TRUE(tracker.Update(in, 1e-3, out));
  in.v_WCom.x() = std::nan("");
  EXPECT_FALSE(tracker.Update(in, 1e-3, out));
  EXPECT_FALSE(out.valid);
  EXPECT_TRUE(out.f_W.allFinite() && out.p_WVrp.allFinite());
  EXPECT_LT((out.p_WVrp - in.reference.p_WVrp).norm(), 1e-12);  // feed-forward only
  EXPECT_EQ(out.integral_ms, Eigen::Vector3d::Zero());          // the integral did not see the NaN
  in.v_WCom.setZero();
  in.reference.omega = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(tracker.Update(in, 1e-3, out));
  EXPECT_TRUE(out.f_W.allFinite());
  in.reference = Standing(0.9);
  in.reference.omega_dot = 20.0;  // omega - omega'/omega < 0: the law is not defined
  EXPECT_FALSE(tracker.Update(in, 1e-3, out));
  EXPECT_EQ(tracker.RejectedInputs(), 3u);
}

TEST(DcmTracker, TickAllocatesNothing) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  DcmPlanRequest req;
  req.segments[0].duration_s = 1.0;
  req.segments[0].com_z_end_W = 0.9;
  req.num_segments = 1;
  req.p_WComStart = Eigen::Vector3d(0, 0, 0.9);
  ASSERT_EQ(planner->Plan(req), DcmPlanStatus::kOk);
  DcmTracker tracker;
  DcmTrackerInput in;
  in.mass_kg = kMass;
  in.p_WCom = Eigen::Vector3d(0.01, 0, 0.9);
  DcmTrackerOutput out;
  testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    planner->Evaluate(0.01 * k, in.reference);
    tracker.Update(in, 1e-3, out);
  }
  ASSERT_EQ(planner->Plan(req), DcmPlanStatus::kOk);  // replanning at a step onset: no heap either
  EXPECT_EQ(counter.Count(), 0u);
}

}  // namespace
}  // namespace wbc::dcm
