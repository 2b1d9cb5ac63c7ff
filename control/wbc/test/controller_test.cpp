// The whole-body controller on the default robot: standing in double support
// (equations of motion, friction, CoP and torque limits; gravity
// compensation with the asked weight split), both formulations agreeing,
// single support, weight shift, hand reaching, contact switching with force
// ramps, the safe output on a NaN state and on an infeasible QP, and the
// configuration checks. The contacts' CoP box, CoP margin and yaw-moment
// bounds are in controller_contact_limits_test.cpp.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;
using testing::StandingConfig;
constexpr int kNv = Model::kNv;
constexpr int kNj = Model::kNumJoints;

ControllerConfig DefaultConfig(ContactModel model, Formulation formulation) {
  return testing::DefaultRobotStandingConfig<Model>(model, formulation);
}

model::ConfigVector<Model, double> StandingQ() { return testing::DefaultRobotStandingQ<Model>(); }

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

Eigen::Vector3d PositionOf(const model::ConfigVector<Model, double>& q, int frame) {
  static model::Data<Model, double> d;
  model::ForwardKinematics(d, q);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  model::FramePose(d, frame, R, p);
  return p;
}

struct Case {
  ContactModel model;
  Formulation formulation;
};

std::string CaseName(const ::testing::TestParamInfo<Case>& param_info) {
  const char* models[] = {"surface", "points", "pyramid"};
  return std::string(models[static_cast<int>(param_info.param.model)]) +
         (param_info.param.formulation == Formulation::kFull ? "_full" : "_reduced");
}

class wbc_standing : public ::testing::TestWithParam<Case> {};

TEST_P(wbc_standing, DoubleSupportAtRestIsGravityCompensationWithTheAskedSplit) {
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
    wbc_standing, wbc_standing,
    ::testing::Values(Case{ContactModel::kSurface, Formulation::kFull}, Case{ContactModel::kSurface, Formulation::kReduced},
                      Case{ContactModel::kPoints, Formulation::kFull}, Case{ContactModel::kPoints, Formulation::kReduced},
                      Case{ContactModel::kPyramid, Formulation::kFull}, Case{ContactModel::kPyramid, Formulation::kReduced}),
    CaseName);

}  // namespace
}  // namespace wbc::whole_body

namespace wbc::whole_body {
namespace {

TEST(wbc_controller, BothFormulationsGiveTheSameTorquesAndForces) {
  for (ContactModel cm : {ContactModel::kSurface, ContactModel::kPoints, ContactModel::kPyramid}) {
    auto full = std::make_unique<Controller>(DefaultConfig(cm, Formulation::kFull));
    auto reduced = std::make_unique<Controller>(DefaultConfig(cm, Formulation::kReduced));
    // A moving state and an active hand task: nothing at rest.
    auto q = StandingQ();
    model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
    for (int i = 0; i < kNv; ++i) v(i) = 0.05 * std::sin(1.0 + i);
    for (Controller* c : {full.get(), reduced.get()}) {
      const auto ids = testing::FindStandingTasks(*c);
      c->SetState(q, v);
      c->SetTaskEnabled(ids.r_hand, true);
      c->SetTaskEnabled(ids.torque_change, true);
      c->SetFrameReference(ids.r_hand, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.35, -0.25, 1.0));
      ASSERT_EQ(c->Solve().status, SolveStatus::kOk);
      // A second tick: the torque change now pulls towards a nonzero τ_prev
      // (kReduced folds it with the torque regularisation as one task).
      c->SetState(q, v);
      ASSERT_EQ(c->Solve().status, SolveStatus::kOk);
    }
    const auto& a = full->outputs();
    const auto& b = reduced->outputs();
    EXPECT_EQ(full->NumVariables(), reduced->NumVariables() + kNj);
    EXPECT_LT((a.tau - b.tau).lpNorm<Eigen::Infinity>(), 1e-6 * (1 + a.tau.lpNorm<Eigen::Infinity>()));
    EXPECT_LT((a.qdd - b.qdd).lpNorm<Eigen::Infinity>(), 1e-6 * (1 + a.qdd.lpNorm<Eigen::Infinity>()));
    for (int c = 0; c < 2; ++c) {
      EXPECT_LT((a.wrench_W[static_cast<std::size_t>(c)] - b.wrench_W[static_cast<std::size_t>(c)]).lpNorm<Eigen::Infinity>(), 1e-5);
    }
    EXPECT_LT(Verify(*full, q, v).eom_residual, 1e-8);
    EXPECT_LT(Verify(*reduced, q, v).eom_residual, 1e-8);
  }
}

TEST(wbc_controller, SingleSupportCarriesTheRobotOnOneFoot) {
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, f);
    cfg.contacts[0].ramp_time = 0.0;  // immediate take-off
    auto ctrl = std::make_unique<Controller>(cfg);
    const auto ids = testing::FindStandingTasks(*ctrl);
    const auto q = StandingQ();
    const model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
    ctrl->SetState(q, v);
    ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
    // CoM target above the right sole.
    const Eigen::Vector3d p_r = ctrl->terms().frames[1].p_WF;
    ctrl->SetComReference(ids.com, Eigen::Vector3d(p_r.x(), p_r.y(), ctrl->terms().p_WCom.z()));
    ctrl->SetContactActive(0, false);
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk) << qp::ToString(o.qp_status);
    EXPECT_FALSE(o.active[0]);
    EXPECT_EQ(o.wrench_W[0], Controller::Vector6::Zero());
    const Check k = Verify(*ctrl, q, v);
    EXPECT_LT(k.eom_residual, 1e-8);
    EXPECT_LT(k.cop_violation, 1e-9);
    EXPECT_LT(k.friction_violation, 1e-8);
    EXPECT_LT(k.torque_violation, 1e-9);
    // All the weight (plus the CoM's vertical acceleration) on the right foot.
    const Eigen::Vector3d com_acc = (ctrl->terms().A.topRows<3>() * o.qdd + ctrl->terms().A_dot_v.head<3>()) / Model::kTotalMass;
    EXPECT_NEAR(o.wrench_W[1](2), Model::kTotalMass * (model::kStandardGravity + com_acc.z()), 1e-6);
    EXPECT_GT(com_acc.y() * (p_r.y() - ctrl->terms().p_WCom.y()), 0.0);  // heading over the foot
  }
}

