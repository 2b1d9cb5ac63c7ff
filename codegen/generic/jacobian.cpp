#include "codegen/generic/jacobian.hpp"

namespace wbc::codegen::generic {

Eigen::MatrixXd FrameJacobian(const RobotModel& model, const Eigen::VectorXd& q, int frame) {
  const TreeState s = ForwardKinematics(model, q);
  const Frame& f = model.frames[static_cast<size_t>(frame)];
  const Pose X_WF = FramePose(model, s, frame);
  const int nb = model.base_dofs();
  Eigen::MatrixXd J_full = Eigen::MatrixXd::Zero(6, nb + model.num_bodies() - 1);
  // Motion of body b seen in the world-aligned frame at the frame's origin.
  auto to_frame = [&](int b) {
    const Pose& X_WB = s.X_WB[static_cast<size_t>(b)];
    return MotionTransform(Pose{X_WB.R, X_WB.p - X_WF.p});
  };
  for (int b = f.body; b > 0; b = model.bodies[static_cast<size_t>(b)].parent) {
    J_full.col(nb + b - 1) = to_frame(b) * s.S[static_cast<size_t>(b)];
  }
  if (nb) J_full.leftCols(6) = to_frame(0);
  return J_full * ExpansionMatrix(model);
}

Vector6d FrameVelocity(const RobotModel& model, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v, int frame) {
  const TreeState s = ForwardKinematics(model, q, v);
  const Frame& f = model.frames[static_cast<size_t>(frame)];
  const Vector6d& V = s.V_B[static_cast<size_t>(f.body)];
  const Eigen::Matrix3d& R = s.X_WB[static_cast<size_t>(f.body)].R;
  Vector6d out;
  out.head<3>() = R * (V.head<3>() + V.tail<3>().cross(f.X_BF.p));
  out.tail<3>() = R * V.tail<3>();
  return out;
}

Vector6d PointClassicalAcceleration(const TreeState& s, int body, const Eigen::Vector3d& r) {
  const Vector6d& V = s.V_B[static_cast<size_t>(body)];
  const Vector6d& A = s.A_B[static_cast<size_t>(body)];
  const Eigen::Matrix3d& R = s.X_WB[static_cast<size_t>(body)].R;
  const Eigen::Vector3d w = V.tail<3>();
  const Eigen::Vector3d v_point = V.head<3>() + w.cross(r);
  // Spatial acceleration at the point plus w x v turns it classical.
  const Eigen::Vector3d a_point = A.head<3>() + A.tail<3>().cross(r) + w.cross(v_point);
  Vector6d out;
  out.head<3>() = R * a_point;
  out.tail<3>() = R * A.tail<3>();
  return out;
}

Vector6d FrameAccelerationBias(const RobotModel& model, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, int frame) {
  const TreeState s = ForwardKinematics(model, q, v);
  const Frame& f = model.frames[static_cast<size_t>(frame)];
  return PointClassicalAcceleration(s, f.body, f.X_BF.p);
}

}  // namespace wbc::codegen::generic
