// The YAML front end: the default robot's controller.yaml loads and drives a
// standing tick; malformed input fails with the file, the key and the problem.
#include <gtest/gtest.h>

#include <memory>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/controller_config_yaml.hpp"
#include "control/wbc/default_robot_controller.hpp"
#include "control/wbc/test/standing_setup.hpp"

namespace wbc::whole_body {
namespace {

using Model = wbc::robots::default_robot::Model;

TEST(wbc_config_yaml, DefaultRobotControllerYamlLoadsAndStands) {
  ControllerConfig cfg;
  std::string error;
  const std::string path = std::string(WBC_SOURCE_DIR) + "/boards/default_robot/controller.yaml";
  ASSERT_TRUE(LoadControllerConfig(path, ModelNamesOf<Model>(), cfg, error)) << error;
  EXPECT_EQ(cfg.num_contacts, 2);
  EXPECT_EQ(cfg.contacts[0].frame, Model::kFrame_l_sole);
  EXPECT_EQ(cfg.contacts[1].num_corners, 4);
  EXPECT_DOUBLE_EQ(cfg.contacts[1].corners[1][1], -0.06);  // from robot.yaml through the model
  EXPECT_EQ(cfg.formulation, Formulation::kFull);
  EXPECT_GE(cfg.num_tasks, 10);
  EXPECT_FALSE(cfg.relax_joint_limits);  // off by default (docs/whole-body-controller.md)
  auto ctrl = std::make_unique<WholeBodyController<Model, 2>>(cfg);
  ASSERT_TRUE(ctrl->ConfigOk()) << ctrl->ConfigError();
  const int posture = ctrl->FindTask("posture");
  ASSERT_GE(posture, 0);
  EXPECT_DOUBLE_EQ(ctrl->config().tasks[static_cast<std::size_t>(posture)].joint_weight[14], 0.5);  // neck_yaw
  const auto q = testing::StandingConfiguration<Model>(Model::kFrame_l_sole, Model::kFrame_r_sole,
                                                       {{{2, -0.2}, {3, 0.4}, {4, -0.2}, {8, -0.2}, {9, 0.4}, {10, -0.2}}});
  ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
  const auto& o = ctrl->Solve();
  EXPECT_EQ(o.status, SolveStatus::kOk);
  EXPECT_NEAR(o.wrench_local[0](2) + o.wrench_local[1](2), Model::kTotalMass * model::kStandardGravity, 1e-2);
}

TEST(wbc_config_yaml, JointLimitRelaxationKeys) {
  ControllerConfig cfg;
  std::string error;
  ASSERT_TRUE(ParseControllerConfig("controller:\n  relax_joint_limits: true\n  joint_limit_soft_weight: 3.5\n",
                                    "ok.yaml", ModelNamesOf<Model>(), cfg, error))
      << error;
  EXPECT_TRUE(cfg.relax_joint_limits);
  EXPECT_DOUBLE_EQ(cfg.joint_limit_soft_weight, 3.5);
}

TEST(wbc_config_yaml, CopMarginKey) {
  ControllerConfig cfg;
  std::string error;
  ASSERT_TRUE(ParseControllerConfig("controller:\n  contacts:\n    - {name: l, frame: l_sole, cop_margin: 0.015}\n",
                                    "ok.yaml", ModelNamesOf<Model>(), cfg, error))
      << error;
  EXPECT_DOUBLE_EQ(cfg.contacts[0].cop_margin, 0.015);
  const SoleRectangle full = SoleRectangleOf(cfg.contacts[0]), box = CopRectangleOf(cfg.contacts[0]);
  EXPECT_NEAR(box.x_min, full.x_min + 0.015, 1e-12);
  EXPECT_NEAR(box.x_max, full.x_max - 0.015, 1e-12);
  EXPECT_NEAR(box.y_min, full.y_min + 0.015, 1e-12);
  EXPECT_NEAR(box.y_max, full.y_max - 0.015, 1e-12);
}

TEST(wbc_config_yaml, FrictionUseTaskType) {
  ControllerConfig cfg;
  std::string error;
  ASSERT_TRUE(ParseControllerConfig("controller:\n  tasks:\n    - {name: fu, type: friction_use, weight: 0.1}\n",
                                    "ok.yaml", ModelNamesOf<Model>(), cfg, error))
      << error;
  ASSERT_EQ(cfg.num_tasks, 1);
  EXPECT_EQ(cfg.tasks[0].type, TaskType::kFrictionUse);
  EXPECT_DOUBLE_EQ(cfg.tasks[0].weight, 0.1);
}

std::string Parse(const std::string& text) {
  ControllerConfig cfg;
  std::string error;
  EXPECT_FALSE(ParseControllerConfig(text, "bad.yaml", ModelNamesOf<Model>(), cfg, error));
  return error;
}

TEST(wbc_config_yaml, ErrorsNameFileKeyAndProblem) {
  EXPECT_EQ(Parse("other: 1\n"), "bad.yaml: controller: missing top-level section");
  EXPECT_EQ(Parse("controller:\n  formulation: fast\n"),
            "bad.yaml: controller.formulation: unknown value 'fast' (one of: full, reduced)");
  EXPECT_EQ(Parse("controller:\n  tasks:\n    - {name: h, type: frame_pose, frame: r_plam}\n"),
            "bad.yaml: controller.tasks[0].frame: unknown frame 'r_plam'");
  EXPECT_EQ(Parse("controller:\n  tasks:\n    - {name: h, type: frame_pose}\n"),
            "bad.yaml: controller.tasks[0].frame: missing (a frame task)");
  EXPECT_EQ(Parse("controller:\n  contacts:\n    - {name: l, frame: l_sole, friction: -1}\n"),
            "bad.yaml: controller.contacts[0].friction: must be positive");
  EXPECT_EQ(Parse("controller:\n  contacts:\n    - {name: l, frame: l_sole, cop_margin: -0.01}\n"),
            "bad.yaml: controller.contacts[0].cop_margin: need 0 <= margin < half the corners' rectangle");
  EXPECT_EQ(Parse("controller:\n  contacts:\n    - {name: l, frame: l_sole, cop_margin: 0.5}\n"),
            "bad.yaml: controller.contacts[0].cop_margin: need 0 <= margin < half the corners' rectangle");
  EXPECT_EQ(Parse("controller:\n  contacts:\n    - {name: l, frame: torso}\n"),
            "bad.yaml: controller.contacts[0].corners: missing, and the model has no contact points on this frame");
  EXPECT_EQ(Parse("controller:\n  dt: fast\n"), "bad.yaml: controller.dt: expected a number");
  EXPECT_EQ(Parse("controller:\n  tasks:\n    - {name: p, type: posture, joint_weight: {knee: 1}}\n"),
            "bad.yaml: controller.tasks[0].joint_weight.knee: unknown joint 'knee'");
  EXPECT_EQ(Parse("controller:\n  tasks:\n    - {name: p, type: posture, levle: 1}\n"),
            "bad.yaml: controller.tasks[0].levle: unknown key");
  EXPECT_EQ(Parse("controller:\n  tasks:\n    - {name: s, type: cop, contact: l_sole}\n"),
            "bad.yaml: controller.tasks[0].contact: unknown contact 'l_sole' (contacts come before tasks)");
  EXPECT_EQ(Parse("controller:\n  tasks:\n    - {name: p, type: posture}\n    - {name: p, type: posture}\n"),
            "bad.yaml: controller.tasks[1].name: duplicate task name 'p'");
  EXPECT_EQ(Parse("controller:\n  joint_limit_soft_weight: .inf\n"),
            "bad.yaml: controller.joint_limit_soft_weight: expected a finite number");
  EXPECT_EQ(Parse("controller:\n  dt: .nan\n"), "bad.yaml: controller.dt: expected a finite number");
  EXPECT_EQ(Parse("controller:\n  joint_limit_soft_weight: 0\n"),
            "bad.yaml: controller.joint_limit_soft_weight: must be positive");
  EXPECT_EQ(Parse("controller:\n  relax_joint_limits: maybe\n").rfind("bad.yaml: controller.relax_joint_limits:", 0), 0u);
  const std::string syntax = Parse("controller: [1, 2\n");
  EXPECT_EQ(syntax.rfind("bad.yaml:", 0), 0u) << syntax;
  ControllerConfig cfg;
  std::string error;
  EXPECT_FALSE(LoadControllerConfig("/nonexistent/controller.yaml", ModelNamesOf<Model>(), cfg, error));
  EXPECT_EQ(error, "/nonexistent/controller.yaml: cannot open");
}

}  // namespace
}  // namespace wbc::whole_body
