// The cost laid open term by term (ForEachCostTerm, the simulator's QP
// report), and the friction-use regularisation that puts the tangential
// force on the loaded sole.
#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/cost_terms_check.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;

void AddTask(ControllerConfig& cfg, const TaskConfig& t) { cfg.tasks[static_cast<std::size_t>(cfg.num_tasks++)] = t; }

struct Case {
  ContactModel model;
  Formulation formulation;
};

// The terms' w |A x - b|^2 at the solution, less their constant w |b|^2, is
// the solver's objective 1/2 x'Hx + g'x, and their gradients add up to
// H x + g: the terms are the folded cost, row for row. Every kind of term is
// in: tasks, the τ tasks merged (kReduced), a soft contact's no-acceleration.
TEST(wbc_cost_terms, TheTermsAreTheCostTheSolverMinimised) {
  for (const Case c : {Case{ContactModel::kSurface, Formulation::kFull}, Case{ContactModel::kSurface, Formulation::kReduced},
                       Case{ContactModel::kPoints, Formulation::kFull}, Case{ContactModel::kPyramid, Formulation::kReduced}}) {
    ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(c.model, c.formulation);
    cfg.contacts[1].hard_no_acceleration = false;
    cfg.contacts[1].no_acceleration_weight = 1e3;
    AddTask(cfg, testing::MakeTask("friction_use", TaskType::kFrictionUse, 0.1));
    for (int i = 0; i < cfg.num_tasks; ++i) {
      if (std::string(cfg.tasks[static_cast<std::size_t>(i)].name) == "torque_change") {
        cfg.tasks[static_cast<std::size_t>(i)].enabled = true;
      }
    }
    auto ctrl = std::make_unique<Controller>(cfg);
    ASSERT_TRUE(ctrl->ConfigOk()) << ctrl->ConfigError();
    const auto ids = testing::FindStandingTasks(*ctrl);
    const auto q = testing::DefaultRobotStandingQ<Model>();
    for (int tick = 0; tick < 3; ++tick) {  // a previous τ and wrench for torque_change and friction_use
      ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
      ASSERT_TRUE(ctrl->SetComReference(ids.com, ctrl->terms().p_WCom + Eigen::Vector3d(0.02, -0.01, -0.005)));
      ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
    }
    const testing::CostTermsSum sum = testing::SumCostTerms(*ctrl);
    EXPECT_EQ(sum.columns_wrong, 0);
    EXPECT_NEAR(sum.terms_less_constant, sum.objective, 1e-9 * std::max(1.0, std::abs(sum.objective)));
    EXPECT_LT(sum.gradient_gap, 1e-9 * sum.gradient_scale);
    const std::set<int>& kinds = sum.kinds;
    EXPECT_TRUE(kinds.count(Controller::CostTerm::kTask));
    EXPECT_TRUE(kinds.count(Controller::CostTerm::kContactNoAcceleration));
    EXPECT_EQ(kinds.count(Controller::CostTerm::kMergedTorque), c.formulation == Formulation::kReduced ? 1u : 0u);
  }
}

// Nothing to walk before the first tick that built a QP.
TEST(wbc_cost_terms, NoTermsBeforeTheFirstTick) {
  auto ctrl = std::make_unique<Controller>(testing::DefaultRobotStandingConfig<Model>(ContactModel::kSurface, Formulation::kFull));
  int visited = 0;
  ctrl->ForEachCostTerm([&](const Controller::CostTerm&, const auto&, const auto&) { ++visited; });
  EXPECT_FALSE(ctrl->CostBuilt());
  EXPECT_EQ(visited, 0);
  ctrl->Solve();  // no state yet: no QP either
  EXPECT_FALSE(ctrl->CostBuilt());
}

