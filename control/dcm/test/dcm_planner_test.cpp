// The time-varying DCM planner against closed forms and against its own
// dynamics: constant height reduces to the classic constant-omega DCM
// (closed-form backward recursion), reverse-time integration agrees with
// forward integration of Hopkins (4) under the planned VRP, the vertical
// components are consistent with the explicit CoM height (Riccati omega),
// and the plan is continuous across segments.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/dcm/time_varying_dcm_planner.hpp"

namespace wbc::dcm {
namespace {

constexpr double kG = 9.81;

VrpSegment Segment(double T, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double z_end) {
  VrpSegment s;
  s.duration_s = T;
  s.p_WCopStart = a;
  s.p_WCopEnd = b;
  s.com_z_end_W = z_end;
  return s;
}

// A three-step walk on flat ground: DS, SS, DS, SS, DS, SS, final DS, hold.
DcmPlanRequest FlatWalk(double height) {
  DcmPlanRequest req;
  const Eigen::Vector3d mid(0, 0, 0), f1(0.2, 0.1, 0), f2(0.4, -0.1, 0), f3(0.6, 0.1, 0), end(0.6, 0.0, 0);
  int n = 0;
  req.segments[n++] = Segment(0.4, mid, f1, height);
  req.segments[n++] = Segment(0.8, f1, f1, height);
  req.segments[n++] = Segment(0.3, f1, f2, height);
  req.segments[n++] = Segment(0.8, f2, f2, height);
  req.segments[n++] = Segment(0.3, f2, f3, height);
  req.segments[n++] = Segment(0.8, f3, f3, height);
  req.segments[n++] = Segment(0.4, f3, end, height);
  req.segments[n++] = Segment(1.5, end, end, height);
  req.num_segments = n;
  req.p_WComStart = Eigen::Vector3d(0, 0, height);
  req.max_dt_s = 0.005;
  return req;
}

TEST(DcmPlanner, ConstantHeightIsTheClassicDcm) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  const double dz = 0.9;
  const DcmPlanRequest req = FlatWalk(dz);
  ASSERT_EQ(planner->Plan(req), DcmPlanStatus::kOk);
  const double w = std::sqrt(kG / dz);

  // Closed form, backwards over the segments: for a VRP linear in time,
  // xi = r + r'/w + C e^{w t}; at the final end xi = r (rest).
  const int n = req.num_segments;
  std::array<Eigen::Vector3d, kMaxDcmSegments + 1> xi_boundary;
  const Eigen::Vector3d up(0, 0, dz);
  xi_boundary[static_cast<std::size_t>(n)] = req.segments[static_cast<std::size_t>(n - 1)].p_WCopEnd + up;
  for (int i = n - 1; i >= 0; --i) {
    const VrpSegment& s = req.segments[static_cast<std::size_t>(i)];
    const Eigen::Vector3d r0 = s.p_WCopStart + up, r1 = s.p_WCopEnd + up;
    const Eigen::Vector3d rdot = (r1 - r0) / s.duration_s;
    xi_boundary[static_cast<std::size_t>(i)] =
        r0 + rdot / w + (xi_boundary[static_cast<std::size_t>(i) + 1] - r1 - rdot / w) * std::exp(-w * s.duration_s);
  }
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const VrpSegment& s = req.segments[static_cast<std::size_t>(i)];
    const Eigen::Vector3d r0 = s.p_WCopStart + up, r1 = s.p_WCopEnd + up;
    const Eigen::Vector3d rdot = (r1 - r0) / s.duration_s;
    for (int j = 0; j <= 20; ++j) {
      const double tau = s.duration_s * j / 20.0;
      const Eigen::Vector3d expected =
          r0 + rdot * tau + rdot / w +
          (xi_boundary[static_cast<std::size_t>(i) + 1] - r1 - rdot / w) * std::exp(w * (tau - s.duration_s));
      DcmReference ref;
      ASSERT_TRUE(planner->Evaluate(planner->SegmentStart(i) + tau, ref));
      worst = std::max(worst, (ref.xi - expected).norm());
      EXPECT_NEAR(ref.omega, w, 1e-9);
      EXPECT_NEAR(ref.omega_dot, 0.0, 1e-9);
      EXPECT_NEAR(ref.p_WVrp.z(), dz, 1e-12);  // VRP at CoM height
    }
  }
  EXPECT_LT(worst, 1e-7) << "worst deviation from the closed form " << worst;
}

