#pragma once
// Host-side loading of the whole-body pipeline's configuration for the
// default robot from its controller file (boards/default_robot/controller.yaml):
// the `controller:` section (control/wbc/controller_config_yaml.hpp) and the
// `joint_output:` section (control/output/joint_output_yaml.hpp) and the optional
// `actuator_feedforward:` section (WholeBodyRobotSetup::tau_per_qdd) and the optional
// `stand:` section (behaviour::StandConfig's desired-CoM offset integrator, Feng V-A.3).
#include <string>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"

namespace wbc::central {

/// Fills setup.controller and setup.joint_output; false with "file: key: problem".
bool LoadWholeBodySetup(const std::string& controller_yaml,
                        WholeBodyRobotSetup<robots::default_robot::Model>& setup, std::string& error);

}  // namespace wbc::central
