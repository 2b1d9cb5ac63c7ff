#include "codegen/generic/coordinates.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "codegen/generic/spatial.hpp"

namespace wbc::codegen::generic {

Pose BasePose(const RobotModel& model, const Eigen::VectorXd& q) {
  Pose X;
  if (model.floating_base) {
    X.p = q.head<3>();
    X.R = Eigen::Quaterniond(q(6), q(3), q(4), q(5)).toRotationMatrix();
  }
  return X;
}

Eigen::VectorXd BodyJointPositions(const RobotModel& model, const Eigen::VectorXd& q) {
  Eigen::VectorXd qb = Eigen::VectorXd::Zero(model.num_bodies());
  const int base_q = model.floating_base ? 7 : 0;
  for (int b = 1; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[static_cast<size_t>(b)];
    qb(b) = body.multiplier * q(base_q + body.joint_index) + body.offset;
  }
  return qb;
}

Eigen::MatrixXd ExpansionMatrix(const RobotModel& model) {
  const int nb = model.base_dofs();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nb + model.num_bodies() - 1, model.nv());
  G.topLeftCorner(nb, nb).setIdentity();
  for (int b = 1; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[static_cast<size_t>(b)];
    G(nb + b - 1, nb + body.joint_index) = body.multiplier;
  }
  return G;
}

Eigen::VectorXd Integrate(const RobotModel& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v, double dt) {
  Eigen::VectorXd out = q;
  int qi = 0, vi = 0;
  if (model.floating_base) {
    // exp of the body twist: X_WB(t) = X_WB(0) exp(V dt).
    const Pose X = BasePose(model, q);
    const Eigen::Vector3d w = v.segment<3>(3) * dt, u = v.head<3>() * dt;
    const double t = w.norm();
    Eigen::Matrix3d R = Eigen::AngleAxisd(t, t > 0 ? (w / t).eval() : Eigen::Vector3d::UnitZ())
                            .toRotationMatrix();
    Eigen::Matrix3d Vm = Eigen::Matrix3d::Identity();
    if (t > 1e-12) {
      const Eigen::Matrix3d W = Hat(w);
      Vm += (1 - std::cos(t)) / (t * t) * W + (t - std::sin(t)) / (t * t * t) * W * W;
    }
    out.head<3>() = X.p + X.R * (Vm * u);
    const Eigen::Quaterniond quat(X.R * R);
    out(3) = quat.x();
    out(4) = quat.y();
    out(5) = quat.z();
    out(6) = quat.w();
    qi = 7;
    vi = 6;
  }
  out.tail(model.num_joints()) = q.tail(model.num_joints()) + v.tail(model.num_joints()) * dt;
  (void)qi;
  (void)vi;
  return out;
}

Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q(model.nq());
  int k = 0;
  if (model.floating_base) {
    q.head<3>() << u(rng), u(rng), 0.5 + u(rng);
    Eigen::Vector4d quat(u(rng), u(rng), u(rng), u(rng));
    q.segment<4>(3) = quat.normalized();
    k = 7;
  }
  for (int j = 0; j < model.num_joints(); ++j) {
    const Body& b = model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(j)])];
    double lo = -M_PI, hi = M_PI;
    if (b.has_position_limit && b.upper > b.lower) {
      lo = b.lower;
      hi = b.upper;
    }
    q(k + j) = lo + (hi - lo) * 0.5 * (u(rng) + 1.0);
  }
  return q;
}

Eigen::VectorXd RandomVelocity(const RobotModel& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(model.nv());
  for (int i = 0; i < model.nv(); ++i) v(i) = u(rng);
  return v;
}

}  // namespace wbc::codegen::generic
