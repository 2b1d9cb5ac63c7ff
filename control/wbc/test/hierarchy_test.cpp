// Strict priorities (Ivaldi's stack of tasks as a cascade of QPs) against
// weighted ones, reproducing the LQP paper's hierarchy experiment (3.1.2):
// a hand task and an elbow task that cannot both be met; the one on the
// higher level is met, and swapping the levels swaps which one.
#include <gtest/gtest.h>

#include <memory>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;
using Controller = WholeBodyController<Model, 2>;

struct Experiment {
  double hand_error = 0;   // |J q̈ + J̇v - ẍ*| of the hand task (acceleration units)
  double elbow_error = 0;
  SolveStatus status = SolveStatus::kConfigError;
  int levels = 0;
};

/// Hand pulled 0.3 m forward, elbow 0.3 m backward: along the forearm they
/// conflict (its length is fixed); at rest J̇v = 0, so ẍ* = kp e.
Experiment RunExperiment(Priorities priorities, StrictMode mode, int hand_level, int elbow_level, Formulation f) {
  ControllerConfig cfg = testing::DefaultRobotStandingConfig<Model>(ContactModel::kSurface, f);
  cfg.priorities = priorities;
  cfg.strict_mode = mode;
  TaskConfig elbow = testing::MakeTask("r_elbow", TaskType::kFramePosition, 1.0, 10.0, 0.0);
  elbow.frame = Model::kFrame_r_forearm;  // its origin is the elbow joint
  cfg.tasks[static_cast<std::size_t>(cfg.num_tasks++)] = elbow;
  // Everything else below both.
  for (int i = 0; i < cfg.num_tasks; ++i) cfg.tasks[static_cast<std::size_t>(i)].level = 2;
  auto ctrl = std::make_unique<Controller>(cfg);
  const int hand = ctrl->FindTask("r_hand");
  const int elb = ctrl->FindTask("r_elbow");
  ctrl->SetTaskEnabled(hand, true);
  ctrl->SetTaskGains(hand, {10, 10, 10, 10, 10, 10}, {0, 0, 0, 0, 0, 0});
  ctrl->SetTaskLevel(hand, hand_level);
  ctrl->SetTaskLevel(elb, elbow_level);
  const auto q = testing::StandingConfiguration<Model>(
      Model::kFrame_l_sole, Model::kFrame_r_sole,
      {{{2, -0.2}, {3, 0.4}, {4, -0.2}, {8, -0.2}, {9, 0.4}, {10, -0.2}, {23, -0.6}, {26, -1.2}}});
  const model::TangentVector<Model, double> v = model::TangentVector<Model, double>::Zero();
  static model::Data<Model, double> d;
  model::ForwardKinematics(d, q);
  Eigen::Matrix3d R;
  Eigen::Vector3d p_hand, p_elbow;
  model::FramePose(d, Model::kFrame_r_palm, R, p_hand);
  model::FramePose(d, Model::kFrame_r_forearm, R, p_elbow);
  const Eigen::Vector3d dir = (p_hand - p_elbow).normalized();
  const Eigen::Vector3d hand_target = p_hand + 0.3 * dir, elbow_target = p_elbow - 0.3 * dir;
  ctrl->SetFrameReference(hand, Eigen::Matrix3d::Identity(), hand_target);
  ctrl->SetFrameReference(elb, Eigen::Matrix3d::Identity(), elbow_target);
  ctrl->SetState(q, v);
  const auto& o = ctrl->Solve();
  Experiment e;
  e.status = o.status;
  e.levels = o.levels;
  model::JacobianMatrix<Model, double> J;
  model::FrameJacobian(d, Model::kFrame_r_palm, J);
  e.hand_error = (J.topRows<3>() * o.qdd - 10.0 * (hand_target - p_hand)).norm();
  model::FrameJacobian(d, Model::kFrame_r_forearm, J);
  e.elbow_error = (J.topRows<3>() * o.qdd - 10.0 * (elbow_target - p_elbow)).norm();
  return e;
}

TEST(wbc_hierarchy, SwappingStrictPrioritiesSwapsWhichTaskIsMet) {
  for (Formulation f : {Formulation::kFull, Formulation::kReduced}) {
    for (StrictMode mode : {StrictMode::kEquality, StrictMode::kSlackBound}) {
      const Experiment hand_first = RunExperiment(Priorities::kStrict, mode, 0, 1, f);
      const Experiment elbow_first = RunExperiment(Priorities::kStrict, mode, 1, 0, f);
      ASSERT_EQ(hand_first.status, SolveStatus::kOk);
      ASSERT_EQ(elbow_first.status, SolveStatus::kOk);
      EXPECT_EQ(hand_first.levels, 3);
      // The ẍ* are 3 m/s^2: the higher task is met, the other one is not.
      EXPECT_LT(hand_first.hand_error, 1e-4);
      EXPECT_GT(hand_first.elbow_error, 0.3);
      EXPECT_LT(elbow_first.elbow_error, 1e-4);
      EXPECT_GT(elbow_first.hand_error, 0.3);
    }
  }
}

TEST(wbc_hierarchy, WeightedPrioritiesMeetNeitherConflictingTaskExactly) {
  // Equal weights in one QP: a compromise (LQP 3.1.2, "close to but not
  // equivalent to" the hierarchy).
  const Experiment w = RunExperiment(Priorities::kWeighted, StrictMode::kEquality, 0, 0, Formulation::kFull);
  ASSERT_EQ(w.status, SolveStatus::kOk);
  EXPECT_EQ(w.levels, 1);
  EXPECT_GT(w.hand_error, 0.1);
  EXPECT_GT(w.elbow_error, 0.1);
}

}  // namespace
}  // namespace wbc::whole_body
