#pragma once
// Textbook 6-D spatial algebra for the generic (oracle) implementation, with
// plain 6x6 matrices, deliberately unlike the generated code's 3-D
// arithmetic, so that agreement between the two means something.
// Spatial vectors are [linear; angular] (Pinocchio's order).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "codegen/model/urdf.hpp"

namespace wbc::codegen::generic {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

inline Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

/// Motion transform taking coordinates in A to coordinates in B, from the
/// pose X_BA of A in B.
inline Matrix6d MotionTransform(const Pose& X_BA) {
  Matrix6d X = Matrix6d::Zero();
  X.topLeftCorner<3, 3>() = X_BA.R;
  X.topRightCorner<3, 3>() = Hat(X_BA.p) * X_BA.R;
  X.bottomRightCorner<3, 3>() = X_BA.R;
  return X;
}

/// Force transform taking coordinates in A to coordinates in B.
inline Matrix6d ForceTransform(const Pose& X_BA) {
  return MotionTransform(X_BA.Inverse()).transpose();
}

/// v x (motion cross product) as a matrix.
inline Matrix6d CrossMotion(const Vector6d& V) {
  Matrix6d X = Matrix6d::Zero();
  X.topLeftCorner<3, 3>() = Hat(V.tail<3>());
  X.topRightCorner<3, 3>() = Hat(V.head<3>());
  X.bottomRightCorner<3, 3>() = Hat(V.tail<3>());
  return X;
}

/// v x* (force cross product) = -(v x)^T.
inline Matrix6d CrossForce(const Vector6d& V) { return -CrossMotion(V).transpose(); }

/// Spatial inertia about the frame origin of a body of mass m, CoM c and
/// rotational inertia I_c about the CoM (all in that frame).
inline Matrix6d SpatialInertia(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c) {
  Matrix6d I = Matrix6d::Zero();
  const Eigen::Matrix3d C = Hat(c);
  I.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  I.topRightCorner<3, 3>() = -m * C;
  I.bottomLeftCorner<3, 3>() = m * C;
  I.bottomRightCorner<3, 3>() = I_c - m * C * C;
  return I;
}

}  // namespace wbc::codegen::generic
