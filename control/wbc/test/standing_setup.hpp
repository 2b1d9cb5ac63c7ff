#pragma once
// Test fixtures: a standing configuration and a standard controller
// configuration (two sole contacts, CoM, torso orientation, posture, weight
// distribution, hands, regularisation) for any generated model with two sole
// frames. The contact corners come from the caller (the default robot's
// robot.yaml, or the test data of a shared robot).
#include <array>
#include <cstdio>
#include <cstring>

#include <Eigen/Geometry>

#include "control/wbc/whole_body_controller.hpp"

namespace wbc::whole_body::testing {

inline void SetName(char (&dst)[kNameLength], const char* name) {
  std::snprintf(dst, kNameLength, "%s", name);
}

template <class Model>
model::ConfigVector<Model, double> StandingConfiguration(int l_sole, int r_sole,
                                                         const std::array<std::pair<int, double>, 8>& joints = {}) {
  model::ConfigVector<Model, double> q = model::ConfigVector<Model, double>::Zero();
  q(6) = 1.0;  // unit quaternion (x y z w)
  for (const auto& [j, value] : joints) {
    if (j >= 0 && value != 0.0) q(Model::kNq - Model::kNumJoints + j) = value;
  }
  // Lift the base so that the lower sole is on the ground (z = 0).
  static model::Data<Model, double> d;
  model::ForwardKinematics(d, q);
  Eigen::Matrix3d R;
  Eigen::Vector3d pl, pr;
  model::FramePose(d, l_sole, R, pl);
  model::FramePose(d, r_sole, R, pr);
  q(2) -= std::min(pl.z(), pr.z());
  return q;
}

struct StandingTaskIds {
  int com = -1, torso = -1, posture = -1, split = -1, l_hand = -1, r_hand = -1, reg_qdd = -1,
      reg_tau = -1, reg_force = -1, torque_change = -1, l_cop = -1, r_cop = -1, momentum = -1;
};

/// Corners: 4 per sole, in the sole frame.
inline ContactConfig SoleContact(const char* name, int frame, const std::array<std::array<double, 3>, 4>& corners,
                                 ContactModel model) {
  ContactConfig c;
  SetName(c.name, name);
  c.frame = frame;
  c.model = model;
  c.num_corners = 4;
  c.corners = corners;
  c.friction = 0.7;
  c.min_normal_force = 0.0;
  c.max_normal_force = 1500.0;
  c.ramp_time = 0.1;
  c.hard_no_acceleration = true;
  return c;
}

inline TaskConfig MakeTask(const char* name, TaskType type, double weight, double kp = 0.0, double kd = 0.0) {
  TaskConfig t;
  SetName(t.name, name);
  t.type = type;
  t.weight = weight;
  t.kp.fill(kp);
  t.kd.fill(kd);
  return t;
}

/// Tasks at rest when their references are the measured values.
inline ControllerConfig StandingConfig(int l_sole, int r_sole, const std::array<std::array<double, 3>, 4>& l_corners,
                                       const std::array<std::array<double, 3>, 4>& r_corners, int torso_frame,
                                       int l_hand_frame, int r_hand_frame, ContactModel model,
                                       Formulation formulation) {
  ControllerConfig c;
  c.formulation = formulation;
  c.num_contacts = 2;
  c.contacts[0] = SoleContact("l_sole", l_sole, l_corners, model);
  c.contacts[1] = SoleContact("r_sole", r_sole, r_corners, model);
  int n = 0;
  auto add = [&](const TaskConfig& t) { c.tasks[static_cast<std::size_t>(n++)] = t; };
  add(MakeTask("com", TaskType::kCenterOfMass, 100.0, 50.0, 14.0));
  TaskConfig torso = MakeTask("torso", TaskType::kFrameOrientation, 10.0, 50.0, 14.0);
  torso.frame = torso_frame;
  add(torso);
  add(MakeTask("posture", TaskType::kPosture, 0.1, 20.0, 9.0));
  TaskConfig split = MakeTask("split", TaskType::kWeightDistribution, 1e-3);
  split.contact = 0;
  split.contact_b = 1;
  add(split);
  TaskConfig lh = MakeTask("l_hand", TaskType::kFramePosition, 1.0, 40.0, 12.0);
  lh.frame = l_hand_frame;
  lh.enabled = false;
  add(lh);
  TaskConfig rh = MakeTask("r_hand", TaskType::kFramePosition, 1.0, 40.0, 12.0);
  rh.frame = r_hand_frame;
  rh.enabled = false;
  add(rh);
  add(MakeTask("reg_qdd", TaskType::kRegularizeAcceleration, 1e-6));
  add(MakeTask("reg_tau", TaskType::kRegularizeTorque, 1e-9));
  add(MakeTask("reg_force", TaskType::kRegularizeForce, 1e-9));
  TaskConfig dtau = MakeTask("torque_change", TaskType::kTorqueChange, 1e-6);
  dtau.enabled = false;
  add(dtau);
  TaskConfig lcop = MakeTask("l_cop", TaskType::kCop, 1e-3);
  lcop.contact = 0;
  lcop.enabled = false;
  add(lcop);
  TaskConfig rcop = MakeTask("r_cop", TaskType::kCop, 1e-3);
  rcop.contact = 1;
  rcop.enabled = false;
  add(rcop);
  TaskConfig mom = MakeTask("angular_momentum", TaskType::kAngularMomentumRate, 1e-3, 0.0, 1.0);
  mom.enabled = false;
  add(mom);
  c.num_tasks = n;
  return c;
}

template <class Ctrl>
StandingTaskIds FindStandingTasks(const Ctrl& ctrl) {
  StandingTaskIds ids;
  ids.com = ctrl.FindTask("com");
  ids.torso = ctrl.FindTask("torso");
  ids.posture = ctrl.FindTask("posture");
  ids.split = ctrl.FindTask("split");
  ids.l_hand = ctrl.FindTask("l_hand");
  ids.r_hand = ctrl.FindTask("r_hand");
  ids.reg_qdd = ctrl.FindTask("reg_qdd");
  ids.reg_tau = ctrl.FindTask("reg_tau");
  ids.reg_force = ctrl.FindTask("reg_force");
  ids.torque_change = ctrl.FindTask("torque_change");
  ids.l_cop = ctrl.FindTask("l_cop");
  ids.r_cop = ctrl.FindTask("r_cop");
  ids.momentum = ctrl.FindTask("angular_momentum");
  return ids;
}

template <class Model, std::size_t N>
std::array<std::array<double, 3>, 4> CornersOf(const std::array<model::ContactPointData, N>& points, int frame) {
  std::array<std::array<double, 3>, 4> out{};
  std::size_t k = 0;
  for (const auto& p : points) {
    if (p.frame == frame && k < 4) out[k++] = {p.p_FC[0], p.p_FC[1], p.p_FC[2]};
  }
  return out;
}

/// StandingConfig on a model with the default robot's frame names (l_sole,
/// r_sole, torso, l_palm, r_palm), its soles' contact points as corners.
template <class Model>
ControllerConfig DefaultRobotStandingConfig(ContactModel model, Formulation formulation) {
  return StandingConfig(Model::kFrame_l_sole, Model::kFrame_r_sole,
                        CornersOf<Model>(Model::kContactPoints, Model::kFrame_l_sole),
                        CornersOf<Model>(Model::kContactPoints, Model::kFrame_r_sole), Model::kFrame_torso,
                        Model::kFrame_l_palm, Model::kFrame_r_palm, model, formulation);
}

/// The default robot standing with slightly bent knees and its arms down: a
/// regular, statically stable stance (joint indices of the default robot's model).
template <class Model>
model::ConfigVector<Model, double> DefaultRobotStandingQ() {
  return StandingConfiguration<Model>(
      Model::kFrame_l_sole, Model::kFrame_r_sole,
      {{{2, -0.2}, {3, 0.4}, {4, -0.2}, {8, -0.2}, {9, 0.4}, {10, -0.2}, {19, -0.3}, {26, -0.3}}});
}

/// Semi-implicit Euler step of the model's state with the acceleration a
/// (base twist in the base frame, quaternion x y z w).
template <class Model>
void Integrate(model::ConfigVector<Model, double>& q, model::TangentVector<Model, double>& v,
               const model::TangentVector<Model, double>& a, double dt) {
  v += dt * a;
  Eigen::Quaterniond quat(q(6), q(3), q(4), q(5));
  const Eigen::Matrix3d R = quat.toRotationMatrix();
  q.template head<3>() += dt * (R * v.template head<3>());
  const Eigen::Vector3d w = dt * v.template segment<3>(3);
  const double angle = w.norm();
  if (angle > 0) quat = quat * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
  quat.normalize();
  q(3) = quat.x();
  q(4) = quat.y();
  q(5) = quat.z();
  q(6) = quat.w();
  q.template tail<Model::kNumJoints>() += dt * v.template tail<Model::kNumJoints>();
}

}  // namespace wbc::whole_body::testing