// A step up onto a 0.1 m platform with a CoM height change while walking:
// omega varies, the VRP leaves the CoM height.
DcmPlanRequest StepUp() {
  DcmPlanRequest req;
  const double h = 0.85;
  const Eigen::Vector3d mid(0, 0, 0), f1(0.25, 0.1, 0.1), f2(0.5, -0.1, 0.1), end(0.5, 0, 0.1);
  int n = 0;
  req.segments[n++] = Segment(0.5, mid, mid + Eigen::Vector3d(0, 0.1, 0), h);
  req.segments[n++] = Segment(0.8, mid + Eigen::Vector3d(0, 0.1, 0), mid + Eigen::Vector3d(0.02, 0.1, 0), h - 0.03);
  req.segments[n++] = Segment(0.5, mid + Eigen::Vector3d(0.02, 0.1, 0), f1 + Eigen::Vector3d(0, 0, 0), h + 0.1);
  req.segments[n++] = Segment(0.8, f1, f1, h + 0.12);
  req.segments[n++] = Segment(0.5, f1, f2, h + 0.1);
  req.segments[n++] = Segment(0.8, f2, f2, h + 0.08);
  req.segments[n++] = Segment(0.5, f2, end, h + 0.1);
  req.segments[n++] = Segment(1.5, end, end, h + 0.1);
  req.num_segments = n;
  req.p_WComStart = Eigen::Vector3d(0, 0, h);
  req.max_dt_s = 0.005;
  return req;
}

// Worst difference between the plan and forward RK4 integration of (4)
// under the planned VRP and omega, started from the plan every 0.5 s; forward
// the DCM is unstable (error growth e^{omega t}), so each window is 1 s long.
void ExpectForwardMatchesReverse(const DcmPlanRequest& request, double tolerance) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  ASSERT_EQ(planner->Plan(request), DcmPlanStatus::kOk);
  // Forward integration of Hopkins (4) under the planned VRP and omega,
  // started from the plan at several instants; forward the DCM is unstable
  // (error growth e^{omega t}), so each window is 1 s long.
  const double dt = 1e-4;
  double worst = 0.0;
  double omega_min = 1e9, omega_max = 0.0;
  for (double t0 = 0.0; t0 + 1.0 <= planner->Duration(); t0 += 0.5) {
    DcmReference r;
    ASSERT_TRUE(planner->Evaluate(t0, r));
    Eigen::Vector3d xi = r.xi;
    auto f = [&](double t, const Eigen::Vector3d& x) {
      DcmReference q;
      planner->Evaluate(t, q);
      omega_min = std::min(omega_min, q.omega);
      omega_max = std::max(omega_max, q.omega);
      return Eigen::Vector3d((q.omega - q.omega_dot / q.omega) * (x - q.p_WVrp));
    };
    for (int k = 0; k < 10000; ++k) {
      const double t = t0 + dt * k;
      const Eigen::Vector3d k1 = f(t, xi), k2 = f(t + dt / 2, xi + dt / 2 * k1), k3 = f(t + dt / 2, xi + dt / 2 * k2),
                            k4 = f(t + dt, xi + dt * k3);
      xi += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    ASSERT_TRUE(planner->Evaluate(t0 + 1.0, r));
    worst = std::max(worst, (xi - r.xi).norm());
  }
  EXPECT_LT(worst, tolerance) << "forward vs reverse " << worst;
  EXPECT_GT(omega_max - omega_min, 0.05) << "the test plan must exercise a varying omega";
}

TEST(DcmPlanner, ReverseTimeIntegrationMatchesForwardDynamics) { ExpectForwardMatchesReverse(StepUp(), 1e-5); }

