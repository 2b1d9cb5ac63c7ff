#include "codegen/generic/rnea.hpp"

namespace wbc::codegen::generic {

Eigen::VectorXd InverseDynamicsExpanded(const RobotModel& model, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  const TreeState s = ForwardKinematics(model, q, v, a, /*with_gravity=*/true);
  const int n = model.num_bodies();
  const int nb = model.base_dofs();
  std::vector<Vector6d> f(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    const Matrix6d I = SpatialInertia(b.mass, b.p_BCm, b.I_Cm_B);
    const Vector6d& V = s.V_B[static_cast<size_t>(i)];
    f[static_cast<size_t>(i)] = I * s.A_B[static_cast<size_t>(i)] + CrossForce(V) * (I * V);
  }
  Eigen::VectorXd tau_full = Eigen::VectorXd::Zero(nb + n - 1);
  for (int i = n - 1; i > 0; --i) {
    const auto k = static_cast<size_t>(i);
    tau_full(nb + i - 1) = s.S[k].dot(f[k]);
    const int p = model.bodies[k].parent;
    f[static_cast<size_t>(p)] += ForceTransform(s.X_PB[k]) * f[k];
  }
  if (nb) tau_full.head<6>() = f[0];
  return tau_full;
}

Eigen::VectorXd InverseDynamics(const RobotModel& model, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  return ExpansionMatrix(model).transpose() * InverseDynamicsExpanded(model, q, v, a);
}

Eigen::VectorXd NonlinearEffects(const RobotModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v) {
  return InverseDynamics(model, q, v, Eigen::VectorXd::Zero(model.nv()));
}

Eigen::VectorXd GravityTorques(const RobotModel& model, const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  return InverseDynamics(model, q, zero, zero);
}

}  // namespace wbc::codegen::generic
