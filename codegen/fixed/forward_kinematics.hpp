#pragma once
// Forward kinematics of a generated model: every body's pose in its parent
// and in the world, and named-frame placements. The other algorithms call it
// themselves; call it directly before FramePose and FrameJacobian.

#include <cmath>
#include <type_traits>

#include "codegen/fixed/model_data.hpp"

namespace wbc::model {

/// Each body's placement in its parent at q (R_PB, p_PB, q_body) and the
/// base pose in the world: all that the body-frame recursions (RNEA) need.
template <class Model, typename S>
void JointPlacements(Data<Model, S>& d, const ConfigVector<Model, S>& q) {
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
    Mat3& R = d.R_PB[i];
    if (b.type == JointType::kRevolute) {
      using std::cos;
      using std::sin;
      const S c = cos(qi), s = sin(qi);
      if (b.axis_index >= 0) {
        // About +-e_k: column k stays, the other two turn in their plane.
        const int k = b.axis_index, i1 = (k + 1) % 3, i2 = (k + 2) % 3;
        const S ss = C<S>(b.axis_sign) * s;
        if (b.R_PJ_is_identity) {
          R.setIdentity();
          R(i1, i1) = c;
          R(i1, i2) = -ss;
          R(i2, i1) = ss;
          R(i2, i2) = c;
        } else {
          const Mat3 A = detail::Mat<S>(b.R_PJ);
          R.col(k) = A.col(k);
          R.col(i1) = c * A.col(i1) + ss * A.col(i2);
          R.col(i2) = c * A.col(i2) - ss * A.col(i1);
        }
      } else {
        // Rodrigues: R = cos(q) 1 + sin(q) [a] + (1 - cos(q)) a a^T.
        const Eigen::Matrix<S, 3, 1> a = detail::Vec<S>(b.axis);
        Mat3 K;
        K << S(0), -a.z(), a.y(), a.z(), S(0), -a.x(), -a.y(), a.x(), S(0);
        const Mat3 Rj = c * Mat3::Identity() + s * K + (S(1) - c) * (a * a.transpose());
        R = b.R_PJ_is_identity ? Rj : (detail::Mat<S>(b.R_PJ) * Rj).eval();
      }
      d.p_PB[i] = detail::Vec<S>(b.p_PJ);
    } else {
      R = detail::Mat<S>(b.R_PJ);
      d.p_PB[i] = detail::Vec<S>(b.p_PJ) + R * (detail::Vec<S>(b.axis) * qi);
    }
  }
}

/// After JointPlacements: every body's pose and joint axis in the world.
template <class Model, typename S>
void WorldPlacements(Data<Model, S>& d) {
  for (int i = 1; i < Model::kNumBodies; ++i) {
    const BodyData& b = Model::kBodies[i];
    d.R_WB[i].noalias() = d.R_WB[b.parent] * d.R_PB[i];
    d.p_WB[i].noalias() = d.R_WB[b.parent] * d.p_PB[i];
    d.p_WB[i] += d.p_WB[b.parent];
    if (b.axis_index >= 0) {
      d.axis_W[i] = detail::C<S>(b.axis_sign) * d.R_WB[i].col(b.axis_index);
    } else {
      d.axis_W[i].noalias() = d.R_WB[i] * detail::Vec<S>(b.axis);
    }
  }
}

/// All body poses in the world (and in their parents).
template <class Model, typename S>
void ForwardKinematics(Data<Model, S>& d, const ConfigVector<Model, S>& q) {
  JointPlacements(d, q);
  WorldPlacements(d);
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

/// After JointPlacements (or ForwardKinematics): body spatial velocities (v, w) and accelerations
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
