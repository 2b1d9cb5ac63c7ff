// teleop_controller.yaml: the default robot's file loads (joint map, task
// sets, ZMP and step parameters as written); bad files are refused with the
// line and the key.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/teleop/teleop_config_yaml.hpp"

namespace wbc::teleop {
namespace {

RobotJointTable DefaultRobotJoints() {
  RobotJointTable t;
  for (const auto& j : robots::default_robot::Model::kJoints) {
    t.names.emplace_back(j.name);
    t.lower_rad.push_back(j.lower);
    t.upper_rad.push_back(j.upper);
    t.velocity_limit_rps.push_back(j.velocity_limit);
  }
  return t;
}

TEST(TeleopConfig, DefaultRobotFileLoads) {
  TeleopSessionConfig c;
  std::string error;
  ASSERT_TRUE(LoadTeleopConfig(std::string(WBC_SOURCE_DIR) + "/boards/default_robot/teleop_controller.yaml",
                               DefaultRobotJoints(), c, error))
      << error;
  EXPECT_EQ(c.retarget.num_robot_joints, 30);
  EXPECT_EQ(c.retarget.num_map, 18);
  EXPECT_EQ(c.retarget.map[0].robot_joint, 13);  // waist_pitch
  EXPECT_EQ(c.retarget.map[0].num_human_joints, 4);
  EXPECT_EQ(c.retarget.map[0].group, UpperBodyGroup::kTorso);
  EXPECT_TRUE(c.zmp_correction);
  EXPECT_DOUBLE_EQ(c.zmp.margin_m, 0.02);
  EXPECT_DOUBLE_EQ(c.zmp.com_margin_m, 0.05);
  EXPECT_DOUBLE_EQ(c.steps.robot_max_step_m, 0.25);
  EXPECT_DOUBLE_EQ(c.channel.stale_timeout_s, 0.25);
  const TaskSet& ds = c.task_sets.For(TeleopState::kDoubleSupport);
  ASSERT_EQ(ds.count, 3);
  EXPECT_STREQ(ds.settings[2].task.data(), "posture");
  EXPECT_DOUBLE_EQ(ds.settings[2].weight, 2.0);
  // One walking set for the three walking states.
  EXPECT_DOUBLE_EQ(c.task_sets.For(TeleopState::kFootTouchdown).settings[2].weight, 0.1);
}

TEST(TeleopConfig, BadFilesNameTheLineAndKey) {
  const RobotJointTable joints = DefaultRobotJoints();
  TeleopSessionConfig c;
  std::string error;
  const std::string head = "teleop:\n  retarget:\n    joints:\n";
  EXPECT_FALSE(ParseTeleopConfig(head + "      - {robot: nope, human: [jLeftElbow], axis: pitch, group: left_arm}\n",
                                 joints, c, error));
  EXPECT_NE(error.find("line 4: teleop.retarget.joints[0].robot: no robot joint 'nope'"), std::string::npos) << error;
  EXPECT_FALSE(ParseTeleopConfig(
      head + "      - {robot: l_elbow_pitch, human: [jLeftElbo], axis: pitch, group: left_arm}\n", joints, c, error));
  EXPECT_NE(error.find("no human joint 'jLeftElbo'"), std::string::npos) << error;
  EXPECT_FALSE(ParseTeleopConfig(
      head + "      - {robot: l_elbow_pitch, human: [jLeftElbow], axis: twist, group: left_arm}\n", joints, c, error));
  EXPECT_NE(error.find("axis: must be pitch, roll or yaw"), std::string::npos) << error;
  EXPECT_FALSE(ParseTeleopConfig(
      head + "      - {robot: l_elbow_pitch, human: [jLeftElbow], axis: pitch, group: left_arm}\n  zmp: {margin: 1}\n",
      joints, c, error));
  EXPECT_NE(error.find("line 5: teleop.zmp.margin: unknown key"), std::string::npos) << error;
  EXPECT_FALSE(ParseTeleopConfig("teleop:\n  channel: {max_rate_hz: 0}\n  retarget: {joints: []}\n", joints, c, error));
  EXPECT_NE(error.find("teleop.channel"), std::string::npos) << error;
  EXPECT_FALSE(ParseTeleopConfig("nothing: 1\n", joints, c, error));
  EXPECT_NE(error.find("no top-level `teleop:` map"), std::string::npos) << error;
  EXPECT_FALSE(ParseTeleopConfig("teleop: [\n", joints, c, error));
  EXPECT_NE(error.find("line "), std::string::npos) << error;
  EXPECT_FALSE(LoadTeleopConfig("/nonexistent/teleop.yaml", joints, c, error));
  EXPECT_NE(error.find("/nonexistent/teleop.yaml: cannot open"), std::string::npos) << error;
  // A good minimal file.
  EXPECT_TRUE(ParseTeleopConfig(
      head + "      - {robot: l_elbow_pitch, human: [jLeftElbow], axis: pitch, group: left_arm, gain: 0.8}\n", joints, c,
      error))
      << error;
  EXPECT_DOUBLE_EQ(c.retarget.map[0].gain, 0.8);
}

}  // namespace
}  // namespace wbc::teleop
