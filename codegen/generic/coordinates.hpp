#pragma once
// Generalised coordinates of a RobotModel (codegen/CONVENTIONS.md):
//   q = [p_WB (3), quaternion x y z w (4), joints (n)]   (floating base)
//   v = [v_B (3), w_B (3), joint rates (n)]  base twist in the base frame
// and the expanded tree, where every moving body has its own coordinate
// (mimic joints included): q_full, v_full, and G with v_full = G v.

#include <Eigen/Core>
#include <random>

#include "codegen/model/robot_model.hpp"

namespace wbc::codegen::generic {

/// The base pose in the world from q (identity for a fixed base).
Pose BasePose(const RobotModel& model, const Eigen::VectorXd& q);
/// Joint positions of the expanded tree, indexed by body (entry 0 unused).
Eigen::VectorXd BodyJointPositions(const RobotModel& model, const Eigen::VectorXd& q);
/// The expansion matrix G (nv_full x nv), nv_full = base dofs + bodies - 1.
Eigen::MatrixXd ExpansionMatrix(const RobotModel& model);
/// q advanced by v dt (the base on SE(3) with the body twist held).
Eigen::VectorXd Integrate(const RobotModel& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v, double dt);
/// A random configuration within the joint limits (+-pi for unlimited), unit
/// quaternion, and a random velocity-sized vector.
Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937& rng);
Eigen::VectorXd RandomVelocity(const RobotModel& model, std::mt19937& rng);

}  // namespace wbc::codegen::generic
