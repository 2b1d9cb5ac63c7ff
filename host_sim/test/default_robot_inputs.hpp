#pragma once
// What every simulator test starts from: the default robot's model, CAN
// configuration and simulator settings, read once from boards/default_robot/,
// and its scenario files by name.
#include <gtest/gtest.h>

#include <string>

#include "firmware/protocol/can_config_yaml.hpp"
#include "host_sim/simulation.hpp"

namespace wbc::sim::testing {

inline const std::string kSourceDir = WBC_SOURCE_DIR;
inline const std::string kDefaultRobotDir = kSourceDir + "/boards/default_robot/";

struct DefaultRobotInputs {
  DefaultRobotInputs() {
    model = LoadRobotModel(kDefaultRobotDir + "default_robot.urdf", kDefaultRobotDir + "robot.yaml");
    std::string error;
    EXPECT_TRUE(protocol::LoadCanConfig(kDefaultRobotDir + "robot.yaml", can, error)) << error;
    settings = LoadSimSettings(kDefaultRobotDir + "robot.yaml");
  }
  codegen::RobotModel model;
  protocol::CanConfig can;
  SimSettings settings;
};

/// Parsed once per test binary.
inline const DefaultRobotInputs& DefaultRobot() {
  static const DefaultRobotInputs inputs;
  return inputs;
}

/// host_sim/scenarios/<name>.yaml with its duration replaced.
inline Scenario NamedScenario(const std::string& name, double duration_s) {
  Scenario s = LoadScenario(kSourceDir + "/host_sim/scenarios/" + name + ".yaml");
  s.duration_s = duration_s;
  return s;
}

}  // namespace wbc::sim::testing
