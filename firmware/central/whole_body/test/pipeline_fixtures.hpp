#pragma once
// What the whole-body pipeline tests feed the controller behind the
// RobotController seam: the standing and walking setups in code (these tests
// also run on aarch64, where the YAML loader is not built), a robot standing
// still in its posture as cycle input, identity CAN order, and the short
// walks the walk-mode tests tick through.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"

namespace wbc::central::pipeline_test {

using Model = robots::default_robot::Model;
constexpr int kNj = Model::kNumJoints;
using Controller = WholeBodyRobotController<Model>;

inline void CopyName(char (&dst)[whole_body::kNameLength], const char* src) {
  std::snprintf(dst, whole_body::kNameLength, "%s", src);
}

/// A task appended to `c` (uniform gains on every axis).
inline whole_body::TaskConfig* AddTask(whole_body::ControllerConfig& c, const char* name, whole_body::TaskType type,
                                       double weight, double kp, double kd, bool enabled) {
  whole_body::TaskConfig& t = c.tasks[static_cast<size_t>(c.num_tasks++)];
  CopyName(t.name, name);
  t.type = type;
  t.weight = weight;
  t.kp.fill(kp);
  t.kd.fill(kd);
  t.enabled = enabled;
  return &t;
}

// The tasks of a standing robot, as controller.yaml has them, in code: this
// test also runs on aarch64, where the YAML loader is not built.
inline WholeBodyRobotSetup<Model> StandSetup() {
  WholeBodyRobotSetup<Model> setup;
  whole_body::ControllerConfig& c = setup.controller;
  const int soles[2] = {Model::kFrame_l_sole, Model::kFrame_r_sole};
  const char* names[2] = {"l_sole", "r_sole"};
  c.num_contacts = 2;
  for (int s = 0; s < 2; ++s) {
    whole_body::ContactConfig& k = c.contacts[static_cast<size_t>(s)];
    CopyName(k.name, names[s]);
    k.frame = soles[s];
    k.num_corners = 0;
    for (const auto& p : Model::kContactPoints) {
      if (p.frame != soles[s] || k.num_corners == whole_body::kMaxCorners) continue;
      k.corners[static_cast<size_t>(k.num_corners++)] = {p.p_FC[0], p.p_FC[1], p.p_FC[2]};
    }
    k.friction = 0.7;
    k.max_normal_force = 1500;
  }
  auto add = [&c](const char* name, whole_body::TaskType type, double weight, double kp, double kd) {
    return AddTask(c, name, type, weight, kp, kd, true);
  };
  add("com", whole_body::TaskType::kCenterOfMass, 100, 50, 14);
  add("posture", whole_body::TaskType::kPosture, 0.1, 20, 9);
  whole_body::TaskConfig* split = add("split", whole_body::TaskType::kWeightDistribution, 1e-3, 0, 0);
  split->contact = 0;
  split->contact_b = 1;
  add("reg_qdd", whole_body::TaskType::kRegularizeAcceleration, 1e-6, 0, 0);
  add("reg_tau", whole_body::TaskType::kRegularizeTorque, 1e-9, 0, 0);
  add("reg_force", whole_body::TaskType::kRegularizeForce, 1e-9, 0, 0);
  output::JointOutputConfig gains;
  gains.mode = hal::JointMode::kImpedance;
  gains.stiffness_Nm_per_rad = 10;
  gains.damping_Nms_per_rad = 2;
  gains.safe_damping_Nms_per_rad = 3;
  setup.joint_output = output::MakeJointOutputTable<Model>(gains);
  setup.estimator.dt = c.dt;
  setup.estimator.imu_frame = Model::kFrame_imu;
  for (int k = 0; k < kNj; ++k) {
    const std::string name = Model::kJoints[static_cast<size_t>(k)].name;
    double q = 0.0;
    if (name.find("hip_pitch") != std::string::npos || name.find("ankle_pitch") != std::string::npos) q = -0.25;
    if (name.find("knee_pitch") != std::string::npos) q = 0.5;
    setup.posture_rad[static_cast<size_t>(k)] = q;
  }
  return setup;
}

inline int JointIndex(const std::string& name) {
  for (int k = 0; k < kNj; ++k) {
    if (name == Model::kJoints[static_cast<size_t>(k)].name) return k;
  }
  return -1;
}

inline std::array<int, kNj> IdentityOrder() {
  std::array<int, kNj> order{};
  for (int k = 0; k < kNj; ++k) order[static_cast<size_t>(k)] = k;
  return order;
}

// A robot standing still on flat ground in its posture: joints, an upright
// IMU that reads gravity, feet loaded.
struct StandingInput {
  std::vector<JointSnapshot> joints = std::vector<JointSnapshot>(kNj);
  std::vector<uint8_t> health = std::vector<uint8_t>(kNj, kJointHealthy);
  RobotInput input;
  explicit StandingInput(const WholeBodyRobotSetup<Model>& setup) {
    for (int k = 0; k < kNj; ++k) {
      JointSnapshot& s = joints[static_cast<size_t>(k)];
      s.state.mode = hal::JointMode::kImpedance;
      s.state.position_rad = static_cast<float>(setup.posture_rad[static_cast<size_t>(k)]);
      s.fresh = true;
      s.ever_received = true;
    }
    input.joints = &joints;
    input.joint_health = &health;
    input.imu.valid = true;
    input.imu.specific_force_I_m_per_s2[2] = 9.81f;
    for (auto& w : input.sole_wrench) {
      w.valid = true;
      w.force_S_N[2] = 300.0f;
    }
  }
};

inline bool AllFinite(const std::vector<hal::JointCommand>& commands) {
  for (const auto& c : commands) {
    if (!std::isfinite(c.position_rad) || !std::isfinite(c.velocity_rad_per_s) ||
        !std::isfinite(c.feedforward_torque_Nm) || !std::isfinite(c.stiffness_Nm_per_rad) ||
        !std::isfinite(c.damping_Nms_per_rad)) {
      return false;
    }
  }
  return true;
}

// Two 0.1 m steps starting two ticks after the command: the short walks these tests tick through.
inline WalkCommand TwoShortSteps(double transfer_s, double swing_s) {
  WalkCommand walk;
  walk.steps = 2;
  walk.distance = 0.1;
  walk.start_after_s = 0.002;
  walk.timing.transfer_duration_s = transfer_s;
  walk.timing.swing_duration_s = swing_s;
  return walk;
}

// Two 0.1 m steps (0.2 s transfers, 0.2 s swings) asked for and five ticks run: in walk mode.
inline void StartTwoShortSteps(Controller& controller, const RobotInput& input, std::vector<hal::JointCommand>& commands) {
  ASSERT_TRUE(controller.ConfigOk()) << controller.ConfigError();
  ASSERT_TRUE(controller.Walk(TwoShortSteps(0.2, 0.2)));
  for (int i = 0; i < 5; ++i) controller.Compute(input, commands);
  ASSERT_EQ(controller.Mode(), BehaviourMode::kWalk);
}

// The stand setup with the tasks the walk mode drives: momentum rates and the swing soles.
inline WholeBodyRobotSetup<Model> WalkSetup() {
  auto setup = StandSetup();
  whole_body::ControllerConfig& c = setup.controller;
  AddTask(c, "linear_momentum", whole_body::TaskType::kLinearMomentumRate, 0.03, 0, 0, false);
  AddTask(c, "angular_momentum", whole_body::TaskType::kAngularMomentumRate, 1e-3, 0, 1, false);
  AddTask(c, "l_swing", whole_body::TaskType::kFramePose, 100, 400, 40, false)->frame = Model::kFrame_l_sole;
  AddTask(c, "r_swing", whole_body::TaskType::kFramePose, 100, 400, 40, false)->frame = Model::kFrame_r_sole;
  return setup;
}

}  // namespace wbc::central::pipeline_test