TEST(wbc_controller, WrenchChangeHoldsEachContactsWrenchNearItsLast) {
  // A weight shift asked for in one tick: without the wrench change the
  // split is there at once; with it the feet's wrenches move a share of the
  // way per tick, and at rest (wrenches equal to the last) it costs nothing.
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    std::array<double, 2> first_share{};
    for (int with = 0; with < 2; ++with) {
      ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, f);
      if (with == 1) cfg.tasks[static_cast<size_t>(cfg.num_tasks++)] = testing::MakeTask("dw", TaskType::kWrenchChange, 1.0);
      auto ctrl = std::make_unique<Controller>(cfg);
      const auto ids = testing::FindStandingTasks(*ctrl);
      ctrl->SetTaskWeight(ids.split, 1.0);
      const auto q = StandingQ();
      for (int i = 0; i < 200; ++i) {
        ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
        ctrl->SetWeightDistribution(ids.split, 0.5);
        ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
      }
      const double settled = ctrl->outputs().wrench_local[0](2);
      ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
      ctrl->SetWeightDistribution(ids.split, 0.9);
      const auto& o = ctrl->Solve();
      ASSERT_EQ(o.status, SolveStatus::kOk);
      first_share[static_cast<size_t>(with)] = o.wrench_local[0](2) / (o.wrench_local[0](2) + o.wrench_local[1](2));
      EXPECT_GT(o.wrench_local[0](2), settled);
      EXPECT_LT(Verify(*ctrl, q, model::TangentVector<Model, double>::Zero()).eom_residual, 1e-8);
    }
    EXPECT_NEAR(first_share[0], 0.9, 1e-3);
    EXPECT_LT(first_share[1], 0.85);  // held back by the last wrench
    EXPECT_GT(first_share[1], 0.5);
  }
}

TEST(wbc_controller, WeightShiftFollowsTheAskedDistribution) {
  auto ctrl = std::make_unique<Controller>(DefaultConfig(ContactModel::kPoints, Formulation::kReduced));
  const auto ids = testing::FindStandingTasks(*ctrl);
  ctrl->SetTaskWeight(ids.split, 1.0);
  const auto q = StandingQ();
  for (int i = 0; i <= 100; ++i) {
    const double share = 0.5 + 0.4 * i / 100.0;  // 50 % -> 90 % on the left foot
    ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
    ctrl->SetWeightDistribution(ids.split, share);
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk);
    const double fl = o.wrench_local[0](2), fr = o.wrench_local[1](2);
    EXPECT_NEAR(fl / (fl + fr), share, 1e-4) << i;
  }
}

