#pragma once
// Frame Jacobians, velocities and the classical acceleration bias J'v, in
// the world-aligned frame at the frame's origin, rows [linear; angular].

#include "codegen/generic/kinematics.hpp"

namespace wbc::codegen::generic {

/// 6 x nv: [p_dot; w] of the frame origin (world-aligned) = J v.
Eigen::MatrixXd FrameJacobian(const RobotModel& model, const Eigen::VectorXd& q, int frame);
/// [p_dot; w] of the frame, world-aligned.
Vector6d FrameVelocity(const RobotModel& model, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v, int frame);
/// [p_ddot; w_dot] of the frame at zero acceleration: J'v.
Vector6d FrameAccelerationBias(const RobotModel& model, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, int frame);
/// Classical [p_ddot; w_dot] of a point fixed in a body, given the tree state.
Vector6d PointClassicalAcceleration(const TreeState& s, int body, const Eigen::Vector3d& p_BP);

}  // namespace wbc::codegen::generic
