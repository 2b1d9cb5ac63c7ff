#pragma once
// Host-only loader of the output stage's per-joint table from a YAML section
// (yaml-cpp). Schema (the section name is the caller's; `joint_output` by default):
//
//   joint_output:
//     defaults: {mode: impedance, stiffness: 50, damping: 2, leak_rate: 0,
//                velocity_scale: 1, safe_damping: 1}
//     joints:                          # any subset; overrides the defaults
//       l_knee_pitch: {mode: torque, damping: 4, leak_rate: 75}
//
// mode: disabled | damping | impedance | torque. Units: stiffness N m/rad,
// damping and safe_damping N m s/rad, leak_rate 1/s (Hopkins (22) alpha),
// velocity_scale gamma in [0, 1] (Hopkins (23)). Limits stay those of the
// table passed in (the generated model's, MakeJointOutputTable). Unknown keys,
// unknown joints, bad modes and out-of-range values are errors naming the
// joint and key; on error the table is left unchanged.
#include <span>
#include <string>

#include "control/output/joint_setpoints.hpp"

namespace wbc::output {

/// Parses `section` of the YAML text into table (indexed like joint_names).
bool ParseJointOutputYaml(const std::string& yaml_text, const std::string& section,
                          std::span<const char* const> joint_names, std::span<JointOutputConfig> table,
                          std::string& error);

/// The same from a file.
bool LoadJointOutputYaml(const std::string& path, const std::string& section,
                         std::span<const char* const> joint_names, std::span<JointOutputConfig> table,
                         std::string& error);

/// For a generated model: the model's limits, then the YAML's gains.
template <class Model>
bool LoadJointOutputTable(const std::string& path, JointOutputTable<Model::kNumJoints>& table,
                          std::string& error, const std::string& section = "joint_output") {
  std::array<const char*, Model::kNumJoints> names{};
  for (int j = 0; j < Model::kNumJoints; ++j) {
    names[static_cast<std::size_t>(j)] = Model::kJoints[static_cast<std::size_t>(j)].name;
  }
  JointOutputTable<Model::kNumJoints> loaded = MakeJointOutputTable<Model>(JointOutputConfig{});
  if (!LoadJointOutputYaml(path, section, names, loaded, error)) return false;
  table = loaded;
  return true;
}

}  // namespace wbc::output