// The contact layout the report names rows and columns by: each sole's rows
// of C (read back here from their coefficients), its first column in X, its
// rows of A_eq (hard contacts only), in both formulations.
TEST(wbc_cost_terms, TheContactLayoutIsWhereTheWriterPutTheRows) {
  constexpr int kNv = Model::kNv, kNj = Model::kNumJoints;
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    SCOPED_TRACE(f == Formulation::kFull ? "full" : "reduced");
    ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(ContactModel::kSurface, f);
    cfg.contacts[1].hard_no_acceleration = false;
    auto ctrl = std::make_unique<Controller>(cfg);
    ctrl->SetState(testing::DefaultRobotStandingQ<Model>(), model::TangentVector<Model, double>::Zero());
    ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
    const int rho = f == Formulation::kFull ? kNv + kNj : kNv;  // X = [q̈, τ, ρ] or [q̈, ρ]
    EXPECT_EQ(ctrl->ContactFirstColumn(0), rho);
    EXPECT_EQ(ctrl->ContactFirstColumn(1), rho + 6);
    // After the equations of motion (kFull) or the centroidal rows (kReduced).
    EXPECT_EQ(ctrl->ContactFirstEqualityRow(0), f == Formulation::kFull ? kNv : 6);
    EXPECT_EQ(ctrl->ContactFirstEqualityRow(1), -1);  // soft: no rows
    const int r0 = ctrl->ContactFirstInequalityRow(0), r1 = ctrl->ContactFirstInequalityRow(1);
    ASSERT_GE(r0, 0);
    EXPECT_EQ(r1, r0 + ContactNumRows(cfg.contacts[0]));
    // The right sole's rows, as kSurfaceContactRowNames names them, on its columns.
    const auto& C = ctrl->problem().C;
    const int col = ctrl->ContactFirstColumn(1);
    const double mu = cfg.contacts[1].friction;
    const SoleRectangle box = CopRectangleOf(cfg.contacts[1]);
    EXPECT_EQ(std::string(kSurfaceContactRowNames[0]), "fx <= mu fz");
    EXPECT_EQ(C(r1 + 0, col + 0), 1.0);
    EXPECT_DOUBLE_EQ(C(r1 + 0, col + 2), -mu);
    EXPECT_EQ(std::string(kSurfaceContactRowNames[3]), "fy >= -mu fz");
    EXPECT_EQ(C(r1 + 3, col + 1), 1.0);
    EXPECT_DOUBLE_EQ(C(r1 + 3, col + 2), mu);
    EXPECT_EQ(std::string(kSurfaceContactRowNames[4]), "cop x <= x_max");  // -my - x_max fz <= 0
    EXPECT_EQ(C(r1 + 4, col + 4), -1.0);
    EXPECT_DOUBLE_EQ(C(r1 + 4, col + 2), -box.x_max);
    EXPECT_EQ(ctrl->problem().c_upper(r1 + 4), 0.0);
    EXPECT_EQ(std::string(kSurfaceContactRowNames[7]), "cop y >= y_min");  // mx - y_min fz >= 0
    EXPECT_EQ(C(r1 + 7, col + 3), 1.0);
    EXPECT_DOUBLE_EQ(C(r1 + 7, col + 2), -box.y_min);
    EXPECT_EQ(ctrl->problem().c_lower(r1 + 7), 0.0);
    EXPECT_EQ(ctrl->ContactFirstColumn(5), -1);
    EXPECT_EQ(ctrl->ContactFirstInequalityRow(-1), -1);
  }
}

// Min Σ_c |f_t,c|² / fz_c with Σ_c f_t,c fixed gives f_t,c ∝ fz_c: every
// sole uses the same friction ratio. The plain force regularisation gives
// the soles equal tangential forces instead, whatever each carries: at a
// 90 / 10 split the light sole then uses about nine times the loaded one's
// ratio (measured 9.0 without, 1.00 with).
TEST(wbc_cost_terms, FrictionUseSharesTheTangentialForceByLoad) {
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    double ratio_light_over_loaded[2] = {0.0, 0.0};
    for (int with = 0; with < 2; ++with) {
      ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(ContactModel::kSurface, f);
      for (int i = 0; i < cfg.num_tasks; ++i) {
        TaskConfig& t = cfg.tasks[static_cast<std::size_t>(i)];
        if (t.type == TaskType::kRegularizeForce) t.weight = 1e-6;
      }
      if (with == 1) AddTask(cfg, testing::MakeTask("friction_use", TaskType::kFrictionUse, 0.1));
      auto ctrl = std::make_unique<Controller>(cfg);
      ASSERT_TRUE(ctrl->ConfigOk()) << ctrl->ConfigError();
      const auto ids = testing::FindStandingTasks(*ctrl);
      ASSERT_TRUE(ctrl->SetTaskWeight(ids.split, 1.0));
      const auto q = testing::DefaultRobotStandingQ<Model>();
      // The CoM pulled 5 mm forward: a net forward force, shared by the soles
      // (at 3 cm the CoPs reach their corners, and the yaw-moment cone then
      // sets the split).
      for (int tick = 0; tick < 5; ++tick) {
        ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
        ASSERT_TRUE(ctrl->SetWeightDistribution(ids.split, 0.9));
        ASSERT_TRUE(ctrl->SetComReference(ids.com, ctrl->terms().p_WCom + Eigen::Vector3d(0.005, 0.0, 0.0)));
        ASSERT_EQ(ctrl->Solve().status, SolveStatus::kOk);
      }
      const auto& w = ctrl->outputs().wrench_local;
      ASSERT_GT(w[0](2), 5.0 * w[1](2));  // the left sole carries the weight
      const double use_loaded = std::hypot(w[0](0), w[0](1)) / w[0](2);
      const double use_light = std::hypot(w[1](0), w[1](1)) / w[1](2);
      ASSERT_GT(use_loaded, 0.01);  // a tangential force worth sharing
      ratio_light_over_loaded[with] = use_light / use_loaded;
    }
    EXPECT_GT(ratio_light_over_loaded[0], 5.0);
    EXPECT_NEAR(ratio_light_over_loaded[1], 1.0, 0.05);
  }
}

}  // namespace
}  // namespace wbc::whole_body
