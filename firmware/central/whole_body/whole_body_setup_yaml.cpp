#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "control/config/text_file.hpp"
#include "control/output/joint_output_yaml.hpp"
#include "control/wbc/controller_config_yaml.hpp"

namespace wbc::central {
namespace {

/// The optional actuator_feedforward: section (WholeBodyRobotSetup::tau_per_qdd):
///   actuator_feedforward: {force_loop_kp: 8, series_elastic: 1.0, rigid: 1.0}
/// Absent: no feed-forward. Errors name the key.
bool ParseActuatorFeedForward(const std::string& text, WholeBodyRobotSetup<robots::default_robot::Model>& setup,
                              std::string& error) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    error = e.what();
    return false;
  }
  const YAML::Node node = root["actuator_feedforward"];
  if (!node) return true;
  if (!node.IsMap()) {
    error = "actuator_feedforward: expected a map";
    return false;
  }
  double kp = 0.0, sea = 0.0, rigid = 0.0;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    double* target = key == "force_loop_kp" ? &kp : key == "series_elastic" ? &sea : key == "rigid" ? &rigid : nullptr;
    if (target == nullptr) {
      error = "actuator_feedforward." + key + ": unknown key (force_loop_kp, series_elastic, rigid)";
      return false;
    }
    try {
      *target = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      error = "actuator_feedforward." + key + ": expected a number";
      return false;
    }
    if (!std::isfinite(*target) || *target < 0.0 || *target > 1e6) {
      error = "actuator_feedforward." + key + ": must be a finite number >= 0";
      return false;
    }
  }
  setup.tau_per_qdd = ActuatorFeedForward<robots::default_robot::Model>(kp, sea, rigid);
  return true;
}

}  // namespace

bool LoadWholeBodySetup(const std::string& controller_yaml,
                        WholeBodyRobotSetup<robots::default_robot::Model>& setup, std::string& error) {
  using Model = robots::default_robot::Model;
  if (!whole_body::LoadControllerConfig(controller_yaml, whole_body::ModelNamesOf<Model>(), setup.controller,
                                        error)) {
    return false;
  }
  if (!output::LoadJointOutputTable<Model>(controller_yaml, setup.joint_output, error, "joint_output")) {
    error = controller_yaml + ": " + error;
    return false;
  }
  if (!config::ParseTextFile(controller_yaml, error,
                              [&](const std::string& text, std::string& e) { return ParseActuatorFeedForward(text, setup, e); })) {
    return false;
  }
  setup.estimator.dt = setup.controller.dt;
  for (int f = 0; f < Model::kNumFrames; ++f) {
    if (std::string(Model::kFrames[static_cast<std::size_t>(f)].name) == "imu") setup.estimator.imu_frame = f;
  }
  return true;
}

}  // namespace wbc::central
