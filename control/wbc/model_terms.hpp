#pragma once
// The model quantities one controller tick needs, computed once per tick from
// the measured state with the generated algorithms (codegen/fixed/): M, h,
// the centroidal momentum matrix A and bias Ȧv (Hopkins (13)), the CoM, and
// for every contact and frame task its pose, Jacobian J (world-aligned at the
// frame, [linear; angular]), velocity J v and bias J̇v.
#include <Eigen/Core>
#include <array>

#include "codegen/fixed/centroidal.hpp"
#include "codegen/fixed/crba.hpp"
#include "codegen/fixed/forward_kinematics.hpp"
#include "codegen/fixed/jacobian.hpp"
#include "codegen/fixed/rnea.hpp"

namespace wbc::whole_body {

template <class Model>
struct FrameTerms {
  int frame = -1;
  Eigen::Matrix3d R_WF = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_WF = Eigen::Vector3d::Zero();
  model::JacobianMatrix<Model, double> J;  ///< J_WF
  model::Vector6<double> velocity = model::Vector6<double>::Zero();  ///< [ṗ; ω] = J v
  model::Vector6<double> bias = model::Vector6<double>::Zero();      ///< J̇v
};

/// kSlots frames (contacts first, then frame tasks).
template <class Model, int kSlots>
struct ModelTerms {
  model::MassMatrixType<Model, double> M;
  model::TangentVector<Model, double> h;    ///< Coriolis, centrifugal and gravity
  model::JacobianMatrix<Model, double> A;   ///< centroidal momentum matrix, world axes, about the CoM
  model::Vector6<double> A_dot_v;           ///< d/dt (A v) at q̈ = 0, without gravity
  model::Vector6<double> momentum;          ///< h_G = A v
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();
  std::array<FrameTerms<Model>, kSlots> frames;
  int num_frames = 0;
};

/// Fills terms for the frames whose indices are already set in
/// terms.frames[0..num_frames). The quaternion of q must be unit.
template <class Model, int kSlots>
void UpdateModelTerms(model::Data<Model, double>& d, const model::ConfigVector<Model, double>& q,
                      const model::TangentVector<Model, double>& v, ModelTerms<Model, kSlots>& t) {
  model::NonlinearEffects(d, q, v, t.h);
  model::MassMatrix(d, q, t.M);  // leaves the world placements and composite inertias in d
  model::CentroidalMomentumMatrix(d, q, t.A, t.p_WCom);
  t.momentum.noalias() = t.A * v;
  for (int k = 0; k < t.num_frames; ++k) {
    FrameTerms<Model>& f = t.frames[static_cast<std::size_t>(k)];
    model::FrameJacobian(d, f.frame, f.J);
    model::FramePose(d, f.frame, f.R_WF, f.p_WF);
  }
  // One velocity pass at zero acceleration, no gravity: every frame's J̇v and
  // the momentum bias Ȧv (the body momentum rates summed at the CoM).
  model::ForwardVelocities(d, v, nullptr, /*with_gravity=*/false);
  for (int k = 0; k < t.num_frames; ++k) {
    FrameTerms<Model>& f = t.frames[static_cast<std::size_t>(k)];
    const model::FrameData& fd = Model::kFrames[static_cast<std::size_t>(f.frame)];
    model::detail::PointMotion(d, fd.body, model::detail::Vec<double>(fd.p_BF), f.velocity, f.bias);
  }
  model::TangentVector<Model, double> unused;
  model::detail::RneaBackward(d, unused);
  const Eigen::Vector3d f_W = d.R_WB[0] * d.f[0];
  t.A_dot_v.template head<3>() = f_W;
  t.A_dot_v.template tail<3>() = d.R_WB[0] * d.n[0] + (d.p_WB[0] - t.p_WCom).cross(f_W);
}

}  // namespace wbc::whole_body
