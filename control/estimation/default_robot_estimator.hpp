#pragma once
// The estimator of the default robot, compiled once (default_robot_estimator.cpp).
#include "boards/default_robot/generated/default_robot_model.hpp"
#include "control/estimation/floating_base_estimator.hpp"

namespace wbc::estimation {
extern template class FloatingBaseEstimator<wbc::robots::default_robot::Model>;
using DefaultRobotEstimator = FloatingBaseEstimator<wbc::robots::default_robot::Model>;
}  // namespace wbc::estimation
