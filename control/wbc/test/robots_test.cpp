// The controller on robots of ../shared/robots (their models generated at
// build time from the URDF and the sole frames of test/data/<robot>.yaml):
// standing in double support satisfies the equations of motion to 1e-8, the
// friction, CoP and torque limits, is gravity compensation with the asked
// split at rest, and both formulations agree.
#include <gtest/gtest.h>

#include <Eigen/QR>

#include <cctype>
#include <memory>
#include <string>

#include WBC_ROBOT_HEADER
#include "control/wbc/test/standing_setup.hpp"
#include "control/wbc/whole_body_controller.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::WBC_ROBOT_NAMESPACE::Model;
using Controller = WholeBodyController<Model, 2>;
constexpr int kNj = Model::kNumJoints;

ControllerConfig Config(ContactModel cm, Formulation f) {
  const auto lc = testing::CornersOf<Model>(Model::kContactPoints, Model::kFrame_l_sole);
  const auto rc = testing::CornersOf<Model>(Model::kContactPoints, Model::kFrame_r_sole);
  return testing::StandingConfig(Model::kFrame_l_sole, Model::kFrame_r_sole, lc, rc, Model::kFrame_torso,
                                 Model::kFrame_l_hand, Model::kFrame_r_hand, cm, f);
}

bool Contains(const char* name, std::initializer_list<const char*> keys) {
  std::string lower(name);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const char* k : keys) {
    if (lower.find(k) != std::string::npos) return true;
  }
  return false;
}

/// Knees bent by 0.4 rad (towards the side of their range with room), hips
/// and ankle pitch by half of it the other way: a regular stance (straight
/// knees make the contact Jacobian singular).
model::ConfigVector<Model, double> Stance() {
  std::array<std::pair<int, double>, 8> joints{};
  std::size_t n = 0;
  for (int j = 0; j < kNj && n < joints.size(); ++j) {
    const auto& jd = Model::kJoints[static_cast<std::size_t>(j)];
    if (Contains(jd.name, {"knee"})) {
      const double s = jd.upper > -jd.lower ? 1.0 : -1.0;
      joints[n++] = {j, 0.4 * s};
    }
  }
  const double s = joints[0].second > 0 ? 1.0 : -1.0;
  for (int j = 0; j < kNj && n < joints.size(); ++j) {
    const auto& jd = Model::kJoints[static_cast<std::size_t>(j)];
    if (Contains(jd.name, {"hip_pitch", "hip_p"}) || Contains(jd.name, {"ankle_joint", "ankle_pitch", "ankle_p"})) {
      joints[n++] = {j, -0.2 * s};
    }
  }
  return testing::StandingConfiguration<Model>(Model::kFrame_l_sole, Model::kFrame_r_sole, joints);
}