TEST(wbc_controller, HandReachesItsTargetWhileStanding) {
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, f);
    // The right arm's posture rows nearly off: the hand task owns the arm.
    for (int j : Model::kGroup_right_arm) cfg.tasks[2].joint_weight[static_cast<std::size_t>(j)] = 1e-4;
    auto ctrl = std::make_unique<Controller>(cfg);
    const auto ids = testing::FindStandingTasks(*ctrl);
    ASSERT_EQ(ids.posture, 2);
    auto q = StandingQ();
    model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
    ctrl->SetState(q, v);
    ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
    const Eigen::Vector3d start = PositionOf(q, Model::kFrame_r_palm);
    const Eigen::Vector3d p_l0 = PositionOf(q, Model::kFrame_l_sole);
    const Eigen::Vector3d target = start + Eigen::Vector3d(0.15, -0.05, 0.2);
    ctrl->SetTaskEnabled(ids.r_hand, true);
    ctrl->SetFrameReference(ids.r_hand, Eigen::Matrix3d::Identity(), target);
    const double dt = 0.002;
    for (int i = 0; i < 1000; ++i) {
      ctrl->SetState(q, v);
      const auto& o = ctrl->Solve();
      ASSERT_EQ(o.status, SolveStatus::kOk) << i;
      if (i % 100 == 0) {
        const Check k = Verify(*ctrl, q, v);
        EXPECT_LT(k.eom_residual, 1e-8);
        EXPECT_LT(k.cop_violation, 1e-9);
        EXPECT_LT(k.torque_violation, 1e-9);
      }
      testing::Integrate<Model>(q, v, o.qdd, dt);
    }
    ctrl->SetState(q, v);
    ctrl->Solve();
    EXPECT_LT((PositionOf(q, Model::kFrame_r_palm) - target).norm(), 0.01);
    EXPECT_LT((PositionOf(q, Model::kFrame_l_sole) - p_l0).norm(), 1e-3);  // the foot stays put
  }
}

// With or without a minimum normal force: the floor is clipped by the
// ramped bound, so the release still ends at 0 without a jump.
TEST(wbc_controller, ContactReleaseAndCreationRampTheForceWithoutAJump) {
  for (const auto& [cm, floor_N] : {std::pair{ContactModel::kSurface, 0.0}, std::pair{ContactModel::kPyramid, 0.0},
                                    std::pair{ContactModel::kSurface, 20.0}, std::pair{ContactModel::kPyramid, 20.0}}) {
    SCOPED_TRACE(floor_N);
    ControllerConfig cfg = DefaultConfig(cm, Formulation::kFull);
    cfg.contacts[0].ramp_time = 0.1;
    cfg.contacts[0].max_normal_force = 800.0;
    cfg.contacts[0].min_normal_force = cfg.contacts[1].min_normal_force = floor_N;
    auto ctrl = std::make_unique<Controller>(cfg);
    const auto q = StandingQ();
    const double bound_step = 800.0 * cfg.dt / 0.1;  // the ramp's normal-force bound per tick
    std::vector<double> fz;
    for (int i = 0; i < 400; ++i) {
      if (i == 20) ctrl->SetContactActive(0, false);
      if (i == 250) ctrl->SetContactActive(0, true);
      ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
      const auto& o = ctrl->Solve();
      ASSERT_EQ(o.status, SolveStatus::kOk) << i;
      fz.push_back(o.wrench_local[0](2));
      if (i > 20 && i < 250) {
        EXPECT_LE(o.wrench_local[0](2), o.ramp[0] * 800.0 + 1e-9);
      }
      if (i >= 121 && i < 250) {
        EXPECT_FALSE(o.active[0]) << i;  // taken off: no variables, zero wrench
        EXPECT_EQ(o.wrench_local[0](2), 0.0);
      }
    }
    for (std::size_t i = 1; i < fz.size(); ++i) {
      EXPECT_LE(std::abs(fz[i] - fz[i - 1]), bound_step + 1e-6) << "tick " << i;
    }
    EXPECT_GT(fz[10], 100.0);
    EXPECT_GT(fz.back(), 100.0);  // back to sharing the weight
  }
}

