#include "codegen/generic/centroidal.hpp"

#include "codegen/generic/jacobian.hpp"

namespace wbc::codegen::generic {
namespace {

// Jacobian of a point fixed in body b (world-aligned), 6 x nv.
Eigen::MatrixXd PointJacobian(const RobotModel& model, const TreeState& s, int b,
                              const Eigen::Vector3d& p_BP) {
  const int nb = model.base_dofs();
  const Eigen::Vector3d p_WP = s.X_WB[static_cast<size_t>(b)].R * p_BP + s.X_WB[static_cast<size_t>(b)].p;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, nb + model.num_bodies() - 1);
  auto to_point = [&](int k) {
    const Pose& X = s.X_WB[static_cast<size_t>(k)];
    return MotionTransform(Pose{X.R, X.p - p_WP});
  };
  for (int k = b; k > 0; k = model.bodies[static_cast<size_t>(k)].parent) {
    J.col(nb + k - 1) = to_point(k) * s.S[static_cast<size_t>(k)];
  }
  if (nb) J.leftCols(6) = to_point(0);
  return J * ExpansionMatrix(model);
}

}  // namespace

Eigen::Vector3d CenterOfMass(const RobotModel& model, const Eigen::VectorXd& q) {
  const TreeState s = ForwardKinematics(model, q);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    const Pose& X = s.X_WB[static_cast<size_t>(i)];
    sum += b.mass * (X.R * b.p_BCm + X.p);
  }
  return sum / model.total_mass();
}

Eigen::MatrixXd CenterOfMassJacobian(const RobotModel& model, const Eigen::VectorXd& q) {
  const TreeState s = ForwardKinematics(model, q);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, model.nv());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    if (b.mass == 0.0) continue;
    J += b.mass * PointJacobian(model, s, i, b.p_BCm).topRows<3>();
  }
  return J / model.total_mass();
}

Eigen::MatrixXd CentroidalMomentumMatrix(const RobotModel& model, const Eigen::VectorXd& q) {
  const TreeState s = ForwardKinematics(model, q);
  const Eigen::Vector3d c = CenterOfMass(model, q);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, model.nv());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    const Pose& X = s.X_WB[static_cast<size_t>(i)];
    const Eigen::MatrixXd J = PointJacobian(model, s, i, b.p_BCm);
    const Eigen::Vector3d c_i = X.R * b.p_BCm + X.p;
    const Eigen::Matrix3d I_W = X.R * b.I_Cm_B * X.R.transpose();
    A.topRows<3>() += b.mass * J.topRows<3>();
    A.bottomRows<3>() += I_W * J.bottomRows<3>() + b.mass * Hat(c_i - c) * J.topRows<3>();
  }
  return A;
}

Vector6d CentroidalMomentum(const RobotModel& model, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v) {
  const TreeState s = ForwardKinematics(model, q, v);
  const Eigen::Vector3d c = CenterOfMass(model, q);
  Vector6d h = Vector6d::Zero();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    const Pose& X = s.X_WB[static_cast<size_t>(i)];
    const Vector6d& V = s.V_B[static_cast<size_t>(i)];
    const Eigen::Vector3d w_W = X.R * V.tail<3>();
    const Eigen::Vector3d v_c = X.R * (V.head<3>() + V.tail<3>().cross(b.p_BCm));
    const Eigen::Vector3d c_i = X.R * b.p_BCm + X.p;
    h.head<3>() += b.mass * v_c;
    h.tail<3>() += X.R * b.I_Cm_B * X.R.transpose() * w_W + (c_i - c).cross(b.mass * v_c);
  }
  return h;
}

Vector6d CentroidalMomentumBias(const RobotModel& model, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v) {
  const TreeState s = ForwardKinematics(model, q, v);
  const Eigen::Vector3d c = CenterOfMass(model, q);
  Vector6d dh = Vector6d::Zero();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    const Pose& X = s.X_WB[static_cast<size_t>(i)];
    const Vector6d a = PointClassicalAcceleration(s, i, b.p_BCm);
    const Eigen::Vector3d w_W = X.R * s.V_B[static_cast<size_t>(i)].tail<3>();
    const Eigen::Matrix3d I_W = X.R * b.I_Cm_B * X.R.transpose();
    const Eigen::Vector3d c_i = X.R * b.p_BCm + X.p;
    dh.head<3>() += b.mass * a.head<3>();
    // d/dt (I_W w) = I_W w_dot + w x I_W w; the (c_i_dot - c_dot) x m c_i_dot
    // terms sum to zero over the bodies.
    dh.tail<3>() += I_W * a.tail<3>() + w_W.cross(I_W * w_W) + (c_i - c).cross(b.mass * a.head<3>());
  }
  return dh;
}

}  // namespace wbc::codegen::generic
