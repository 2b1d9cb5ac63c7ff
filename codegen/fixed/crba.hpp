#pragma once
// Joint-space inertia matrix M(q) of a generated model by the composite
// rigid body algorithm in world coordinates: composite inertias about the
// world origin need no transform on the way up (they simply add), and an
// entry M_ij (j an ancestor of i) is one 6-D dot product of joint j's motion
// axis with body i's composite force. Only ancestor pairs are visited, so the
// zero blocks between branches (left leg vs right arm) cost nothing.

#include "codegen/fixed/forward_kinematics.hpp"

namespace wbc::model {

namespace detail {

/// Joint i's motion axis about the world origin: [linear; angular].
template <class Model, typename S>
Vector6<S> MotionAxisWorld(const Data<Model, S>& d, int i) {
  Vector6<S> s;
  if (Model::kBodies[i].type == JointType::kRevolute) {
    s.template head<3>() = d.p_WB[i].cross(d.axis_W[i]);
    s.template tail<3>() = d.axis_W[i];
  } else {
    s.template head<3>() = d.axis_W[i];
    s.template tail<3>().setZero();
  }
  return s;
}

/// After ForwardKinematics: composite inertias of every subtree (m_c, h_c,
/// I_c) about the world origin, in world axes.
template <class Model, typename S>
void CompositeInertiasWorld(Data<Model, S>& d) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  for (int i = 0; i < Model::kNumBodies; ++i) {
    const BodyData& b = Model::kBodies[i];
    const S m = C<S>(b.mass);
    const Vec3 c_W = d.R_WB[i] * Vec<S>(b.p_BCm) + d.p_WB[i];
    d.m_c[i] = m;
    d.h_c[i] = m * c_W;
    d.I_c[i] = d.R_WB[i] * Inertia<S>(b.I_Cm) * d.R_WB[i].transpose() + m * PointInertia<S>(c_W);
  }
  for (int i = 1; i < Model::kNumBodies; ++i) d.S_W[i] = MotionAxisWorld(d, i);
  for (int i = Model::kNumBodies - 1; i > 0; --i) {
    const int p = Model::kBodies[i].parent;
    d.m_c[p] += d.m_c[i];
    d.h_c[p] += d.h_c[i];
    d.I_c[p] += d.I_c[i];
  }
}

/// Composite inertia of subtree i times a motion s (about the world origin).
template <class Model, typename S>
Vector6<S> CompositeTimes(const Data<Model, S>& d, int i, const Vector6<S>& s) {
  Vector6<S> F;
  F.template head<3>() = d.m_c[i] * s.template head<3>() - d.h_c[i].cross(s.template tail<3>());
  F.template tail<3>() = d.h_c[i].cross(s.template head<3>()) + d.I_c[i] * s.template tail<3>();
  return F;
}

/// The base's six motion axes (its body twist [v; w]) about the world origin.
template <class Model, typename S>
Eigen::Matrix<S, 6, 6> BaseAxesWorld(const Data<Model, S>& d) {
  Eigen::Matrix<S, 6, 6> X = Eigen::Matrix<S, 6, 6>::Zero();
  const auto& R = d.R_WB[0];
  const auto& p = d.p_WB[0];
  X.template topLeftCorner<3, 3>() = R;
  for (int k = 0; k < 3; ++k) {
    X.template block<3, 1>(0, 3 + k) = p.cross(R.col(k));
  }
  X.template bottomRightCorner<3, 3>() = R;
  return X;
}

}  // namespace detail

template <class Model, typename S>
void MassMatrix(Data<Model, S>& d, const ConfigVector<Model, S>& q, MassMatrixType<Model, S>& M) {
  constexpr int kB = Model::kFloatingBase ? 6 : 0;
  ForwardKinematics(d, q);
  detail::CompositeInertiasWorld(d);
  M.setZero();
  for (int i = Model::kNumBodies - 1; i > 0; --i) {
    const BodyData& bi = Model::kBodies[i];
    const Vector6<S> F = detail::CompositeTimes(d, i, d.S_W[i]);
    const int ci = kB + bi.joint_index;
    const S mi = detail::C<S>(bi.multiplier);
    M(ci, ci) += mi * mi * d.S_W[i].dot(F);
    for (int j = bi.parent; j > 0; j = Model::kBodies[j].parent) {
      const BodyData& bj = Model::kBodies[j];
      const int cj = kB + bj.joint_index;
      const S value = mi * detail::C<S>(bj.multiplier) * d.S_W[j].dot(F);
      M(ci, cj) += value;
      M(cj, ci) += value;
    }
    if constexpr (Model::kFloatingBase) {
      // The base twist's columns: F moved to the base origin, in base axes.
      const auto& R = d.R_WB[0];
      const Eigen::Matrix<S, 3, 1> f = F.template head<3>();
      Vector6<S> column;
      column.template head<3>() = mi * (R.transpose() * f);
      column.template tail<3>() = mi * (R.transpose() * (F.template tail<3>() - d.p_WB[0].cross(f)));
      M.template block<6, 1>(0, ci) += column;
      M.template block<1, 6>(ci, 0) += column.transpose();
    }
  }
  if constexpr (Model::kFloatingBase) {
    const Eigen::Matrix<S, 6, 6> base_axes = detail::BaseAxesWorld(d);
    for (int k = 0; k < 6; ++k) {
      M.template block<6, 1>(0, k) =
          base_axes.transpose() * detail::CompositeTimes(d, 0, base_axes.col(k).eval());
    }
  }
}

}  // namespace wbc::model
