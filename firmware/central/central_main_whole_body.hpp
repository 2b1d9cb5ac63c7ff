#pragma once
// wbc-central's whole-body mode (host builds with the YAML readers): the same
// WholeBodyRobotController the simulator runs, built for the default robot
// from the robot configuration (CAN layout, standing posture) and
// controller.yaml, before the loop starts (it allocates here, never in
// Compute).
#include <memory>
#include <string>

#include "firmware/central/robot_controller.hpp"
#include "firmware/protocol/can_config.hpp"

namespace wbc::central {

/// Null with `error` ("file: key: problem", or the joint the buses lack)
/// when the controller cannot be built. The standing posture is robot.yaml's
/// `sim.standing_posture` (joints not named stand at 0).
std::unique_ptr<RobotController> MakeWholeBodyController(const protocol::CanConfig& can, const std::string& robot_yaml,
                                                         const std::string& controller_yaml, std::string& error);

}  // namespace wbc::central
