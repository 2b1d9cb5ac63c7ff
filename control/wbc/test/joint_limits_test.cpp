// Joint limits against hard contacts (docs/whole-body-controller.md, "Joint
// limits and hard contacts"): a knee at its limit with its velocity towards
// it asks, through the position-limit acceleration bound (Hopkins (14)), for
// a deceleration that the two held soles and the torque limits cannot give.
// That QP is infeasible; with relax_joint_limits the controller solves the
// tick again with those bounds soft, flags and counts it, and the result is a valid whole-body
// solution (equations of motion, contacts held, torque limits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/cost_terms_check.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;
constexpr int kNv = Model::kNv;
constexpr int kNj = Model::kNumJoints;
constexpr int kLKnee = 3, kRKnee = 9;

ControllerConfig Config(Formulation f, Priorities p) {
  ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(ContactModel::kSurface, f);
  cfg.priorities = p;
  cfg.relax_joint_limits = true;
  if (p == Priorities::kStrict) {
    cfg.tasks[0].level = 1;  // com below the rest: two levels
    // The default strict mode, kEquality: its kept rows imply an inequality
    // that level 0 met only to round-off, which the QP once called a
    // numerical_failure (control/qp/dual_active_set.hpp, "Honesty").
    EXPECT_EQ(cfg.strict_mode, StrictMode::kEquality);
  }
  return cfg;
}

model::ConfigVector<Model, double> Q(double l_knee) {
  return testing::StandingConfiguration<Model>(
      Model::kFrame_l_sole, Model::kFrame_r_sole,
      {{{2, -0.2}, {3, l_knee}, {4, -0.2}, {8, -0.2}, {9, 0.4}, {10, -0.2}, {19, -0.3}, {26, -0.3}}});
}

/// The left knee just inside its lower limit (0), extending towards it at
/// l_knee_velocity, the right knee flexing: the legs disagree on what the
/// held base must do.
model::TangentVector<Model, double> V(double l_knee_velocity) {
  model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
  v(kNv - kNj + kLKnee) = l_knee_velocity;
  v(kNv - kNj + kRKnee) = -l_knee_velocity;
  return v;
}

// Hopkins (14) with T = 0.05 s: q̈_knee >= (0 - 0.05 + 0.05 * 7) / 0.05² = 120 rad/s².
constexpr double kKneeQ = 0.05, kKneeV = -7.0;

struct Residuals {
  double eom = 0, contact_acceleration = 0, torque_over_limit = 0;
};

/// Independent of the QP's rows: M q̈ + h = Sᵀτ + Σ Jᵀw, the held soles'
/// acceleration J q̈ + J̇v, and |τ| against the torque limits.
Residuals Check(const Controller& ctrl, const model::ConfigVector<Model, double>& q,
                const model::TangentVector<Model, double>& v) {
  static model::Data<Model, double> d;
  model::MassMatrixType<Model, double> M;
  model::TangentVector<Model, double> h;
  model::MassMatrix(d, q, M);
  model::NonlinearEffects(d, q, v, h);
  const auto& o = ctrl.outputs();
  model::TangentVector<Model, double> r = M * o.qdd + h;
  r.tail<kNj>() -= o.tau;
  Residuals out;
  for (int c = 0; c < 2; ++c) {
    const auto& f = ctrl.terms().frames[static_cast<std::size_t>(c)];
    r -= f.J.transpose() * o.wrench_W[static_cast<std::size_t>(c)];
    out.contact_acceleration = std::max(out.contact_acceleration, (f.J * o.qdd + f.bias).lpNorm<Eigen::Infinity>());
  }
  out.eom = r.lpNorm<Eigen::Infinity>();
  for (int j = 0; j < kNj; ++j) {
    out.torque_over_limit = std::max(out.torque_over_limit,
                                     std::abs(o.tau(j)) - Model::kJoints[static_cast<std::size_t>(j)].torque_limit);
  }
  return out;
}

