// The whole-body controller's contact limits on the default robot, checked
// from the solved wrenches rather than the QP's own rows: a partial foothold's
// CoP box, the contacts' CoP margin, and the surface contact's yaw moment
// inside the sole's contact wrench cone.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;

ControllerConfig DefaultConfig(ContactModel model, Formulation formulation) {
  return testing::DefaultRobotStandingConfig<Model>(model, formulation);
}

model::ConfigVector<Model, double> StandingQ() { return testing::DefaultRobotStandingQ<Model>(); }

// A partial foothold's CoP box (SetContactCopBox): the solved CoP of that
// sole stays in it; bad boxes are refused; ResetContactCopBox gives the
// whole sole back.
TEST(wbc_controller, ContactCopBoxBoundsTheSolvedCop) {
  ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
  auto ctrl = std::make_unique<Controller>(cfg);
  const auto q = StandingQ();
  const SoleRectangle full = SoleRectangleOf(cfg.contacts[0]);
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ctrl->SetContactCopBox(0, {full.x_min - 0.01, full.x_max, full.y_min, full.y_max}));  // outside the sole
  EXPECT_FALSE(ctrl->SetContactCopBox(0, {0.05, 0.0, full.y_min, full.y_max}));                      // min > max
  EXPECT_FALSE(ctrl->SetContactCopBox(0, {kNaN, full.x_max, full.y_min, full.y_max}));
  EXPECT_FALSE(ctrl->SetContactCopBox(7, full));
  // The toe part only (as on a step's edge): x >= 0.8 of the way to the toe.
  const double x_edge = full.x_min + 0.8 * (full.x_max - full.x_min);
  const SoleRectangle whole = CopRectangleOf(cfg.contacts[0]);
  EXPECT_EQ(ctrl->ContactCopBox(0).x_min, whole.x_min);  // none set: the whole sole's
  EXPECT_TRUE(std::isnan(ctrl->ContactCopBox(7).x_min));
  ASSERT_TRUE(ctrl->SetContactCopBox(0, {x_edge, full.x_max, full.y_min, full.y_max}));
  EXPECT_EQ(ctrl->ContactCopBox(0).x_min, x_edge);
  EXPECT_EQ(ctrl->ContactCopBox(0).x_max, full.x_max);
  double cop_x_boxed = 0.0, cop_x_whole = 0.0;
  for (int i = 0; i < 20; ++i) {
    ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk) << i;
    ASSERT_GT(o.wrench_local[0](2), 1.0);
    EXPECT_GE(o.cop[0].x(), x_edge - 1e-6) << i;
    cop_x_boxed = o.cop[0].x();
  }
  ASSERT_TRUE(ctrl->ResetContactCopBox(0));
  EXPECT_EQ(ctrl->ContactCopBox(0).x_min, whole.x_min);
  for (int i = 0; i < 20; ++i) {
    ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk) << i;
    cop_x_whole = o.cop[0].x();
  }
  EXPECT_LT(cop_x_whole, x_edge - 1e-3);  // standing, the whole sole's CoP is not on the toe
  EXPECT_GT(cop_x_boxed, cop_x_whole);
}

// cop_margin: the CoM asked to accelerate 0.2 m forward drives both soles'
// CoP to their heels (behind the CoM, to push it ahead); with the margin the
// solved CoP stops that far inside the corners' rectangle, without it on the
// rectangle's edge.
TEST(wbc_controller, CopMarginKeepsTheSolvedCopInsideTheSole) {
  const auto q = StandingQ();
  static model::Data<Model, double> d;
  model::ForwardKinematics(d, q);
  const Eigen::Vector3d com_ahead = model::CenterOfMass(d) + Eigen::Vector3d(0.2, 0.0, 0.0);
  const SoleRectangle full = SoleRectangleOf(DefaultConfig(ContactModel::kSurface, Formulation::kFull).contacts[0]);
  double cop_x[2] = {0.0, 0.0};
  for (int with_margin = 0; with_margin < 2; ++with_margin) {
    ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, Formulation::kFull);
    for (int c = 0; c < cfg.num_contacts; ++c) cfg.contacts[static_cast<std::size_t>(c)].cop_margin = with_margin ? 0.02 : 0.0;
    auto ctrl = std::make_unique<Controller>(cfg);
    const int com = ctrl->FindTask("com");
    ASSERT_GE(com, 0);
    ASSERT_TRUE(ctrl->SetComReference(com, com_ahead));
    ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk);
    for (int c = 0; c < 2; ++c) {
      ASSERT_GT(o.wrench_local[static_cast<std::size_t>(c)](2), 1.0);
      EXPECT_GE(o.cop[static_cast<std::size_t>(c)].x(), full.x_min + (with_margin ? 0.02 : 0.0) - 1e-6);
    }
    cop_x[with_margin] = o.cop[0].x();
  }
  EXPECT_LT(cop_x[0], full.x_min + 1e-3);  // on the heel edge without the margin
  EXPECT_GT(cop_x[1], cop_x[0] + 0.019);
}

// The surface contact's yaw moment: the whole robot asked to spin up about
// z at 400 N m (far more than two soles can give) gets each sole's torsional
// moment only up to its wrench cone's bound (contact_model.hpp
// YawMomentRow), checked here from the solved wrench independently of
// the QP's rows; without those rows the soles were given all of it.
TEST(wbc_controller, SurfaceContactsYawMomentStaysInsideTheSolesWrenchCone) {
  const auto q = StandingQ();
  for (const Formulation formulation : {Formulation::kFull, Formulation::kReduced}) {
    ControllerConfig cfg = DefaultConfig(ContactModel::kSurface, formulation);
    auto ctrl = std::make_unique<Controller>(cfg);
    const auto ids = testing::FindStandingTasks(*ctrl);
    ASSERT_TRUE(ctrl->SetTaskEnabled(ids.momentum, true));
    ASSERT_TRUE(ctrl->SetTaskWeight(ids.momentum, 100.0));
    ASSERT_TRUE(ctrl->SetMomentumReference(ids.momentum, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 400.0)));
    ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
    const auto& o = ctrl->Solve();
    ASSERT_EQ(o.status, SolveStatus::kOk) << qp::ToString(o.qp_status);
    double yaw_total = 0.0;
    for (int c = 0; c < 2; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      const SoleRectangle b = CopRectangleOf(cfg.contacts[cu]);
      const double X = 0.5 * (b.x_max - b.x_min), Y = 0.5 * (b.y_max - b.y_min), mu = cfg.contacts[cu].friction;
      const Eigen::Vector3d centre(0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max), 0.0);
      const auto& w = o.wrench_local[cu];
      const Eigen::Vector3d f = w.head<3>(), tau = w.tail<3>() - centre.cross(f);  // about the box centre
      const double tz_max = mu * (X + Y) * f.z() - std::abs(Y * f.x() + mu * tau.x()) - std::abs(X * f.y() + mu * tau.y());
      const double tz_min = -mu * (X + Y) * f.z() + std::abs(Y * f.x() - mu * tau.x()) + std::abs(X * f.y() - mu * tau.y());
      EXPECT_LE(tau.z(), tz_max + 1e-6) << c;
      EXPECT_GE(tau.z(), tz_min - 1e-6) << c;
      yaw_total += w(5);
    }
    // It still turns as far as the soles allow: the bound binds, the moment is not zero.
    EXPECT_GT(yaw_total, 0.5 * 0.7 * (0.12 + 0.06) * 300.0);
  }
}

}  // namespace
}  // namespace wbc::whole_body