TEST(WBC_ROBOT_SUITE, StandsInDoubleSupportWithGravityCompensation) {
  const auto q = Stance();
  const model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
  static model::Data<Model, double> d;
  model::MassMatrixType<Model, double> M;
  model::TangentVector<Model, double> h, g;
  model::MassMatrix(d, q, M);
  model::NonlinearEffects(d, q, v, h);
  model::GravityTorques(d, q, g);
  model::ForwardKinematics(d, q);
  std::array<model::JacobianMatrix<Model, double>, 2> J;
  model::FrameJacobian(d, Model::kFrame_l_sole, J[0]);
  model::FrameJacobian(d, Model::kFrame_r_sole, J[1]);
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    for (ContactModel cm : {ContactModel::kSurface, ContactModel::kPoints, ContactModel::kPyramid}) {
      auto ctrl = std::make_unique<Controller>(Config(cm, f));
      ASSERT_TRUE(ctrl->ConfigOk()) << ctrl->ConfigError();
      const auto ids = testing::FindStandingTasks(*ctrl);
      ctrl->SetTaskWeight(ids.split, 1.0);
      // Within what the feet moments allow at rest: the net CoP stays under the
      // CoM, so a split is only a redistribution of the feet moments.
      for (double share : {0.5, 0.55}) {
        ctrl->SetState(q, v);
        ctrl->SetWeightDistribution(ids.split, share);
        const auto& o = ctrl->Solve();
        ASSERT_EQ(o.status, SolveStatus::kOk) << qp::ToString(o.qp_status) << " model " << int(cm) << " f " << int(f);
        model::TangentVector<Model, double> r = M * o.qdd + h;
        r.tail<kNj>() -= o.tau;
        model::TangentVector<Model, double> gc = g;
        for (int c = 0; c < 2; ++c) {
          const auto cu = static_cast<std::size_t>(c);
          r -= J[cu].transpose() * o.wrench_W[cu];
          gc -= J[cu].transpose() * o.wrench_W[cu];
          const auto& w = o.wrench_local[cu];
          const double mu = ctrl->config().contacts[cu].friction;
          EXPECT_GE(w(2), -1e-9);
          EXPECT_LE(std::abs(w(0)), mu * w(2) + 1e-8);
          EXPECT_LE(std::abs(w(1)), mu * w(2) + 1e-8);
          const SoleRectangle s = SoleRectangleOf(ctrl->config().contacts[cu]);
          EXPECT_LE(-w(4) / w(2), s.x_max + 1e-9);
          EXPECT_GE(-w(4) / w(2), s.x_min - 1e-9);
          EXPECT_LE(w(3) / w(2), s.y_max + 1e-9);
          EXPECT_GE(w(3) / w(2), s.y_min - 1e-9);
        }
        EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-8);
        for (int j = 0; j < kNj; ++j) {
          EXPECT_LE(std::abs(o.tau(j)), Model::kJoints[static_cast<std::size_t>(j)].torque_limit + 1e-9);
        }
        const double fl = o.wrench_local[0](2), fr = o.wrench_local[1](2);
        EXPECT_NEAR(fl / (fl + fr), share, 1e-4);
        EXPECT_LT(o.qdd.lpNorm<Eigen::Infinity>(), 1e-4) << o.qdd.transpose() << "\nfz " << fl << " " << fr;
        EXPECT_LT((o.tau - gc.tail<kNj>()).lpNorm<Eigen::Infinity>(), 1e-2);
      }
    }
  }
}

TEST(WBC_ROBOT_SUITE, BothFormulationsAgree) {
  const auto q = Stance();
  model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
  for (int i = 0; i < Model::kNv; ++i) v(i) = 0.03 * std::cos(0.5 + i);
  // A velocity the contacts allow (the feet do not move): without ankle roll
  // (H1) the feet's motions are dependent, and a velocity that moves them
  // would make J q̈ = -J̇v inconsistent.
  {
    static model::Data<Model, double> d;
    model::ForwardKinematics(d, q);
    Eigen::Matrix<double, 12, Model::kNv> Jc;
    model::JacobianMatrix<Model, double> J;
    model::FrameJacobian(d, Model::kFrame_l_sole, J);
    Jc.topRows<6>() = J;
    model::FrameJacobian(d, Model::kFrame_r_sole, J);
    Jc.bottomRows<6>() = J;
    const Eigen::MatrixXd Jd = Jc;
    const Eigen::VectorXd vd = v;
    v -= Jd.completeOrthogonalDecomposition().solve(Jd * vd);
    ASSERT_LT((Jc * v).norm(), 1e-10);
  }
  // Soft no-acceleration rows (Feng's choice): with H1's dependent foot rows
  // the hard equalities are consistent only to rounding once v != 0, which the
  // solver may (rightly) call infeasible.
  ControllerConfig ca = Config(ContactModel::kPyramid, Formulation::kFull);
  ControllerConfig cb = Config(ContactModel::kPyramid, Formulation::kReduced);
  for (ControllerConfig* c : {&ca, &cb}) {
    for (int k = 0; k < 2; ++k) c->contacts[static_cast<std::size_t>(k)].hard_no_acceleration = false;
    c->tasks[5].enabled = true;  // r_hand, held at its first-tick position
  }
  auto a = std::make_unique<Controller>(ca);
  auto b = std::make_unique<Controller>(cb);
  for (Controller* c : {a.get(), b.get()}) {
    c->SetState(q, v);
    ASSERT_EQ(c->Solve().status, SolveStatus::kOk) << qp::ToString(c->outputs().qp_status);
  }
  EXPECT_LT((a->outputs().tau - b->outputs().tau).lpNorm<Eigen::Infinity>(),
            1e-6 * (1 + a->outputs().tau.lpNorm<Eigen::Infinity>()));
  EXPECT_LT((a->outputs().wrench_W[0] - b->outputs().wrench_W[0]).lpNorm<Eigen::Infinity>(), 1e-5);
}

}  // namespace
}  // namespace wbc::whole_body
