#include "firmware/central/central_main_whole_body.hpp"

#include <yaml-cpp/yaml.h>

#include <exception>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "firmware/central/whole_body/whole_body_setup_yaml.hpp"

namespace wbc::central {

std::unique_ptr<RobotController> MakeWholeBodyController(const protocol::CanConfig& can, const std::string& robot_yaml,
                                                         const std::string& controller_yaml, std::string& error) {
  using Model = robots::default_robot::Model;
  WholeBodyRobotSetup<Model> setup;
  if (!LoadWholeBodySetup(controller_yaml, setup, error)) return nullptr;
  // Model joint -> flat CAN index (bus order, then position on the bus: CentralCycle::JointIndex).
  std::array<int, Model::kNumJoints> can_index{};
  for (int k = 0; k < Model::kNumJoints; ++k) {
    const std::string name = Model::kJoints[static_cast<size_t>(k)].name;
    int flat = 0, found = -1;
    for (const protocol::CanBusConfig& bus : can.buses) {
      for (const protocol::JointCanEntry& joint : bus.joints) {
        if (joint.name == name) found = flat;
        ++flat;
      }
    }
    if (found < 0) {
      error = robot_yaml + ": joint " + name + " of the robot model is on no CAN bus";
      return nullptr;
    }
    can_index[static_cast<size_t>(k)] = found;
  }
  try {
    const YAML::Node posture = YAML::LoadFile(robot_yaml)["sim"]["standing_posture"];
    if (posture && posture.IsMap()) {
      for (const auto& kv : posture) {
        const std::string name = kv.first.as<std::string>();
        int k = 0;
        while (k < Model::kNumJoints && name != Model::kJoints[static_cast<size_t>(k)].name) ++k;
        if (k == Model::kNumJoints) {
          error = robot_yaml + ": sim.standing_posture: no joint '" + name + "'";
          return nullptr;
        }
        setup.posture_rad[static_cast<size_t>(k)] = kv.second.as<double>();
      }
    }
  } catch (const std::exception& e) {
    error = robot_yaml + ": " + e.what();
    return nullptr;
  }
  auto controller = std::make_unique<WholeBodyRobotController<Model>>(setup, can_index);
  if (!controller->ConfigOk()) {
    error = controller_yaml + ": " + controller->ConfigError();
    return nullptr;
  }
  return controller;
}

}  // namespace wbc::central
