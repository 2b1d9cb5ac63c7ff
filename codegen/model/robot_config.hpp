#pragma once
// The robot configuration file (YAML): what the URDF does not say. Schema in
// docs/readme-codegen.md ("robot.yaml"). Sections owned by other parts of the
// project (kForeignSections: the CAN mapping, loop rates) are accepted and
// skipped here, so those parts can grow the file without touching this
// parser; any other unknown key is an error naming file and line.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "codegen/model/urdf.hpp"

namespace wbc::codegen {

/// Top-level sections read by other tools, ignored by the generator.
inline constexpr const char* kForeignSections[] = {"can", "rates", "sim", "controller"};

struct FrameSpec {
  std::string name;
  std::string link;  // a URDF link, fixed children included
  std::string role;  // sole | hand | torso | head | imu | other
  Pose X_LF;         // the frame in its link
  std::vector<Eigen::Vector3d> contact_points;  // in the frame; soles need >= 3
  int line = 0;
};

struct ActuatorSpec {
  std::string joint;
  double gear_ratio = 1.0;
  double rotor_inertia = 0.0;     // kg m^2 at the rotor
  double spring_stiffness = 0.0;  // N m/rad of a series-elastic spring; 0 = rigid
  bool has_torque_limit = false;  // overrides the URDF effort limit when set
  double torque_limit = 0.0;
  int line = 0;
};

struct JointGroup {
  std::string name;
  std::vector<std::string> joints;
  int line = 0;
};

struct RobotConfig {
  std::string file;
  std::string robot;      // informative name
  std::string base_link;  // empty: the URDF root
  bool floating_base = true;
  int base_line = 0;
  std::vector<FrameSpec> frames;
  std::vector<JointGroup> joint_groups;
  std::vector<ActuatorSpec> actuators;
};

/// Parses and checks the file on its own (names are checked against the URDF
/// by BuildRobotModel). Throws ModelError.
RobotConfig ParseRobotConfigFile(const std::string& path);
RobotConfig ParseRobotConfigString(const std::string& text, const std::string& file_name);

/// The part of a configuration file the generator reads, in a canonical
/// form (foreign sections dropped, YAML re-emitted): what the generated
/// model's input hash covers, so that editing the CAN mapping does not make
/// a checked-in model stale.
std::string GeneratorRelevantText(const std::string& text);

}  // namespace wbc::codegen
