#pragma once
// The kinematic tree the algorithms and the generator work on, built from a
// parsed URDF and an optional robot configuration:
//  - fixed joints are merged: a link hanging on a fixed joint becomes part of
//    its parent body (mass, CoM and inertia combined), and stays as a named
//    frame;
//  - bodies are numbered in depth-first preorder from the root, children in
//    the order of their joints in the URDF, so parent(i) < i; body 0 is the
//    base (floating by default);
//  - every non-root body has one 1-DoF joint (revolute, continuous or
//    prismatic). Mimic joints stay in the tree (the "expanded" tree) but get
//    no coordinate of their own: q_i = multiplier * q_master + offset.
// Conventions: codegen/CONVENTIONS.md.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "codegen/model/robot_config.hpp"
#include "codegen/model/urdf.hpp"

namespace wbc::codegen {

struct Body {
  std::string name;  // the URDF link that starts the body
  int parent = -1;   // body index; -1 for the base
  int line = 0;      // URDF line of the link
  // The joint from the parent (unused for the base).
  std::string joint_name;
  int joint_line = 0;
  JointType type = JointType::kFixed;
  Pose X_PJ;  // joint frame (= body frame at q = 0) in the parent body frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0, upper = 0.0, velocity_limit = 0.0, effort_limit = 0.0;
  bool has_position_limit = false;
  // Coordinate: independent joint index (the master's for a mimic joint).
  int joint_index = -1;
  bool is_mimic = false;
  double multiplier = 1.0, offset = 0.0;
  // Inertia, merged fixed children included, in the body frame.
  double mass = 0.0;
  Eigen::Vector3d p_BCm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_Cm_B = Eigen::Matrix3d::Zero();  // about the CoM
  std::vector<Shape> collisions;                     // in the body frame
};

struct Frame {
  std::string name;
  int body = 0;
  Pose X_BF;
  std::string role;  // from the configuration; "link" for a URDF link
  std::vector<Eigen::Vector3d> contact_points;
  bool from_config = false;
};

struct Actuator {
  double gear_ratio = 1.0;
  double rotor_inertia = 0.0;
  double spring_stiffness = 0.0;
  double torque_limit = 0.0;  // the configuration's, else the URDF effort limit
};

struct RobotModel {
  std::string name;
  std::string urdf_file;
  std::string config_file;
  bool floating_base = true;
  std::vector<Body> bodies;        // preorder, bodies[0] = base
  std::vector<int> joint_bodies;   // independent joint index -> its body
  std::vector<Actuator> actuators; // per independent joint
  std::vector<Frame> frames;       // every URDF link, then the configuration's frames
  std::vector<JointGroup> joint_groups;

  int num_joints() const { return static_cast<int>(joint_bodies.size()); }
  int nq() const { return (floating_base ? 7 : 0) + num_joints(); }
  int nv() const { return (floating_base ? 6 : 0) + num_joints(); }
  int base_dofs() const { return floating_base ? 6 : 0; }
  int num_bodies() const { return static_cast<int>(bodies.size()); }
  double total_mass() const;
  /// -1 when absent.
  int FindFrame(const std::string& frame_name) const;
  int FindBody(const std::string& body_name) const;
  /// The frames a controller asks for: the configuration's, else every body.
  std::vector<int> NamedFrames() const;
};

/// Builds the tree; config may be null (floating base, all links as frames).
/// Throws ModelError naming the URDF (or configuration) file, line, element.
RobotModel BuildRobotModel(const UrdfRobot& urdf, const RobotConfig* config);

}  // namespace wbc::codegen
