#include "codegen/generic/crba.hpp"

namespace wbc::codegen::generic {

Eigen::MatrixXd MassMatrixExpanded(const RobotModel& model, const Eigen::VectorXd& q) {
  const TreeState s = ForwardKinematics(model, q);
  const int n = model.num_bodies();
  const int nb = model.base_dofs();
  std::vector<Matrix6d> Ic(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    Ic[static_cast<size_t>(i)] = SpatialInertia(b.mass, b.p_BCm, b.I_Cm_B);
  }
  for (int i = n - 1; i > 0; --i) {
    const auto k = static_cast<size_t>(i);
    const Matrix6d X_PB_force = ForceTransform(s.X_PB[k]);
    Ic[static_cast<size_t>(model.bodies[k].parent)] +=
        X_PB_force * Ic[k] * X_PB_force.transpose();
  }
  const int nf = nb + n - 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nf, nf);
  for (int i = 1; i < n; ++i) {
    Vector6d F = Ic[static_cast<size_t>(i)] * s.S[static_cast<size_t>(i)];
    const int ci = nb + i - 1;
    M(ci, ci) = s.S[static_cast<size_t>(i)].dot(F);
    int j = i;
    while (model.bodies[static_cast<size_t>(j)].parent >= 0) {
      F = ForceTransform(s.X_PB[static_cast<size_t>(j)]) * F;
      j = model.bodies[static_cast<size_t>(j)].parent;
      if (j > 0) {
        M(ci, nb + j - 1) = M(nb + j - 1, ci) = s.S[static_cast<size_t>(j)].dot(F);
      } else if (nb) {
        M.block<6, 1>(0, ci) = F;
        M.block<1, 6>(ci, 0) = F.transpose();
      }
    }
  }
  if (nb) M.topLeftCorner<6, 6>() = Ic[0];
  return M;
}

Eigen::MatrixXd MassMatrix(const RobotModel& model, const Eigen::VectorXd& q) {
  const Eigen::MatrixXd G = ExpansionMatrix(model);
  return G.transpose() * MassMatrixExpanded(model, q) * G;
}

}  // namespace wbc::codegen::generic
