#pragma once
// One headless simulator run of a candidate controller configuration, and
// the metrics an objective can weigh (docs/tuning.md). The only translation
// unit of wbc-tune that includes the simulator (the generated model).
#include <array>
#include <memory>
#include <string>

#include "tools/wbc-tune/tuning_file.hpp"

namespace wbc::tune {

using Metrics = std::array<double, kNumMetrics>;  ///< indexed as kMetricNames

/// The robot model, CAN layout and simulator settings, loaded once (before
/// the evaluation workers fork, so they share it).
class RobotContext {
 public:
  RobotContext(const std::string& robot_yaml);
  ~RobotContext();
  RobotContext(const RobotContext&) = delete;
  RobotContext& operator=(const RobotContext&) = delete;
  struct Data;
  const Data& data() const { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

/// Checks that `run` loads as a scenario (throws TuningError with its line).
void CheckScenario(const TuningSpec& spec, const ScenarioRun& run);

/// Runs `run` with the controller configuration in `controller_yaml_path`
/// (stops at a fall). Throws std::runtime_error when the configuration or
/// the controller is refused.
Metrics RunScenario(const RobotContext& robot, const ScenarioRun& run, const std::string& controller_yaml_path);

}  // namespace wbc::tune
