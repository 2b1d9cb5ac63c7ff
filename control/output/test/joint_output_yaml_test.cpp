// The host-only YAML loader of the per-joint output table.
#include <gtest/gtest.h>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/output/joint_output_yaml.hpp"

namespace wbc::output {
namespace {

using Model = wbc::robots::default_robot::Model;

TEST(output_yaml, LoadsDefaultsAndPerJointOverridesFromAFile) {
  JointOutputTable<Model::kNumJoints> table{};
  std::string error;
  ASSERT_TRUE(LoadJointOutputTable<Model>(WBC_OUTPUT_TEST_YAML, table, error)) << error;
  const JointOutputConfig& hip = table[0];  // l_hip_yaw: the defaults
  EXPECT_EQ(hip.mode, hal::JointMode::kImpedance);
  EXPECT_EQ(hip.stiffness_Nm_per_rad, 60.0);
  EXPECT_EQ(hip.damping_Nms_per_rad, 2.0);
  EXPECT_EQ(hip.leak_rate_per_s, 0.0);
  const JointOutputConfig& knee = table[3];  // l_knee_pitch: overridden
  EXPECT_EQ(knee.mode, hal::JointMode::kTorque);
  EXPECT_EQ(knee.stiffness_Nm_per_rad, 60.0);  // kept from the defaults
  EXPECT_EQ(knee.damping_Nms_per_rad, 4.0);
  EXPECT_EQ(knee.leak_rate_per_s, 75.0);
  EXPECT_EQ(knee.velocity_setpoint_scale, 0.625);
  // The limits come from the generated model.
  EXPECT_EQ(knee.position_lower, Model::kJoints[3].lower);
  EXPECT_EQ(knee.torque_limit, Model::kJoints[3].torque_limit);
}

TEST(output_yaml, TheDefaultRobotTableLoadsAndIsValid) {
  JointOutputTable<Model::kNumJoints> table{};
  std::string error;
  ASSERT_TRUE(LoadJointOutputTable<Model>(WBC_OUTPUT_DEFAULT_ROBOT_YAML, table, error)) << error;
  for (const JointOutputConfig& c : table) EXPECT_TRUE(IsValid(c));
  EXPECT_EQ(table[3].leak_rate_per_s, 75.0);   // l_knee_pitch: a leg joint leaks (Hopkins V-C)
  EXPECT_EQ(table[16].leak_rate_per_s, 0.0);   // l_shoulder_pitch: an arm joint does not
  EXPECT_EQ(table[16].stiffness_Nm_per_rad, 80.0);
}

TEST(output_yaml, ErrorsNameTheJointAndKeyAndLeaveTheTable) {
  const char* names[] = {"a", "b"};
  JointOutputConfig tab[2];
  tab[0].stiffness_Nm_per_rad = 7.0;
  std::string error;
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {joints: {c: {stiffness: 1}}}", "joint_output", names, tab, error));
  EXPECT_NE(error.find("joints.c"), std::string::npos) << error;
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {joints: {b: {stifness: 1}}}", "joint_output", names, tab, error));
  EXPECT_NE(error.find("joints.b.stifness"), std::string::npos) << error;
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {joints: {a: {mode: fast}}}", "joint_output", names, tab, error));
  EXPECT_NE(error.find("mode"), std::string::npos) << error;
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {defaults: {damping: -1}}", "joint_output", names, tab, error));
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {joints: {a: {velocity_scale: 2}}}", "joint_output", names, tab, error));
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {joints: {a: {damping: .nan}}}", "joint_output", names, tab, error));
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {joints: {a: {damping: abc}}}", "joint_output", names, tab, error));
  EXPECT_FALSE(ParseJointOutputYaml("other: 1", "joint_output", names, tab, error));
  EXPECT_NE(error.find("joint_output"), std::string::npos) << error;
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: [1, 2", "joint_output", names, tab, error));
  EXPECT_FALSE(ParseJointOutputYaml("joint_output: {gains: {}}", "joint_output", names, tab, error));
  EXPECT_EQ(tab[0].stiffness_Nm_per_rad, 7.0);  // untouched by every failure
  EXPECT_FALSE(LoadJointOutputYaml("/nonexistent/x.yaml", "joint_output", names, tab, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace wbc::output