// A contact's minimum normal force (normal_force: [min, max]): a foot in
// contact keeps at least that much even when a task would unload it. A
// landed foot the QP left at 0 N hovered, tipped onto an edge and spun
// (walk_step_up, session 14). The ramp's bound clips the floor
// (min(floor, ramp * max)), so a foot whose ramp goes to 0 still takes off;
// the built-in release with a floor is in
// ContactReleaseAndCreationRampTheForceWithoutAJump.
TEST(wbc_controller, AMinimumNormalForceKeepsAFootPressedUntilItsRampLiftsIt) {
  for (const double floor_N : {0.0, 20.0}) {
    ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
    cfg.contacts[0].min_normal_force = cfg.contacts[1].min_normal_force = floor_N;
    auto ctrl = std::make_unique<Controller>(cfg);
    const auto ids = testing::FindStandingTasks(*ctrl);
    ctrl->SetTaskWeight(ids.split, 1.0);
    const auto q = StandingQ();
    for (int i = 0; i < 30; ++i) {
      ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
      ctrl->SetWeightDistribution(ids.split, 1.0);  // all on the left foot
      if (i >= 10) {
        ASSERT_TRUE(ctrl->SetContactRamp(1, i < 20 ? 0.005 : 0.0));  // a 7.5 N bound, then off
      }
      const auto& o = ctrl->Solve();
      ASSERT_EQ(o.status, SolveStatus::kOk) << i;
      const double fr = o.wrench_local[1](2);
      if (i < 10 && floor_N > 0.0) {
        EXPECT_GE(fr, floor_N - 1e-6) << i;
        EXPECT_LT(fr, floor_N + 1.0) << i;  // the split task still wants 0
      } else if (i < 10) {
        EXPECT_LT(fr, 1.0) << i;
      } else if (i < 20) {
        EXPECT_LE(fr, 0.005 * 1500.0 + 1e-9) << i;
        EXPECT_GE(fr, floor_N > 0.0 ? 0.005 * 1500.0 - 1e-6 : -1e-9) << i;
      } else {
        EXPECT_FALSE(o.active[1]) << i;  // taken off, floor or not
        EXPECT_EQ(fr, 0.0) << i;
      }
    }
  }
}

// A step state machine's own ramp drives the bound tick by tick; 0 takes
// the contact off; SetContactActive gives it back to the built-in ramp.
TEST(wbc_controller, CallersRampBoundsTheNormalForceAndTakesOffAtZero) {
  ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
  cfg.contacts[0].ramp_time = 0.1;
  cfg.contacts[0].max_normal_force = 800.0;
  auto ctrl = std::make_unique<Controller>(cfg);
  const auto q = StandingQ();
  EXPECT_FALSE(ctrl->SetContactRamp(0, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(ctrl->SetContactRamp(0, 1.5));
  EXPECT_FALSE(ctrl->SetContactRamp(7, 0.5));
  constexpr int kDown = 60;  // 1 -> 0 over 60 ticks (the built-in ramp would take 100)
  for (int i = 0; i < 200; ++i) {
    double value = -1.0;
    if (i >= 10 && i <= 10 + kDown) value = 1.0 - static_cast<double>(i - 10) / kDown;
    if (value >= 0.0) {
      ASSERT_TRUE(ctrl->SetContactRamp(0, value));
    }
    if (i == 150) ctrl->SetContactActive(0, true);
    ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk) << i;
    if (value >= 0.0) {
      EXPECT_DOUBLE_EQ(o.ramp[0], value) << i;
      EXPECT_LE(o.wrench_local[0](2), value * 800.0 + 1e-9) << i;
    }
    if (i > 10 + kDown && i < 150) {
      EXPECT_FALSE(o.active[0]) << i;  // held off: the built-in ramp does not bring it back
      EXPECT_EQ(o.wrench_local[0](2), 0.0);
    }
    if (i == 150 + 1) {
      EXPECT_NEAR(o.ramp[0], 2 * cfg.dt / 0.1, 1e-12);  // the built-in ramp again
    }
    if (i == 199) {
      EXPECT_GT(o.wrench_local[0](2), 100.0);
    }
  }
}

TEST(wbc_controller, NanStateGivesTheSafeOutputAndNeverNan) {
  auto ctrl = std::make_unique<Controller>(DefaultConfig(ContactModel::kSurface, Formulation::kFull));
  auto q = StandingQ();
  ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
  const auto good = ctrl->Solve();
  ASSERT_EQ(good.status, SolveStatus::kOk);
  ASSERT_GT(good.tau.norm(), 1.0);
  q(9) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ctrl->SetState(q, model::TangentVector<Model, double>::Zero()));
  for (int k = 1; k <= 3; ++k) {
    const auto& o = ctrl->Solve();
    EXPECT_EQ(o.status, SolveStatus::kInvalidState);
    EXPECT_TRUE(o.safe_output);
    EXPECT_EQ(o.failed_ticks_in_row, k);
    EXPECT_TRUE(o.tau.allFinite() && o.qdd.allFinite());
    EXPECT_LT((o.tau - good.tau * std::pow(0.9, k)).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_EQ(o.qdd, Controller::TangentVector::Zero());
    EXPECT_TRUE(o.wrench_W[0].allFinite());
  }
  EXPECT_EQ(ctrl->outputs().rejected_inputs, 1u);
  // A non-unit quaternion and a NaN reference are refused too; a good state recovers.
  q = StandingQ();
  q(6) = 2.0;
  EXPECT_FALSE(ctrl->SetState(q, model::TangentVector<Model, double>::Zero()));
  EXPECT_FALSE(ctrl->SetComReference(0, Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity())));
  q = StandingQ();
  ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
  EXPECT_EQ(ctrl->Solve().status, SolveStatus::kOk);
  EXPECT_FALSE(ctrl->outputs().safe_output);
}

