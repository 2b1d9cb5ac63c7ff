#pragma once
// URDF as written: links, joints, inertials, collision primitives, limits,
// mimic relations, each with the line it came from. No tree is built here
// (robot_model.hpp does that); this layer only reads and checks what each
// element says on its own. Foreign elements (<gazebo>, <transmission>,
// <mujoco>, <drake:...>, <sensor>, unknown joint children) are ignored.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace wbc::codegen {

/// A rigid placement: X_AB maps coordinates in B to coordinates in A,
/// p_A = R_AB p_B + p_AB.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Pose operator*(const Pose& other) const { return {R * other.R, R * other.p + p}; }
  Pose Inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
};

/// URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z.
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy);

enum class ShapeKind { kBox, kCylinder, kSphere };

/// A collision primitive kept for the simulator. size: box (x, y, z) full
/// lengths; cylinder (radius, length, 0) along z; sphere (radius, 0, 0).
struct Shape {
  ShapeKind kind = ShapeKind::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Pose X_LS;  // shape in its link frame
};

struct UrdfInertial {
  bool present = false;
  double mass = 0.0;
  Eigen::Vector3d p_LCm = Eigen::Vector3d::Zero();  // centre of mass in the link frame
  Eigen::Matrix3d I_Cm_L = Eigen::Matrix3d::Zero();  // about the CoM, link-frame axes
  int line = 0;
};

struct UrdfLink {
  std::string name;
  int line = 0;
  UrdfInertial inertial;
  std::vector<Shape> collisions;
};

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed, kFloating };

struct UrdfJoint {
  std::string name;
  int line = 0;
  JointType type = JointType::kFixed;
  std::string parent;
  std::string child;
  Pose X_PJ;  // joint (= child link) frame in the parent link frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, joint frame
  bool has_limit = false;
  double lower = 0.0, upper = 0.0, velocity = 0.0, effort = 0.0;
  bool has_mimic = false;
  std::string mimic_joint;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
};

struct UrdfRobot {
  std::string name;
  std::string file;  // for error messages
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
};

/// Reads a URDF file. Throws ModelError naming file, line and element.
UrdfRobot ParseUrdfFile(const std::string& path);
/// The same from text; file_name only labels the errors.
UrdfRobot ParseUrdfString(const std::string& text, const std::string& file_name);

}  // namespace wbc::codegen
