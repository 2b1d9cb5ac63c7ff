#pragma once
// Recursive Newton-Euler inverse dynamics: tau = M(q) a + h(q, v), with
// gravity g = 9.81 m/s^2 along -z of the world. For a floating base the first
// six entries are the base wrench [force; torque] in the base frame.

#include "codegen/generic/kinematics.hpp"

namespace wbc::codegen::generic {

Eigen::VectorXd InverseDynamics(const RobotModel& model, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v, const Eigen::VectorXd& a);
/// h(q, v) = RNEA(q, v, 0): Coriolis, centrifugal and gravity.
Eigen::VectorXd NonlinearEffects(const RobotModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v);
/// g(q) = RNEA(q, 0, 0).
Eigen::VectorXd GravityTorques(const RobotModel& model, const Eigen::VectorXd& q);
/// RNEA on the expanded tree (every body its own coordinate), for oracles
/// that do not know mimic joints.
Eigen::VectorXd InverseDynamicsExpanded(const RobotModel& model, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const Eigen::VectorXd& a);

}  // namespace wbc::codegen::generic