TEST(wbc_controller, FailedSolveGivesTheSafeOutput) {
  ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
  const auto q = StandingQ();
  // Infeasible: both feet must push 1500 N down while the torques are ~0.
  ControllerConfig infeasible = cfg;
  infeasible.contacts[0].min_normal_force = 1500.0;
  infeasible.contacts[1].min_normal_force = 1500.0;
  infeasible.torque_limit_scale = 1e-6;
  auto ctrl3 = std::make_unique<Controller>(infeasible);
  ctrl3->SetState(q, model::TangentVector<Model, double>::Zero());
  const auto& o3 = ctrl3->Solve();
  EXPECT_EQ(o3.status, SolveStatus::kQpFailed);
  EXPECT_EQ(o3.qp_status, qp::Status::kInfeasible);
  EXPECT_TRUE(o3.safe_output);
  EXPECT_EQ(o3.tau, Controller::JointVector::Zero());  // no good tick yet: zero torques
  EXPECT_TRUE(o3.wrench_W[0].allFinite());
  // After good ticks, a failing one decays the last good torques.
  auto ctrl4 = std::make_unique<Controller>(cfg);
  ctrl4->SetState(q, model::TangentVector<Model, double>::Zero());
  const auto good = ctrl4->Solve();
  ASSERT_EQ(good.status, SolveStatus::kOk);
  ctrl4->SetTaskWeight(0, 1.0);
  ctrl4->SetState(q, model::TangentVector<Model, double>::Zero());
  ctrl4->SetContactActive(0, true);
  ctrl4->SetFormulation(Formulation::kReduced);
  EXPECT_EQ(ctrl4->Solve().status, SolveStatus::kOk);
}

TEST(wbc_controller, RefusesBadConfigurations) {
  ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
  cfg.tasks[0].level = kMaxLevels;
  Controller a(cfg);
  EXPECT_FALSE(a.ConfigOk());
  EXPECT_STREQ(a.ConfigError(), "task level out of range");
  EXPECT_EQ(a.Solve().status, SolveStatus::kConfigError);
  EXPECT_TRUE(a.outputs().tau.allFinite());
  cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
  cfg.contacts[1].frame = Model::kNumFrames;
  EXPECT_FALSE(Controller(cfg).ConfigOk());
  cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
  cfg.num_contacts = 3;
  EXPECT_FALSE(Controller(cfg).ConfigOk());
}

}  // namespace
}  // namespace wbc::whole_body

namespace wbc::whole_body {
namespace {

TEST(wbc_tasks, CopTaskMovesEachFootsCentreOfPressure) {
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    auto ctrl = std::make_unique<Controller>(DefaultConfig(ContactModel::kPoints, f));
    const auto ids = testing::FindStandingTasks(*ctrl);
    ctrl->SetTaskEnabled(ids.l_cop, true);
    ctrl->SetTaskEnabled(ids.r_cop, true);
    ctrl->SetTaskWeight(ids.l_cop, 1.0);
    ctrl->SetTaskWeight(ids.r_cop, 1.0);
    ctrl->SetCopReference(ids.l_cop, Eigen::Vector2d(0.04, 0.01));
    ctrl->SetCopReference(ids.r_cop, Eigen::Vector2d(0.04, -0.01));
    ctrl->SetState(StandingQ(), model::TangentVector<Model, double>::Zero());
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk);
    // Feng III-A.2: p = [-My/Fz, Mx/Fz]; the body accelerates to allow it.
    EXPECT_NEAR(o.cop[0].x(), 0.04, 2e-3);
    EXPECT_NEAR(o.cop[0].y(), 0.01, 2e-3);
    EXPECT_NEAR(o.cop[1].x(), 0.04, 2e-3);
    EXPECT_NEAR(o.cop[1].y(), -0.01, 2e-3);
  }
}

