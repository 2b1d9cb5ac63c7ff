#pragma once
// Frame Jacobians, frame velocities and the classical acceleration bias J'v
// of a generated model, in the world-aligned frame at the frame's origin,
// rows [linear; angular] (Pinocchio's LOCAL_WORLD_ALIGNED).

#include "codegen/fixed/forward_kinematics.hpp"

namespace wbc::model {

/// J (6 x nv) with [p_dot; w] = J v. Needs ForwardKinematics first.
template <class Model, typename S>
void FrameJacobian(const Data<Model, S>& d, int frame, JacobianMatrix<Model, S>& J) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  constexpr int kB = Model::kFloatingBase ? 6 : 0;
  const FrameData& f = Model::kFrames[frame];
  const Vec3 p_WF = d.R_WB[f.body] * detail::Vec<S>(f.p_BF) + d.p_WB[f.body];
  J.setZero();
  for (int i = f.body; i > 0; i = Model::kBodies[i].parent) {
    const BodyData& b = Model::kBodies[i];
    const int c = kB + b.joint_index;
    const S m = detail::C<S>(b.multiplier);
    if (b.type == JointType::kRevolute) {
      J.template block<3, 1>(0, c) += m * d.axis_W[i].cross(p_WF - d.p_WB[i]);
      J.template block<3, 1>(3, c) += m * d.axis_W[i];
    } else {
      J.template block<3, 1>(0, c) += m * d.axis_W[i];
    }
  }
  if constexpr (Model::kFloatingBase) {
    const auto& R = d.R_WB[0];
    const Vec3 r = p_WF - d.p_WB[0];
    J.template block<3, 3>(0, 0) = R;
    for (int k = 0; k < 3; ++k) J.template block<3, 1>(0, 3 + k) = R.col(k).cross(r);
    J.template block<3, 3>(3, 3) = R;
  }
}

namespace detail {

/// Classical [p_ddot; w_dot] (world axes) of a point p_BP fixed in body i,
/// with [p_dot; w] in velocity; needs ForwardVelocities.
template <class Model, typename S>
void PointMotion(const Data<Model, S>& d, int i, const Eigen::Matrix<S, 3, 1>& p_BP,
                 Vector6<S>& velocity, Vector6<S>& acceleration) {
  const Eigen::Matrix<S, 3, 1> v_P = d.v[i] + d.w[i].cross(p_BP);
  // The spatial acceleration at the point plus w x v is the classical one.
  const Eigen::Matrix<S, 3, 1> a_P = d.a[i] + d.alpha[i].cross(p_BP) + d.w[i].cross(v_P);
  velocity.template head<3>() = d.R_WB[i] * v_P;
  velocity.template tail<3>() = d.R_WB[i] * d.w[i];
  acceleration.template head<3>() = d.R_WB[i] * a_P;
  acceleration.template tail<3>() = d.R_WB[i] * d.alpha[i];
}

}  // namespace detail

/// [p_dot; w] and J'v = [p_ddot; w_dot] at zero acceleration of a frame.
/// Runs the kinematics itself.
template <class Model, typename S>
void FrameVelocityAndBias(Data<Model, S>& d, const ConfigVector<Model, S>& q,
                          const TangentVector<Model, S>& v, int frame, Vector6<S>& velocity,
                          Vector6<S>& bias) {
  ForwardKinematics(d, q);  // PointMotion needs R_WB of the frame's body
  ForwardVelocities(d, v, nullptr, /*with_gravity=*/false);
  const FrameData& f = Model::kFrames[frame];
  detail::PointMotion(d, f.body, detail::Vec<S>(f.p_BF), velocity, bias);
}

}  // namespace wbc::model