TEST(DcmPlanner, ReverseTimeIntegrationMatchesForwardDynamicsAcrossACopJump) {
  // The CoP may jump between segments (an initial-condition shift, a caller's
  // choice): Evaluate() must use each segment's own side of the boundary.
  DcmPlanRequest req = StepUp();
  req.segments[3].p_WCopStart += Eigen::Vector3d(0.03, -0.02, 0.0);
  req.segments[5].p_WCopEnd += Eigen::Vector3d(-0.02, 0.01, 0.0);
  // The forward check's fixed steps straddle the jumps (first order there).
  ExpectForwardMatchesReverse(req, 5e-5);
  // Inside the last knot interval before a jump the interpolation must use
  // the ending segment's VRP: integrate (4) finely from the knot 5 ms before
  // the boundary to the middle of the interval and compare.
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  ASSERT_EQ(planner->Plan(req), DcmPlanStatus::kOk);
  const double tb = planner->SegmentStart(3), h = 0.005;
  DcmReference r;
  planner->Evaluate(tb - h, r);
  Eigen::Vector3d xi = r.xi;
  const int steps = 100;
  const double dt = 0.5 * h / steps;
  for (int k = 0; k < steps; ++k) {
    auto f = [&](double t, const Eigen::Vector3d& x) {
      DcmReference q;
      planner->Evaluate(t, q);
      return Eigen::Vector3d((q.omega - q.omega_dot / q.omega) * (x - q.p_WVrp));
    };
    const double t = tb - h + dt * k;
    const Eigen::Vector3d k1 = f(t, xi), k2 = f(t + dt / 2, xi + dt / 2 * k1), k3 = f(t + dt / 2, xi + dt / 2 * k2),
                          k4 = f(t + dt, xi + dt * k3);
    xi += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  planner->Evaluate(tb - 0.5 * h, r);
  EXPECT_LT((xi - r.xi).norm(), 1e-7);
}

TEST(DcmPlanner, RiccatiOmegaIsConsistentWithTheVerticalCom) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  ASSERT_EQ(planner->Plan(StepUp()), DcmPlanStatus::kOk);
  double worst_z = 0.0, worst_xi_z = 0.0, worst_riccati = 0.0;
  for (double t = 0.0; t <= planner->Duration(); t += 0.01) {
    DcmReference r;
    ASSERT_TRUE(planner->Evaluate(t, r));
    // The integrated CoM reference follows the explicit height trajectory.
    worst_z = std::max(worst_z, std::abs(r.p_WCom.z() - r.com_z));
    // The vertical DCM is that of the explicit trajectory, Hopkins (1).
    worst_xi_z = std::max(worst_xi_z, std::abs(r.xi.z() - (r.com_z + r.com_z_dot / r.omega)));
    // omega^2 - omega' = (z'' + g)/(z - z_cop), omega' by central differences
    // (off the segment boundaries, where the min-jerk z''' jumps and a
    // central difference would see the kink in omega'').
    bool near_boundary = false;
    for (int i = 0; i <= planner->NumSegments(); ++i) {
      const double tb = i < planner->NumSegments() ? planner->SegmentStart(i) : planner->Duration();
      near_boundary = near_boundary || std::abs(t - tb) < 1e-3;
    }
    if (!near_boundary) {
      DcmReference a, b;
      planner->Evaluate(t - 1e-4, a);
      planner->Evaluate(t + 1e-4, b);
      const double omega_dot = (b.omega - a.omega) / 2e-4;
      const double c = (r.com_z_ddot + kG) / (r.com_z - r.p_WCop.z());
      worst_riccati = std::max(worst_riccati, std::abs(r.omega * r.omega - omega_dot - c));
    }
  }
  EXPECT_LT(worst_z, 1e-6);
  EXPECT_LT(worst_xi_z, 1e-6);
  EXPECT_LT(worst_riccati, 1e-4);
}

TEST(DcmPlanner, PlanIsContinuousAcrossSegments) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  ASSERT_EQ(planner->Plan(StepUp()), DcmPlanStatus::kOk);
  for (int i = 1; i < planner->NumSegments(); ++i) {
    const double tb = planner->SegmentStart(i);
    DcmReference a, b;
    planner->Evaluate(tb - 1e-7, a);
    planner->Evaluate(tb + 1e-7, b);
    EXPECT_LT((a.xi - b.xi).norm(), 1e-6) << "segment " << i;
    EXPECT_LT((a.xi_dot - b.xi_dot).norm(), 1e-5) << "segment " << i;  // VRP continuous -> xi' continuous
    EXPECT_LT((a.p_WCom - b.p_WCom).norm(), 1e-6) << "segment " << i;
    EXPECT_LT(std::abs(a.omega - b.omega), 1e-6) << "segment " << i;
  }
  // And everywhere: the largest change of xi over 1 ms is bounded by the
  // largest DCM speed times 1 ms (no jumps at knots either).
  double worst_step = 0.0;
  DcmReference prev;
  planner->Evaluate(0.0, prev);
  for (double t = 1e-3; t <= planner->Duration(); t += 1e-3) {
    DcmReference r;
    planner->Evaluate(t, r);
    worst_step = std::max(worst_step, (r.xi - prev.xi).norm() / 1e-3 - r.xi_dot.norm());
    prev = r;
  }
  EXPECT_LT(worst_step, 0.05);
}