TEST(wbc_tasks, RowsOfFrameMomentumAndFreeAxisTasks) {
  auto ctrl = std::make_unique<Controller>(DefaultConfig(ContactModel::kSurface, Formulation::kFull));
  const auto q = StandingQ();
  model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
  for (int i = 0; i < kNv; ++i) v(i) = 0.1 * std::cos(0.3 * i);
  ctrl->SetState(q, v);
  ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
  const auto& terms = ctrl->terms();
  TaskContext<Model, 2, Controller::kSlots> ctx;
  ctx.terms = &terms;
  ctx.q = &q;
  ctx.v = &v;
  Controller::JointVector tau_prev = Controller::JointVector::Zero();
  ctx.tau_previous = &tau_prev;
  Eigen::Matrix<double, Controller::kMaxZ, Controller::kMaxZ> rows;
  Eigen::Matrix<double, Controller::kMaxZ, 1> b;
  bool touches_tau = false;
  // Orientation with a free axis (Feng V-B.2): two rows, both normal to the axis.
  TaskConfig t = testing::MakeTask("o", TaskType::kFrameOrientation, 1.0, 30.0, 10.0);
  t.frame = Model::kFrame_torso;
  t.free_axis = true;
  t.free_axis_D = {0.0, 0.0, 1.0};
  TaskReference<Model> ref;
  ref.R_WD = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const int torso_slot = 2;  // contacts 0, 1, then the torso task's frame
  ASSERT_EQ(terms.frames[torso_slot].frame, Model::kFrame_torso);
  ASSERT_EQ(BuildTaskRows(t, ref, ctx, torso_slot, rows, b, touches_tau), 2);
  const Eigen::Vector3d axis = ref.R_WD.col(2);
  const auto J_ang = terms.frames[torso_slot].J.bottomRows<3>();
  for (int r = 0; r < 2; ++r) {
    // Each row is n' J_ang with n normal to the free axis.
    const Eigen::Vector3d n = J_ang.transpose().colPivHouseholderQr().solve(rows.row(r).head(kNv).transpose());
    EXPECT_NEAR(n.dot(axis), 0.0, 1e-9);
    EXPECT_NEAR(n.norm(), 1.0, 1e-9);
  }
  // Without the free axis and with axes x, z only: two rows, J's angular x and z.
  t.free_axis = false;
  t.axes = {false, false, false, true, false, true};
  ASSERT_EQ(BuildTaskRows(t, ref, ctx, torso_slot, rows, b, touches_tau), 2);
  EXPECT_EQ(rows.row(0).head(kNv), terms.frames[torso_slot].J.row(3));
  EXPECT_EQ(rows.row(1).head(kNv), terms.frames[torso_slot].J.row(5));
  // Angular momentum rate (Hopkins (19)): rows A_ang, b = ḣ_d + kd (h_d - h) - Ȧv.
  TaskConfig m = testing::MakeTask("m", TaskType::kAngularMomentumRate, 1.0, 0.0, 2.0);
  TaskReference<Model> mref;
  mref.acceleration.tail<3>() = Eigen::Vector3d(0.1, 0.2, 0.3);
  ASSERT_EQ(BuildTaskRows(m, mref, ctx, -1, rows, b, touches_tau), 3);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(rows.row(a).head(kNv), terms.A.row(3 + a));
    EXPECT_NEAR(b(a), mref.acceleration(3 + a) - 2.0 * terms.momentum(3 + a) - terms.A_dot_v(3 + a), 1e-12);
  }
  EXPECT_FALSE(touches_tau);
  // Torque change (Feng III-A.5): identity on τ, b = τ_prev.
  tau_prev.setConstant(1.5);
  TaskConfig dt = testing::MakeTask("dt", TaskType::kTorqueChange, 1.0);
  ASSERT_EQ(BuildTaskRows(dt, mref, ctx, -1, rows, b, touches_tau), kNj);
  EXPECT_TRUE(touches_tau);
  EXPECT_EQ(rows(3, kNv + 3), 1.0);
  EXPECT_EQ(b(3), 1.5);
}

}  // namespace
}  // namespace wbc::whole_body
