#pragma once
// The teleoperation configuration file (boards/default_robot/
// teleop_controller.yaml; schema in docs/teleoperation.md): channel limits,
// the joint map, footstep and ZMP-correction parameters and the state
// machine's task sets, loaded on the host into a plain TeleopSessionConfig.
// Robot joints are named; the table below resolves them. Errors name the
// file, the line and the key; unknown keys are refused.
#include <string>
#include <vector>

#include "control/teleop/teleop_session.hpp"

namespace wbc::teleop {

struct RobotJointTable {
  std::vector<std::string> names;  ///< model joint order
  std::vector<double> lower_rad, upper_rad, velocity_limit_rps;
};

bool ParseTeleopConfig(const std::string& text, const RobotJointTable& joints, TeleopSessionConfig& config,
                       std::string& error);
bool LoadTeleopConfig(const std::string& path, const RobotJointTable& joints, TeleopSessionConfig& config,
                      std::string& error);

}  // namespace wbc::teleop
