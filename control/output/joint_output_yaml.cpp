#include "control/output/joint_output_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <vector>

#include "control/config/text_file.hpp"

namespace wbc::output {

namespace {

bool ParseMode(const std::string& text, hal::JointMode& mode) {
  if (text == "disabled") mode = hal::JointMode::kDisabled;
  else if (text == "damping") mode = hal::JointMode::kDamping;
  else if (text == "impedance") mode = hal::JointMode::kImpedance;
  else if (text == "torque") mode = hal::JointMode::kTorque;
  else return false;
  return true;
}

/// Applies the keys of one map onto c; `where` names it in errors.
bool ApplyEntry(const YAML::Node& node, const std::string& where, JointOutputConfig& c, std::string& error) {
  if (!node.IsMap()) {
    error = where + ": expected a map";
    return false;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string at = where + "." + key;
    try {
      if (key == "mode") {
        if (!ParseMode(kv.second.as<std::string>(), c.mode)) {
          error = at + ": mode must be disabled, damping, impedance or torque";
          return false;
        }
      } else if (key == "stiffness") {
        c.stiffness_Nm_per_rad = kv.second.as<double>();
      } else if (key == "damping") {
        c.damping_Nms_per_rad = kv.second.as<double>();
      } else if (key == "leak_rate") {
        c.leak_rate_per_s = kv.second.as<double>();
      } else if (key == "velocity_scale") {
        c.velocity_setpoint_scale = kv.second.as<double>();
      } else if (key == "safe_damping") {
        c.safe_damping_Nms_per_rad = kv.second.as<double>();
      } else {
        error = at + ": unknown key (mode, stiffness, damping, leak_rate, velocity_scale, safe_damping)";
        return false;
      }
    } catch (const YAML::Exception& e) {
      error = at + ": " + e.what();
      return false;
    }
  }
  if (!IsValid(c)) {
    error = where + ": values out of range (gains and leak_rate >= 0, velocity_scale in [0, 1], finite)";
    return false;
  }
  return true;
}

bool ParseImpl(const std::string& yaml_text, const std::string& section,
               std::span<const char* const> joint_names, std::span<JointOutputConfig> table,
               std::string& error) {
  if (joint_names.size() != table.size()) {
    error = "joint_names and table differ in size";
    return false;
  }
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    error = "YAML: " + std::string(e.what());
    return false;
  }
  const YAML::Node sec = root[section];
  if (!sec || !sec.IsMap()) {
    error = "no top-level `" + section + ":` section";
    return false;
  }
  for (const auto& kv : sec) {
    const std::string key = kv.first.as<std::string>();
    if (key != "defaults" && key != "joints") {
      error = section + "." + key + ": unknown key (defaults, joints)";
      return false;
    }
  }
  std::vector<JointOutputConfig> result(table.begin(), table.end());
  if (const YAML::Node defaults = sec["defaults"]) {
    for (std::size_t j = 0; j < result.size(); ++j) {
      JointOutputConfig c = result[j];
      if (!ApplyEntry(defaults, section + ".defaults", c, error)) return false;
      result[j] = c;
    }
  }
  if (const YAML::Node joints = sec["joints"]) {
    if (!joints.IsMap()) {
      error = section + ".joints: expected a map of joint names";
      return false;
    }
    for (const auto& kv : joints) {
      const std::string name = kv.first.as<std::string>();
      std::size_t index = joint_names.size();
      for (std::size_t j = 0; j < joint_names.size(); ++j) {
        if (name == joint_names[j]) index = j;
      }
      if (index == joint_names.size()) {
        error = section + ".joints." + name + ": no such joint in the model";
        return false;
      }
      if (!ApplyEntry(kv.second, section + ".joints." + name, result[index], error)) return false;
    }
  }
  std::copy(result.begin(), result.end(), table.begin());
  return true;
}

}  // namespace

bool ParseJointOutputYaml(const std::string& yaml_text, const std::string& section,
                          std::span<const char* const> joint_names, std::span<JointOutputConfig> table,
                          std::string& error) {
  // yaml-cpp reports malformed nodes (a sequence as a key, ...) by throwing;
  // none of it escapes this host-only loader.
  try {
    return ParseImpl(yaml_text, section, joint_names, table, error);
  } catch (const YAML::Exception& e) {
    error = "YAML: " + std::string(e.what());
    return false;
  }
}

bool LoadJointOutputYaml(const std::string& path, const std::string& section,
                         std::span<const char* const> joint_names, std::span<JointOutputConfig> table,
                         std::string& error) {
  return wbc::config::ParseTextFile(path, error, [&](const std::string& text, std::string& e) {
    return ParseJointOutputYaml(text, section, joint_names, table, e);
  });
}

}  // namespace wbc::output
