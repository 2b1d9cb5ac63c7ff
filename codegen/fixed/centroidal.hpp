#pragma once
// Centre of mass, its Jacobian, the centroidal momentum matrix A(q)
// (h_G = A v: [linear momentum; angular momentum about the CoM], world axes)
// and the bias A'v = d/dt h_G at zero acceleration, for a generated model.
// A's columns come from the same world-frame composite inertias as CRBA.

#include "codegen/fixed/crba.hpp"
#include "codegen/fixed/rnea.hpp"

namespace wbc::model {

/// CoM in the world. Needs ForwardKinematics.
template <class Model, typename S>
Eigen::Matrix<S, 3, 1> CenterOfMass(const Data<Model, S>& d) {
  Eigen::Matrix<S, 3, 1> sum = Eigen::Matrix<S, 3, 1>::Zero();
  for (int i = 0; i < Model::kNumBodies; ++i) {
    const BodyData& b = Model::kBodies[i];
    sum += detail::C<S>(b.mass) * (d.R_WB[i] * detail::Vec<S>(b.p_BCm) + d.p_WB[i]);
  }
  return sum / detail::C<S>(TotalMass<Model>());
}

/// A(q) (6 x nv) and the CoM; the CoM Jacobian is A's top rows / total mass.
template <class Model, typename S>
void CentroidalMomentumMatrix(Data<Model, S>& d, const ConfigVector<Model, S>& q,
                              JacobianMatrix<Model, S>& A, Eigen::Matrix<S, 3, 1>& com) {
  constexpr int kB = Model::kFloatingBase ? 6 : 0;
  ForwardKinematics(d, q);
  detail::CompositeInertiasWorld(d);
  com = d.h_c[0] / d.m_c[0];
  A.setZero();
  auto about_com = [&](const Vector6<S>& F) {
    Vector6<S> out;
    out.template head<3>() = F.template head<3>();
    out.template tail<3>() = F.template tail<3>() - com.cross(F.template head<3>());
    return out;
  };
  for (int i = 1; i < Model::kNumBodies; ++i) {
    const BodyData& b = Model::kBodies[i];
    A.col(kB + b.joint_index) += detail::C<S>(b.multiplier) *
                                 about_com(detail::CompositeTimes(d, i, d.S_W[i]));
  }
  if constexpr (Model::kFloatingBase) {
    const Eigen::Matrix<S, 6, 6> X = detail::BaseAxesWorld(d);
    for (int k = 0; k < 6; ++k) A.col(k) = about_com(detail::CompositeTimes(d, 0, X.col(k).eval()));
  }
}

/// CoM Jacobian (3 x nv).
template <class Model, typename S>
void CenterOfMassJacobian(Data<Model, S>& d, const ConfigVector<Model, S>& q,
                          Eigen::Matrix<S, 3, Model::kNv>& J_com, Eigen::Matrix<S, 3, 1>& com) {
  JacobianMatrix<Model, S> A;
  CentroidalMomentumMatrix(d, q, A, com);
  J_com = A.template topRows<3>() / detail::C<S>(TotalMass<Model>());
}

/// A'v: rate of change of the centroidal momentum at zero acceleration and
/// no gravity, i.e. the sum of the body momentum rates moved to the CoM.
template <class Model, typename S>
Vector6<S> CentroidalMomentumBias(Data<Model, S>& d, const ConfigVector<Model, S>& q,
                                  const TangentVector<Model, S>& v) {
  ForwardKinematics(d, q);
  ForwardVelocities(d, v, nullptr, /*with_gravity=*/false);
  TangentVector<Model, S> unused;
  detail::RneaBackward(d, unused);  // d.f[0], d.n[0]: total, in base frame at base origin
  const Eigen::Matrix<S, 3, 1> com = CenterOfMass(d);
  Vector6<S> out;
  const Eigen::Matrix<S, 3, 1> f_W = d.R_WB[0] * d.f[0];
  out.template head<3>() = f_W;
  out.template tail<3>() = d.R_WB[0] * d.n[0] + (d.p_WB[0] - com).cross(f_W);
  return out;
}

}  // namespace wbc::model
