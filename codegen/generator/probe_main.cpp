// The evaluator wbc-codegen probe builds against a freshly generated model
// (WBC_PROBE_HEADER). Plain numbers in, plain numbers out, so that it needs
// nothing but Eigen and compiles in seconds; wbc-codegen reads the states
// JSON and writes the output JSON (generator/probe.cpp).
//
// stdin: the number of states, then per state q (nq), v (nv), a (nv).
// stdout per state, in this order: total mass; CoM (3); per body position (3)
// and quaternion x y z w (4); M (nv x nv, row-major); h (nv); tau (nv); per
// named frame its Jacobian (6 x nv, row-major).
#include <Eigen/Geometry>
#include <cstdio>

#include "codegen/fixed/centroidal.hpp"
#include "codegen/fixed/crba.hpp"
#include "codegen/fixed/jacobian.hpp"
#include "codegen/fixed/rnea.hpp"
#include WBC_PROBE_HEADER

#ifndef WBC_PROBE_NAMESPACE
#define WBC_PROBE_NAMESPACE probe
#endif

namespace {

using Model = wbc::robots::WBC_PROBE_NAMESPACE::Model;

template <typename Derived>
void Print(const Eigen::MatrixBase<Derived>& m) {
  for (int r = 0; r < m.rows(); ++r) {
    for (int c = 0; c < m.cols(); ++c) std::printf("%.17g\n", m(r, c));
  }
}

template <typename Derived>
bool Read(Eigen::MatrixBase<Derived>& v) {
  for (int i = 0; i < v.size(); ++i) {
    if (std::scanf("%lf", &v(i)) != 1) return false;
  }
  return true;
}

wbc::model::Data<Model, double> g_data;
wbc::model::MassMatrixType<Model, double> g_M;
wbc::model::JacobianMatrix<Model, double> g_J;

}  // namespace

int main() {
  int count = 0;
  if (std::scanf("%d", &count) != 1) return 2;
  for (int s = 0; s < count; ++s) {
    wbc::model::ConfigVector<Model, double> q;
    wbc::model::TangentVector<Model, double> v, a, h, tau;
    if (!Read(q) || !Read(v) || !Read(a)) return 2;
    wbc::model::ForwardKinematics(g_data, q);
    std::printf("%.17g\n", wbc::model::TotalMass<Model>());
    Print(wbc::model::CenterOfMass(g_data));
    for (int i = 0; i < Model::kNumBodies; ++i) {
      Print(g_data.p_WB[static_cast<size_t>(i)]);
      const Eigen::Quaterniond quat(g_data.R_WB[static_cast<size_t>(i)]);
      Print(Eigen::Vector4d(quat.x(), quat.y(), quat.z(), quat.w()));
    }
    wbc::model::MassMatrix(g_data, q, g_M);
    Print(g_M);
    wbc::model::NonlinearEffects(g_data, q, v, h);
    Print(h);
    wbc::model::InverseDynamics(g_data, q, v, a, tau);
    Print(tau);
    wbc::model::ForwardKinematics(g_data, q);
    for (int f : Model::kNamedFrames) {
      wbc::model::FrameJacobian(g_data, f, g_J);
      Print(g_J);
    }
  }
  return 0;
}
