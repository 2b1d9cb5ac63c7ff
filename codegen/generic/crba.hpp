#pragma once
// Composite rigid body algorithm: the joint-space inertia matrix M(q).

#include "codegen/generic/kinematics.hpp"

namespace wbc::codegen::generic {

Eigen::MatrixXd MassMatrix(const RobotModel& model, const Eigen::VectorXd& q);
/// M of the expanded tree (nv_full x nv_full); M = G^T M_full G.
Eigen::MatrixXd MassMatrixExpanded(const RobotModel& model, const Eigen::VectorXd& q);

}  // namespace wbc::codegen::generic
