#pragma once
// Host builds: the default robot's configuration (default_robot_config.hpp)
// from its files, with the project's loaders: robot.yaml's `can:` section
// (protocol::LoadCanConfig) and `sim.standing_posture`, controller.yaml
// (LoadWholeBodySetup). wbc-central --config/--controller-config reads
// them; wbc-config-gen writes what this reads as the built-in image.
#include <string>

#include "firmware/central/default_robot_config.hpp"

namespace wbc::central {

/// False with "file: key: problem". Joints robot.yaml's standing posture
/// does not name stand at 0.
bool LoadDefaultRobotConfig(const std::string& robot_yaml, const std::string& controller_yaml,
                            DefaultRobotConfig& config, std::string& error);

}  // namespace wbc::central
