// The robot configuration: the default robot's file loads against its URDF;
// foreign sections (can, rates) are skipped; unknown keys, bad values and
// names the URDF lacks fail with file and line.
#include <gtest/gtest.h>

#include "codegen/model/error.hpp"
#include "codegen/model/robot_model.hpp"

namespace wbc::codegen {
namespace {

const std::string kDir = std::string(WBC_SOURCE_DIR) + "/boards/default_robot/";

RobotModel LoadDefault(const std::string& yaml) {
  const RobotConfig c = ParseRobotConfigString(yaml, "robot.yaml");
  return BuildRobotModel(ParseUrdfFile(kDir + "default_robot.urdf"), &c);
}

void ExpectConfigError(const std::string& yaml, int line, const std::string& message) {
  try {
    LoadDefault(yaml);
    FAIL() << "no error; expected " << message;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), "robot.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(RobotConfig, DefaultRobotLoads) {
  const RobotConfig c = ParseRobotConfigFile(kDir + "robot.yaml");
  const RobotModel m = BuildRobotModel(ParseUrdfFile(kDir + "default_robot.urdf"), &c);
  EXPECT_EQ(m.num_joints(), 30);
  EXPECT_TRUE(m.floating_base);
  const int sole = m.FindFrame("l_sole");
  ASSERT_GE(sole, 0);
  EXPECT_EQ(m.frames[static_cast<size_t>(sole)].contact_points.size(), 4u);
  EXPECT_EQ(m.frames[static_cast<size_t>(sole)].role, "sole");
  EXPECT_EQ(m.NamedFrames().size(), c.frames.size());
  EXPECT_GT(m.actuators[0].spring_stiffness, 0.0);  // l_hip_yaw is series-elastic
}

TEST(RobotConfig, ForeignSectionsAreSkipped) {
  const RobotModel m = LoadDefault(
      "robot: x\ncan:\n  buses: [{name: can0, bitrate: 1000000}]\n  joints: {l_hip_yaw: 17}\n"
      "rates:\n  control_hz: 1000\n");
  EXPECT_EQ(m.num_joints(), 30);
}

TEST(RobotConfig, HashedTextIgnoresForeignSections) {
  const std::string base = "robot: x\nactuators:\n  l_hip_yaw: {gear_ratio: 100}\n";
  EXPECT_EQ(GeneratorRelevantText(base), GeneratorRelevantText(base + "can:\n  buses: [can0]\nrates: {a: 1}\n"));
  EXPECT_NE(GeneratorRelevantText(base), GeneratorRelevantText("robot: x\nactuators:\n  l_hip_yaw: {gear_ratio: 101}\n"));
}

TEST(RobotConfig, UnknownKeysAreRejected) {
  ExpectConfigError("robot: x\nframez: []\n", 2, "unknown top-level key");
  ExpectConfigError("actuators:\n  l_hip_yaw: {gear_ratio: 100, stiffnes: 3}\n", 2, "unknown key 'stiffnes'");
  ExpectConfigError("frames:\n  - name: a\n    link: torso\n    colour: red\n", 4, "unknown key 'colour'");
}

TEST(RobotConfig, BadValuesAreRejected) {
  ExpectConfigError("actuators:\n  l_hip_yaw: {gear_ratio: -1}\n", 2, "gear_ratio must be > 0");
  ExpectConfigError("actuators:\n  l_hip_yaw: {rotor_inertia: abc}\n", 2, "expected a number");
  ExpectConfigError("frames:\n  - name: s\n    link: l_sole\n    role: sole\n", 2, "at least 3 contact_points");
  ExpectConfigError("base: {floating: maybe}\n", 1, "expected true or false");
  ExpectConfigError("robot: [unclosed\n", 2, "malformed YAML");
}

TEST(RobotConfig, NamesTheUrdfLacksAreRejected) {
  ExpectConfigError("actuators:\n  l_hip_yew: {gear_ratio: 100}\n", 2, "'l_hip_yew' is not an independent moving joint");
  ExpectConfigError("frames:\n  - name: x\n    link: nose\n", 2, "link 'nose' is not in");
  ExpectConfigError("joint_groups:\n  legs: [l_knee_pitch, knee]\n", 2, "'knee'");
  ExpectConfigError("base: {link: torso}\n", 1, "not the URDF's root link");
}

TEST(RobotConfig, TorqueLimitOverridesTheUrdf) {
  const RobotModel m = LoadDefault("actuators:\n  l_hip_yaw: {torque_limit: 33}\n");
  EXPECT_DOUBLE_EQ(m.actuators[0].torque_limit, 33.0);
  const RobotModel plain = LoadDefault("robot: x\n");
  EXPECT_GT(plain.actuators[0].torque_limit, 0.0);
  EXPECT_NE(plain.actuators[0].torque_limit, 33.0);
}

}  // namespace
}  // namespace wbc::codegen
