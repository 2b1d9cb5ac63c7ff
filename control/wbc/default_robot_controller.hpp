#pragma once
// The whole-body controller of the project's default robot, compiled once in
// default_robot_controller.cpp (target wbc::control_wbc_default_robot).
// Include this header instead of whole_body_controller.hpp wherever the
// default robot's controller is used: the `extern template` below keeps
// every other translation unit from compiling the controller's stages again
// (about a minute of compiler time each, more under the sanitizers).
#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/wbc/whole_body_controller.hpp"

namespace wbc::whole_body {

using DefaultRobotController = WholeBodyController<robots::default_robot::Model, 2>;

extern template class WholeBodyController<robots::default_robot::Model, 2>;

}  // namespace wbc::whole_body
