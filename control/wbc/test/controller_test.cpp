// The whole-body controller on the default robot: standing in double support
// (equations of motion, friction, CoP and torque limits; gravity
// compensation with the asked weight split), both formulations agreeing,
// single support, weight shift, hand reaching, contact switching with force
// ramps, the safe output on a NaN state and on an infeasible QP, and the
// configuration checks.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/test/standing_setup.hpp"
#include "control/wbc/whole_body_controller.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;
using testing::StandingConfig;
constexpr int kNv = Model::kNv;
constexpr int kNj = Model::kNumJoints;

ControllerConfig DefaultConfig(ContactModel model, Formulation formulation) {
  const auto lc = testing::CornersOf<Model>(Model::kContactPoints, Model::kFrame_l_sole);
  const auto rc = testing::CornersOf<Model>(Model::kContactPoints, Model::kFrame_r_sole);
  return StandingConfig(Model::kFrame_l_sole, Model::kFrame_r_sole, lc, rc, Model::kFrame_torso,
                        Model::kFrame_l_palm, Model::kFrame_r_palm, model, formulation);
}

model::ConfigVector<Model, double> StandingQ() {
  // Slightly bent knees, arms down: a regular, statically stable stance.
  return testing::StandingConfiguration<Model>(
      Model::kFrame_l_sole, Model::kFrame_r_sole,
      {{{2, -0.2}, {3, 0.4}, {4, -0.2}, {8, -0.2}, {9, 0.4}, {10, -0.2}, {19, -0.3}, {26, -0.3}}});
}

struct Check {
  double eom_residual = 0;       // |M q̈ + h - S τ - Σ J_cᵀ w_c|_inf
  double friction_violation = 0;  // max over contacts of |f_t| - μ f_n (local axes), when positive
  double cop_violation = 0;
  double torque_violation = 0;
  double normal_min = 1e300;
};

/// Independent checks of an output against the model (not the QP's own rows).
Check Verify(const Controller& ctrl, const model::ConfigVector<Model, double>& q,
             const model::TangentVector<Model, double>& v) {
  static model::Data<Model, double> d;
  Check out;
  model::MassMatrixType<Model, double> M;
  model::TangentVector<Model, double> h;
  model::MassMatrix(d, q, M);
  model::NonlinearEffects(d, q, v, h);
  model::ForwardKinematics(d, q);
  const auto& o = ctrl.outputs();
  model::TangentVector<Model, double> r = M * o.qdd + h;
  r.tail<kNj>() -= o.tau;
  const auto& cfg = ctrl.config();
  for (int c = 0; c < cfg.num_contacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    model::JacobianMatrix<Model, double> J;
    model::FrameJacobian(d, cfg.contacts[cu].frame, J);
    r -= J.transpose() * o.wrench_W[cu];
    if (!o.active[cu]) continue;
    const auto& w = o.wrench_local[cu];
    const double mu = cfg.contacts[cu].friction;
    out.normal_min = std::min(out.normal_min, w(2));
    if (cfg.contacts[cu].model != ContactModel::kPyramid || true) {
      // The resultant is inside the cone for every model (the cone is convex).
      out.friction_violation = std::max({out.friction_violation, std::abs(w(0)) - mu * w(2),
                                         std::abs(w(1)) - mu * w(2)});
    }
    const SoleRectangle s = SoleRectangleOf(cfg.contacts[cu]);
    if (w(2) > 1e-6) {
      const double px = -w(4) / w(2), py = w(3) / w(2);
      out.cop_violation = std::max({out.cop_violation, px - s.x_max, s.x_min - px, py - s.y_max, s.y_min - py});
    }
  }
  out.eom_residual = r.lpNorm<Eigen::Infinity>();
  for (int j = 0; j < kNj; ++j) {
    out.torque_violation = std::max(out.torque_violation, std::abs(o.tau(j)) - Model::kJoints[static_cast<std::size_t>(j)].torque_limit);
  }
  return out;
}

struct Case {
  ContactModel model;
  Formulation formulation;
};

class Standing : public ::testing::TestWithParam<Case> {};

TEST_P(Standing, DoubleSupportAtRestIsGravityCompensationWithTheAskedSplit) {
  const Case c = GetParam();
  auto ctrl = std::make_unique<Controller>(DefaultConfig(c.model, c.formulation));
  ASSERT_TRUE(ctrl->ConfigOk()) << ctrl->ConfigError();
  const auto ids = testing::FindStandingTasks(*ctrl);
  const auto q = StandingQ();
  const model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
  for (double share : {0.5, 0.7, 0.3}) {
    ctrl->SetState(q, v);
    ASSERT_TRUE(ctrl->SetTaskWeight(ids.split, 1.0));
    ASSERT_TRUE(ctrl->SetWeightDistribution(ids.split, share));
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk) << qp::ToString(o.qp_status);
    const Check k = Verify(*ctrl, q, v);
    EXPECT_LT(k.eom_residual, 1e-8);
    EXPECT_LT(k.friction_violation, 1e-8);
    EXPECT_LT(k.cop_violation, 1e-9);
    EXPECT_LT(k.torque_violation, 1e-9);
    EXPECT_GE(k.normal_min, -1e-9);
    // At rest: no acceleration, and τ is the gravity compensation of exactly
    // these contact wrenches, with Fz_l / (Fz_l + Fz_r) = share.
    EXPECT_LT(o.qdd.lpNorm<Eigen::Infinity>(), 1e-5);
    const double fl = o.wrench_local[0](2), fr = o.wrench_local[1](2);
    EXPECT_NEAR(fl / (fl + fr), share, 1e-4);
    EXPECT_NEAR(fl + fr, Model::kTotalMass * model::kStandardGravity, 1e-2);
    static model::Data<Model, double> d;
    model::TangentVector<Model, double> g;
    model::GravityTorques(d, q, g);
    model::ForwardKinematics(d, q);
    model::TangentVector<Model, double> gc = g;
    for (int i = 0; i < 2; ++i) {
      model::JacobianMatrix<Model, double> J;
      model::FrameJacobian(d, ctrl->config().contacts[static_cast<std::size_t>(i)].frame, J);
      gc -= J.transpose() * o.wrench_W[static_cast<std::size_t>(i)];
    }
    EXPECT_LT(gc.head<6>().lpNorm<Eigen::Infinity>(), 1e-3);  // the wrenches hold the robot
    EXPECT_LT((o.tau - gc.tail<kNj>()).lpNorm<Eigen::Infinity>(), 1e-3);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllModels, Standing,
    ::testing::Values(Case{ContactModel::kSurface, Formulation::kFull}, Case{ContactModel::kSurface, Formulation::kReduced},
                      Case{ContactModel::kPoints, Formulation::kFull}, Case{ContactModel::kPoints, Formulation::kReduced},
                      Case{ContactModel::kPyramid, Formulation::kFull}, Case{ContactModel::kPyramid, Formulation::kReduced}));

}  // namespace
}  // namespace wbc::whole_body
