#pragma once
// The default robot's whole configuration as the central controller uses
// it: the CAN layout (robot.yaml `can:`) and the whole-body pipeline's setup
// (controller.yaml, robot.yaml `sim.standing_posture`). A host build reads it
// from the YAML files (default_robot_config_yaml.hpp); every build also has
// it built in, as the configuration image generated from those files
// (boards/default_robot/generated/default_robot_config_image.cpp, written by
// wbc-config-gen, checked in; docs/configuration.md), which the cross builds
// use since they have no YAML reader.
#include <array>
#include <memory>
#include <string>

#include "boards/default_robot/generated/default_robot_model.hpp"
#include "firmware/central/robot_controller.hpp"
#include "firmware/central/whole_body/whole_body_robot_controller.hpp"
#include "firmware/protocol/can_config.hpp"

namespace wbc::central {

struct DefaultRobotConfig {
  using Model = robots::default_robot::Model;
  protocol::CanConfig can;
  WholeBodyRobotSetup<Model> whole_body;
};

/// The built-in configuration (the checked-in image). False with the
/// image's problem (a stale image after a config struct changed: regenerate).
bool LoadBuiltInConfig(DefaultRobotConfig& config, const char*& error);

/// The same from an image file on the board (`wbc-config-gen --binary`):
/// a lab changes a gain without rebuilding the firmware. False with
/// "path: problem" (cannot open, over 16 MiB, or the image's refusal).
bool LoadConfigImageFile(const std::string& path, DefaultRobotConfig& config, std::string& error);

/// Model joint k -> its flat CAN index (bus order, then position on the bus:
/// CentralCycle::JointIndex); false with the joint no bus carries.
bool CanIndexOfModelJoints(const protocol::CanConfig& can,
                           std::array<int, DefaultRobotConfig::Model::kNumJoints>& can_index, std::string& error);

/// The whole-body pipeline from `config`, allocated here (before the loop);
/// null with `error` when the buses lack a joint or the controller refuses its setup.
std::unique_ptr<WholeBodyRobotController<DefaultRobotConfig::Model>> MakeWholeBodyController(
    const DefaultRobotConfig& config, std::string& error);

}  // namespace wbc::central
