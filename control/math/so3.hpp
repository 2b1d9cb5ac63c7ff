#pragma once
// The rotation group SO(3): exponential and logarithm maps.
//
// Orientation tasks (Feng et al. III-A.1, Hopkins et al. (21)) need the
// rotation error between a desired and a measured frame as a 3-vector, and
// integrators need to turn an angular velocity times dt back into a rotation.
// Both must stay exact near the identity (every converged tick) and near a
// half turn (a gross initial error), where the textbook formulas divide by
// zero. Templated on the scalar: double on the central controller, float on
// the joint boards.

#include <Eigen/Core>
#include <cmath>

namespace wbc::math {

template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

/// [w]x: the matrix with [w]x v = w x v.
template <typename Scalar>
Matrix3<Scalar> Skew(const Vector3<Scalar>& w) {
  Matrix3<Scalar> S;
  S << Scalar(0), -w.z(), w.y(),  //
      w.z(), Scalar(0), -w.x(),   //
      -w.y(), w.x(), Scalar(0);
  return S;
}

/// Below this angle the Taylor series of sin(t)/t and (1-cos t)/t^2 are used:
/// at t^2 < sqrt(eps) their first dropped terms are below eps.
template <typename Scalar>
Scalar SmallAngleThreshold() {
  using std::sqrt;
  return sqrt(sqrt(Eigen::NumTraits<Scalar>::epsilon()));
}

/// Rodrigues' formula: the rotation by |w| about w/|w|.
template <typename Scalar>
Matrix3<Scalar> Exp(const Vector3<Scalar>& w) {
  using std::cos;
  using std::sin;
  const Scalar t2 = w.squaredNorm();
  const Scalar t = std::sqrt(t2);
  Scalar a;  // sin(t)/t
  Scalar b;  // (1 - cos t)/t^2
  if (t < SmallAngleThreshold<Scalar>()) {
    a = Scalar(1) - t2 / Scalar(6);
    b = Scalar(0.5) - t2 / Scalar(24);
  } else {
    a = sin(t) / t;
    b = (Scalar(1) - cos(t)) / t2;
  }
  const Matrix3<Scalar> S = Skew(w);
  return Matrix3<Scalar>::Identity() + a * S + b * S * S;
}

/// The rotation vector w (|w| <= pi) with Exp(w) = R, for a rotation matrix R.
template <typename Scalar>
Vector3<Scalar> Log(const Matrix3<Scalar>& R) {
  using std::acos;
  using std::atan2;
  using std::sqrt;
  // 2 sin(t) * axis, from the skew-symmetric part.
  const Vector3<Scalar> v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const Scalar sin_t2 = v.norm();  // 2 sin t
  const Scalar cos_t2 = R.trace() - Scalar(1);  // 2 cos t
  // atan2 keeps full precision at every angle, unlike acos near 0 or pi.
  const Scalar t = atan2(sin_t2, cos_t2);
  if (t < SmallAngleThreshold<Scalar>()) {
    // t / (2 sin t) -> 1/2 + t^2/12
    return (Scalar(0.5) + t * t / Scalar(12)) * v;
  }
  if (cos_t2 > Scalar(-1.5)) {
    // Away from a half turn the skew part determines the axis well.
    return (t / sin_t2) * v;
  }
  // Near a half turn the skew part vanishes; the axis comes from the
  // symmetric part, R + R^T - (tr R - 1) I = 2 (1 - cos t) a a^T, using its
  // largest diagonal entry for accuracy, and the sign from v.
  const Matrix3<Scalar> B =
      (R + R.transpose() - cos_t2 * Matrix3<Scalar>::Identity()) / (Scalar(2) - cos_t2);
  Eigen::Index k = 0;
  B.diagonal().maxCoeff(&k);
  Vector3<Scalar> axis = B.col(k) / sqrt(B(k, k));
  if (axis.dot(v) < Scalar(0)) {
    axis = -axis;
  }
  return t * axis;
}

/// Orientation error of R_WB against R_WD, as a rotation vector in the world
/// frame: Exp(e) R_WB = R_WD. Its direction is the axis a PD law drives along.
template <typename Scalar>
Vector3<Scalar> OrientationError(const Matrix3<Scalar>& R_WD, const Matrix3<Scalar>& R_WB) {
  return Log<Scalar>(R_WD * R_WB.transpose());
}

}  // namespace wbc::math
