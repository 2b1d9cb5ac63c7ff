#include "firmware/central/default_robot_config_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <exception>

#include "control/config/text_file.hpp"
#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"
#include "firmware/protocol/can_config_yaml.hpp"

namespace wbc::central {
namespace {

/// robot.yaml's sim.standing_posture: {joint: rad}, model joint order.
bool ParsePosture(const std::string& text, std::array<double, DefaultRobotConfig::Model::kNumJoints>& posture,
                  std::string& error) {
  using Model = DefaultRobotConfig::Model;
  try {
    const YAML::Node root = YAML::Load(text);
    const YAML::Node sim = root["sim"];
    const YAML::Node node = sim ? sim["standing_posture"] : YAML::Node();
    if (!node) return true;
    if (!node.IsMap()) {
      error = "sim.standing_posture: expected a map of joint: rad";
      return false;
    }
    for (const auto& kv : node) {
      const std::string name = kv.first.as<std::string>();
      int k = 0;
      while (k < Model::kNumJoints && name != Model::kJoints[static_cast<std::size_t>(k)].name) ++k;
      if (k == Model::kNumJoints) {
        error = "sim.standing_posture: no joint '" + name + "'";
        return false;
      }
      posture[static_cast<std::size_t>(k)] = kv.second.as<double>();
    }
  } catch (const std::exception& e) {
    error = std::string("sim.standing_posture: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace

bool LoadDefaultRobotConfig(const std::string& robot_yaml, const std::string& controller_yaml,
                            DefaultRobotConfig& config, std::string& error) {
  if (!protocol::LoadCanConfig(robot_yaml, config.can, error)) return false;  // validates too
  if (!LoadWholeBodySetup(controller_yaml, config.whole_body, error)) return false;
  return config::ParseTextFile(robot_yaml, error, [&](const std::string& text, std::string& e) {
    return ParsePosture(text, config.whole_body.posture_rad, e);
  });
}

}  // namespace wbc::central
