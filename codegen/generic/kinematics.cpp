#include "codegen/generic/kinematics.hpp"

#include <Eigen/Geometry>

namespace wbc::codegen::generic {

TreeState ForwardKinematics(const RobotModel& model, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                            bool with_gravity) {
  const int n = model.num_bodies();
  const Eigen::MatrixXd G = ExpansionMatrix(model);
  const Eigen::VectorXd v_full = v.size() ? (G * v).eval() : Eigen::VectorXd::Zero(G.rows());
  const Eigen::VectorXd a_full = a.size() ? (G * a).eval() : Eigen::VectorXd::Zero(G.rows());
  const Eigen::VectorXd qb = BodyJointPositions(model, q);
  const int nb = model.base_dofs();
  TreeState s;
  s.X_WB.resize(static_cast<size_t>(n));
  s.X_PB.resize(static_cast<size_t>(n));
  s.S.assign(static_cast<size_t>(n), Vector6d::Zero());
  s.V_B.assign(static_cast<size_t>(n), Vector6d::Zero());
  s.A_B.assign(static_cast<size_t>(n), Vector6d::Zero());
  s.qdot.assign(static_cast<size_t>(n), 0.0);
  s.qddot.assign(static_cast<size_t>(n), 0.0);
  s.X_WB[0] = BasePose(model, q);
  if (nb) {
    s.V_B[0] = v_full.head<6>();
    s.A_B[0] = a_full.head<6>();
  }
  if (with_gravity) {
    s.A_B[0].head<3>() += s.X_WB[0].R.transpose() * Eigen::Vector3d(0, 0, kGravity);
  }
  for (int i = 1; i < n; ++i) {
    const Body& b = model.bodies[static_cast<size_t>(i)];
    const auto k = static_cast<size_t>(i);
    Pose X_J;
    if (b.type == JointType::kPrismatic) {
      X_J.p = b.axis * qb(i);
      s.S[k].head<3>() = b.axis;
    } else {
      X_J.R = Eigen::AngleAxisd(qb(i), b.axis).toRotationMatrix();
      s.S[k].tail<3>() = b.axis;
    }
    s.X_PB[k] = b.X_PJ * X_J;
    s.X_WB[k] = s.X_WB[static_cast<size_t>(b.parent)] * s.X_PB[k];
    s.qdot[k] = v_full(nb + i - 1);
    s.qddot[k] = a_full(nb + i - 1);
    const Matrix6d X_BP = MotionTransform(s.X_PB[k].Inverse());
    const Vector6d vJ = s.S[k] * s.qdot[k];
    s.V_B[k] = X_BP * s.V_B[static_cast<size_t>(b.parent)] + vJ;
    s.A_B[k] = X_BP * s.A_B[static_cast<size_t>(b.parent)] + s.S[k] * s.qddot[k] +
               CrossMotion(s.V_B[k]) * vJ;
  }
  return s;
}

Pose FramePose(const RobotModel& model, const TreeState& state, int frame) {
  const Frame& f = model.frames[static_cast<size_t>(frame)];
  return state.X_WB[static_cast<size_t>(f.body)] * f.X_BF;
}

}  // namespace wbc::codegen::generic
