#pragma once
// Recursive Newton-Euler inverse dynamics of a generated model:
// tau = M(q) a + h(q, v), gravity 9.81 m/s^2 along -z of the world. For a
// floating base tau starts with the base wrench [force; torque] in the base
// frame. Body-frame recursion (Featherstone, RBDA 5.3) in 3-D arithmetic.

#include "codegen/fixed/forward_kinematics.hpp"

namespace wbc::model {

namespace detail {

/// Body forces from the velocities and accelerations in d, then the
/// backward pass into tau. Needs JointPlacements and ForwardVelocities.
template <class Model, typename S>
void RneaBackward(Data<Model, S>& d, TangentVector<Model, S>& tau) {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  constexpr int kB = Model::kFloatingBase ? 6 : 0;
  for (int i = 0; i < Model::kNumBodies; ++i) {
    const BodyData& b = Model::kBodies[i];
    const S m = C<S>(b.mass);
    const Vec3 h = Vec<S>(b.h_B);  // first moment m c
    const Eigen::Matrix<S, 3, 3> I_o = Inertia<S>(b.I_Bo);
    const Vec3 &v = d.v[i], &w = d.w[i];
    // Momentum [m v - h x w; h x v + I_o w] and its rate of change.
    const Vec3 pl = m * v - h.cross(w);
    const Vec3 pa = h.cross(v) + I_o * w;
    d.f[i] = m * d.a[i] - h.cross(d.alpha[i]) + w.cross(pl);
    d.n[i] = h.cross(d.a[i]) + I_o * d.alpha[i] + w.cross(pa) + v.cross(pl);
  }
  tau.setZero();
  for (int i = Model::kNumBodies - 1; i > 0; --i) {
    const BodyData& b = Model::kBodies[i];
    const Vec3& load = b.type == JointType::kRevolute ? d.n[i] : d.f[i];
    const S t = b.axis_index >= 0 ? C<S>(b.axis_sign) * load(b.axis_index) : Vec<S>(b.axis).dot(load);
    tau(kB + b.joint_index) += C<S>(b.multiplier) * t;
    const Vec3 f_P = d.R_PB[i] * d.f[i];
    d.f[b.parent] += f_P;
    d.n[b.parent] += d.R_PB[i] * d.n[i] + d.p_PB[i].cross(f_P);
  }
  if constexpr (Model::kFloatingBase) {
    tau.template head<3>() = d.f[0];
    tau.template segment<3>(3) = d.n[0];
  }
}

}  // namespace detail

template <class Model, typename S>
void InverseDynamics(Data<Model, S>& d, const ConfigVector<Model, S>& q,
                     const TangentVector<Model, S>& v, const TangentVector<Model, S>& a,
                     TangentVector<Model, S>& tau) {
  JointPlacements(d, q);
  ForwardVelocities(d, v, &a, /*with_gravity=*/true);
  detail::RneaBackward(d, tau);
}

/// h(q, v) = RNEA(q, v, 0).
template <class Model, typename S>
void NonlinearEffects(Data<Model, S>& d, const ConfigVector<Model, S>& q,
                      const TangentVector<Model, S>& v, TangentVector<Model, S>& h) {
  JointPlacements(d, q);
  ForwardVelocities(d, v, nullptr, /*with_gravity=*/true);
  detail::RneaBackward(d, h);
}

/// g(q) = RNEA(q, 0, 0).
template <class Model, typename S>
void GravityTorques(Data<Model, S>& d, const ConfigVector<Model, S>& q,
                    TangentVector<Model, S>& g) {
  JointPlacements(d, q);
  ForwardVelocities(d, TangentVector<Model, S>::Zero().eval(), nullptr, /*with_gravity=*/true);
  detail::RneaBackward(d, g);
}

}  // namespace wbc::model