TEST(DcmPlanner, StartCopSensitivityMatchesAPerturbedPlan) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  DcmPlanRequest req = StepUp();
  ASSERT_EQ(planner->Plan(req), DcmPlanStatus::kOk);
  const double sens = planner->StartCopSensitivity();
  DcmReference a, b;
  planner->Evaluate(0.0, a);
  req.segments[0].p_WCopStart += Eigen::Vector3d(0.03, -0.02, 0.0);
  ASSERT_EQ(planner->Plan(req), DcmPlanStatus::kOk);
  planner->Evaluate(0.0, b);
  // The DCM is linear in the horizontal VRP: the prediction is exact up to integration error.
  EXPECT_LT(((b.xi - a.xi).head<2>() - sens * Eigen::Vector2d(0.03, -0.02)).norm(), 1e-9);
  EXPECT_NEAR(b.xi.z(), a.xi.z(), 1e-12);
  // Constant omega, constant-then-linear VRP: s(0) = 1 - (1 - e^{-w T})/(w T).
  DcmPlanRequest flat = FlatWalk(0.9);
  ASSERT_EQ(planner->Plan(flat), DcmPlanStatus::kOk);
  const double w = std::sqrt(kG / 0.9), T = flat.segments[0].duration_s;
  EXPECT_NEAR(planner->StartCopSensitivity(), 1.0 - (1.0 - std::exp(-w * T)) / (w * T), 1e-9);
  EXPECT_GT(sens, 0.2);
}

TEST(DcmPlanner, RefusesBadInputAndKeepsThePreviousPlan) {
  auto planner = std::make_unique<TimeVaryingDcmPlanner>();
  DcmReference r;
  EXPECT_FALSE(planner->Evaluate(0.0, r));
  ASSERT_EQ(planner->Plan(FlatWalk(0.9)), DcmPlanStatus::kOk);
  DcmReference before;
  ASSERT_TRUE(planner->Evaluate(1.0, before));

  DcmPlanRequest bad = FlatWalk(0.9);
  bad.segments[2].p_WCopEnd.x() = std::nan("");
  EXPECT_EQ(planner->Plan(bad), DcmPlanStatus::kNonFinite);
  bad = FlatWalk(0.9);
  bad.segments[1].duration_s = 0.0;
  EXPECT_EQ(planner->Plan(bad), DcmPlanStatus::kBadDuration);
  bad = FlatWalk(0.9);
  bad.segments[3].com_z_end_W = 0.01;
  EXPECT_EQ(planner->Plan(bad), DcmPlanStatus::kComTooLow);
  bad = FlatWalk(0.9);
  bad.num_segments = 0;
  EXPECT_EQ(planner->Plan(bad), DcmPlanStatus::kNoSegments);
  bad.num_segments = kMaxDcmSegments + 1;
  EXPECT_EQ(planner->Plan(bad), DcmPlanStatus::kTooManySegments);
  // A height drop so fast that z'' < -g: no positive omega.
  bad = FlatWalk(0.9);
  bad.segments[1].com_z_end_W = 0.3;
  bad.segments[1].duration_s = 0.1;
  EXPECT_EQ(planner->Plan(bad), DcmPlanStatus::kNoPositiveOmega);

  EXPECT_FALSE(planner->Evaluate(std::nan(""), r));
  ASSERT_TRUE(planner->Evaluate(1.0, r));
  EXPECT_EQ(r.xi, before.xi);  // the previous plan survived every refusal
}

}  // namespace
}  // namespace wbc::dcm
