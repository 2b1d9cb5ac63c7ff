#pragma once
// Centre of mass, its Jacobian, the centroidal momentum matrix A(q) with
// h_G = A(q) v = [linear momentum; angular momentum about the CoM] in world
// axes, and the bias A'(q, v) v = d/dt h_G at zero acceleration.

#include "codegen/generic/kinematics.hpp"

namespace wbc::codegen::generic {

Eigen::Vector3d CenterOfMass(const RobotModel& model, const Eigen::VectorXd& q);
Eigen::MatrixXd CenterOfMassJacobian(const RobotModel& model, const Eigen::VectorXd& q);
Eigen::MatrixXd CentroidalMomentumMatrix(const RobotModel& model, const Eigen::VectorXd& q);
Vector6d CentroidalMomentumBias(const RobotModel& model, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v);
/// Sum over bodies of their momenta about the CoM, world axes: the
/// definition A(q) v must meet.
Vector6d CentroidalMomentum(const RobotModel& model, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v);

}  // namespace wbc::codegen::generic
