#pragma once
// The IK of the default robot, compiled once (default_robot_ik.cpp): users
// and tests include this header instead of instantiating the QP themselves.
#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/ik/velocity_ik.hpp"

namespace wbc::ik {
extern template class VelocityIk<wbc::robots::default_robot::Model>;
using DefaultRobotIk = VelocityIk<wbc::robots::default_robot::Model>;
}  // namespace wbc::ik
