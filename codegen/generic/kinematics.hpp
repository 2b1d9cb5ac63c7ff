#pragma once
// Forward kinematics of the expanded tree: every body's pose in the world,
// its spatial velocity and acceleration in its own frame. Generic (runtime-
// sized, host only): the oracle of the generated code.

#include <vector>

#include "codegen/generic/coordinates.hpp"
#include "codegen/generic/spatial.hpp"

namespace wbc::codegen::generic {

struct TreeState {
  std::vector<Pose> X_WB;      // body poses in the world
  std::vector<Pose> X_PB;      // body in its parent body
  std::vector<Vector6d> S;     // joint motion subspace, body frame
  std::vector<Vector6d> V_B;   // spatial velocity [v; w], body frame
  std::vector<Vector6d> A_B;   // spatial acceleration, body frame
  std::vector<double> qdot, qddot;  // expanded joint rates, by body
};

/// v, a empty: zero. with_gravity: the base accelerates at -g (the RNEA trick).
TreeState ForwardKinematics(const RobotModel& model, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v = {}, const Eigen::VectorXd& a = {},
                            bool with_gravity = false);

Pose FramePose(const RobotModel& model, const TreeState& state, int frame);

/// Standard gravity along -z of the world.
inline constexpr double kGravity = 9.81;

}  // namespace wbc::codegen::generic