TEST(wbc_joint_limits, KneeIntoItsLimitWithBothSolesHeldIsSolvedWithSoftBoundsAndCounted) {
  for (Priorities p : {Priorities::kWeighted, Priorities::kStrict}) {
    for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
      SCOPED_TRACE(std::string(p == Priorities::kWeighted ? "weighted" : "strict") +
                   (f == Formulation::kFull ? " full" : " reduced"));
      const auto q = Q(kKneeQ);
      const auto v = V(kKneeV);
      // The contacts alone are feasible: without the joint bounds the tick is
      // an ordinary one.
      ControllerConfig unbounded = Config(f, p);
      unbounded.position_limits = false;
      unbounded.velocity_limits = false;
      auto free_ctrl = std::make_unique<Controller>(unbounded);
      free_ctrl->SetState(q, v);
      ASSERT_EQ(free_ctrl->Solve().status, SolveStatus::kOk) << qp::ToString(free_ctrl->outputs().qp_status);
      EXPECT_FALSE(free_ctrl->outputs().joint_limits_relaxed);
      // With them and relax_joint_limits off: the QP is infeasible, the
      // tick fails (the safe output).
      ControllerConfig strict_limits = Config(f, p);
      strict_limits.relax_joint_limits = false;
      auto failing = std::make_unique<Controller>(strict_limits);
      failing->SetState(q, v);
      EXPECT_EQ(failing->Solve().status, SolveStatus::kQpFailed);
      EXPECT_EQ(failing->outputs().qp_status, qp::Status::kInfeasible);
      EXPECT_TRUE(failing->outputs().safe_output);
      EXPECT_EQ(failing->outputs().joint_limit_relaxations, 0u);
      // relax_joint_limits on: the tick is solved, flagged and counted.
      auto ctrl = std::make_unique<Controller>(Config(f, p));
      for (unsigned tick = 1; tick <= 2; ++tick) {
        ctrl->SetState(q, v);
        const auto& o = ctrl->Solve();
        ASSERT_EQ(o.status, SolveStatus::kOk) << qp::ToString(o.qp_status);
        EXPECT_FALSE(o.safe_output);
        EXPECT_TRUE(o.joint_limits_relaxed);
        EXPECT_EQ(o.joint_limit_relaxations, tick);
      }
      const auto& o = ctrl->outputs();
      // The relaxed solve's soft rows are terms of the cost the walk between
      // ticks sees (the QP report's), though SolveProblem has reset its level.
      const testing::CostTermsSum sum = testing::SumCostTerms(*ctrl);
      EXPECT_TRUE(sum.kinds.count(Controller::CostTerm::kSoftJointLimit));
      EXPECT_NEAR(sum.terms_less_constant, sum.objective, 1e-8 * std::max(1.0, std::abs(sum.objective)));
      EXPECT_LT(sum.gradient_gap, 1e-8 * sum.gradient_scale);
      const Residuals r = Check(*ctrl, q, v);
      EXPECT_LT(r.eom, 1e-7);
      EXPECT_LT(r.contact_acceleration, 1e-7);  // the soles stay held
      EXPECT_LT(r.torque_over_limit, 1e-6);  // the solver's feasibility tolerance (strict: ~3e-8)
      ASSERT_TRUE(o.tau.allFinite());
      // The bound could not be met (that was the infeasibility), but the
      // soft row still decelerates the knee, harder than without any bound.
      const double qdd_knee = o.qdd(kNv - kNj + kLKnee);
      const double bound = (0.0 - kKneeQ - 0.05 * kKneeV) / (0.05 * 0.05);
      // Until the surface contact's yaw moment was bounded (contact_model.hpp
      // YawMomentRow) it even reversed the knee (+15.8 rad/s²), on
      // ±89 N m of torsional moment, one of them on the unloaded left sole;
      // within the soles' wrench cones it slows the knee from about -300 to
      // about -22 rad/s².
      const double qdd_free = free_ctrl->outputs().qdd(kNv - kNj + kLKnee);
      EXPECT_LT(qdd_knee, bound);
      EXPECT_LT(qdd_free, -100.0);
      EXPECT_GT(qdd_knee, 0.2 * qdd_free);
      // Level 1: only the knee's bound was soft; every other joint's bound
      // (recomputed here from Hopkins (14) and the velocity limit) held.
      // Level 2 (no joint bound hard) is the fallback when level 1 fails
      // numerically, which it does on aarch64 for this state.
      ASSERT_GE(o.joint_limit_relaxation_level, 1);
      ASSERT_LE(o.joint_limit_relaxation_level, 2);
      const ControllerConfig cfg = Config(f, p);
      const double T = cfg.position_limit_horizon;
      for (int j = 0; j < kNj && o.joint_limit_relaxation_level == 1; ++j) {
        if (j == kLKnee) continue;
        const model::JointData& jd = Model::kJoints[static_cast<std::size_t>(j)];
        const double qj = q(Model::kNq - kNj + j), vj = v(kNv - kNj + j);
        double plo = -1e300, phi = 1e300, vlo = -1e300, vhi = 1e300;
        if (jd.lower <= jd.upper) {
          plo = (jd.lower - qj - T * vj) / (T * T);
          phi = (jd.upper - qj - T * vj) / (T * T);
        }
        if (jd.velocity_limit > 0.0) {
          const double vmax = jd.velocity_limit * cfg.velocity_limit_scale;
          vlo = (-vmax - vj) / cfg.dt;
          vhi = (vmax - vj) / cfg.dt;
        }
        double lo = std::max(plo, vlo), hi = std::min(phi, vhi);
        if (lo > hi) std::tie(lo, hi) = std::pair(plo, phi);  // outside a limit: the position bound
        const double qdd = o.qdd(kNv - kNj + j);
        EXPECT_GE(qdd, lo - 1e-6) << "joint " << j;
        EXPECT_LE(qdd, hi + 1e-6) << "joint " << j;
      }
      // Away from the limit the bounds hold and nothing is relaxed.
      ctrl->SetState(Q(0.4), V(-1.0));
      EXPECT_EQ(ctrl->Solve().status, SolveStatus::kOk);
      EXPECT_FALSE(ctrl->outputs().joint_limits_relaxed);
      EXPECT_EQ(ctrl->outputs().joint_limit_relaxations, 2u);
    }
  }
}

TEST(wbc_joint_limits, AQpInfeasibleWithoutTheJointBoundsStillFails) {
  // The relaxed solve drops only the joint bounds: contacts that cannot be
  // satisfied (both soles pushing 1500 N with ~zero torques) still fail.
  ControllerConfig cfg = Config(Formulation::kFull, Priorities::kWeighted);
  cfg.contacts[0].min_normal_force = 1500.0;
  cfg.contacts[1].min_normal_force = 1500.0;
  cfg.torque_limit_scale = 1e-6;
  auto ctrl = std::make_unique<Controller>(cfg);
  ctrl->SetState(Q(kKneeQ), V(kKneeV));
  const auto& o = ctrl->Solve();
  EXPECT_EQ(o.status, SolveStatus::kQpFailed);
  EXPECT_EQ(o.qp_status, qp::Status::kInfeasible);
  EXPECT_TRUE(o.safe_output);
  EXPECT_FALSE(o.joint_limits_relaxed);
  EXPECT_EQ(o.joint_limit_relaxation_level, 0);
  EXPECT_EQ(o.joint_limit_relaxations, 0u);
}

}  // namespace
}  // namespace wbc::whole_body

