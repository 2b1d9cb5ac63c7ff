#pragma once
// Forward kinematics of a generated model: every body's pose in its parent
// and in the world, and named-frame placements. The other algorithms call it
// themselves; call it directly before FramePose and FrameJacobian.

#include <cmath>
#include <type_traits>

#include "codegen/fixed/model_data.hpp"

namespace wbc::model {

template <class Model, typename S>
void ForwardKinematics(Data<Model, S>& d, const ConfigVector<Model, S>& q) {
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using detail::C;
  constexpr int kBaseQ = Model::kFloatingBase ? 7 : 0;
  if constexpr (Model::kFloatingBase) {
    // Unit quaternion (x, y, z, w) to rotation matrix.
    const S x = q(3), y = q(4), z = q(5), w = q(6);
    Mat3 R;
    R << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
        2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),   //
        2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
    d.R_WB[0] = R;
    d.p_WB[0] = q.template head<3>();
  } else {
    d.R_WB[0].setIdentity();
    d.p_WB[0].setZero();
  }
  for (int i = 1; i < Model::kNumBodies; ++i) {
    const BodyData& b = Model::kBodies[i];
    const S qi = C<S>(b.multiplier) * q(kBaseQ + b.joint_index) + C<S>(b.offset);
    d.q_body[i] = qi;
    const Mat3 R_PJ = detail::Mat<S>(b.R_PJ);
    const Eigen::Matrix<S, 3, 1> axis = detail::Vec<S>(b.axis);
    if (b.type == JointType::kRevolute) {
      // Rodrigues: R = 1 + sin(q) [a] + (1 - cos(q)) [a]^2.
      using std::cos;
      using std::sin;
      const S s = sin(qi), c1 = S(1) - cos(qi);
      Mat3 K;
      K << S(0), -axis.z(), axis.y(), axis.z(), S(0), -axis.x(), -axis.y(), axis.x(), S(0);
      d.R_PB[i] = R_PJ * (Mat3::Identity() + s * K + c1 * (K * K));
      d.p_PB[i] = detail::Vec<S>(b.p_PJ);
    } else {
      d.R_PB[i] = R_PJ;
      d.p_PB[i] = detail::Vec<S>(b.p_PJ) + R_PJ * (axis * qi);
    }
    d.R_WB[i] = d.R_WB[b.parent] * d.R_PB[i];
    d.p_WB[i] = d.R_WB[b.parent] * d.p_PB[i] + d.p_WB[b.parent];
    d.axis_W[i] = d.R_WB[i] * axis;
  }
}

/// Pose of a frame in the world; needs ForwardKinematics first.
template <class Model, typename S>
void FramePose(const Data<Model, S>& d, int frame, Eigen::Matrix<S, 3, 3>& R_WF,
               Eigen::Matrix<S, 3, 1>& p_WF) {
  const FrameData& f = Model::kFrames[frame];
  R_WF = d.R_WB[f.body] * detail::Mat<S>(f.R_BF);
  p_WF = d.R_WB[f.body] * detail::Vec<S>(f.p_BF) + d.p_WB[f.body];
}

}  // namespace wbc::model

namespace wbc::model {

/// After ForwardKinematics: body spatial velocities (v, w) and accelerations
/// (a, alpha), each in its body frame, from the generalised velocity and
/// acceleration. with_gravity adds the base acceleration +g_up (the RNEA way
/// to include gravity); a == nullptr means zero acceleration.
template <class Model, typename S>
void ForwardVelocities(Data<Model, S>& d, const std::type_identity_t<TangentVector<Model, S>>& v,
                       const std::type_identity_t<TangentVector<Model, S>>* a, bool with_gravity) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using detail::C;
  constexpr int kB = Model::kFloatingBase ? 6 : 0;
  if constexpr (Model::kFloatingBase) {
    d.v[0] = v.template head<3>();
    d.w[0] = v.template segment<3>(3);
    if (a) {
      d.a[0] = a->template head<3>();
      d.alpha[0] = a->template segment<3>(3);
    } else {
      d.a[0].setZero();
      d.alpha[0].setZero();
    }
  } else {
    d.v[0].setZero();
    d.w[0].setZero();
    d.a[0].setZero();
    d.alpha[0].setZero();
  }
  if (with_gravity) {
    d.a[0] += d.R_WB[0].transpose() * Vec3(S(0), S(0), C<S>(kStandardGravity));
  }
  for (int i = 1; i < Model::kNumBodies; ++i) {
    const BodyData& b = Model::kBodies[i];
    const int p = b.parent;
    const S qd = C<S>(b.multiplier) * v(kB + b.joint_index);
    const S qdd = a ? C<S>(b.multiplier) * (*a)(kB + b.joint_index) : S(0);
    d.qd_body[i] = qd;
    d.qdd_body[i] = qdd;
    const Vec3 axis = detail::Vec<S>(b.axis);
    const auto Rt = d.R_PB[i].transpose();
    const Vec3& r = d.p_PB[i];
    // Parent motion seen at this body's origin, in this body's axes.
    d.w[i] = Rt * d.w[p];
    d.v[i] = Rt * (d.v[p] + d.w[p].cross(r));
    d.alpha[i] = Rt * d.alpha[p];
    d.a[i] = Rt * (d.a[p] + d.alpha[p].cross(r));
    if (b.type == JointType::kRevolute) {
      const Vec3 wJ = axis * qd;
      d.w[i] += wJ;
      d.alpha[i] += axis * qdd + d.w[i].cross(wJ);
      d.a[i] += d.v[i].cross(wJ);
    } else {
      const Vec3 vJ = axis * qd;
      d.v[i] += vJ;
      d.a[i] += axis * qdd + d.w[i].cross(vJ);
    }
  }
}

}  // namespace wbc::model
