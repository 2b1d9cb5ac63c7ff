#pragma once
// The tuning file of wbc-tune (schema: docs/tuning.md), as plain data:
// which entries of the controller YAML to learn and over which ranges, the
// training and held-out scenarios, the objectives (weighted sums of per-run
// metrics, averaged over the scenarios) and the NSGA-II settings.
// Host only: yaml-cpp, exceptions; every error reads "file:line: key: problem".
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace wbc::tune {

struct TuningError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ParameterKind {
  kReal,     ///< continuous in [min, max] (log10 space when log_scale)
  kInteger,  ///< integer in [min, max]
  kLevel,    ///< index into `levels`: "off" (enabled: false) or a priority level
};

struct Parameter {
  std::string path;  ///< dotted path into the controller YAML: controller.tasks.com.kp
  ParameterKind kind = ParameterKind::kReal;
  double min = 0.0, max = 0.0;  ///< natural units (not log10)
  bool log_scale = false;
  std::vector<int> levels;      ///< kLevel: -1 = off, else the level
  int line = 0;                 ///< in the tuning file, for messages
};

struct ScenarioRun {
  std::string name;      ///< as given (a name under host_sim/scenarios or a path)
  std::string path;      ///< resolved file
  double duration_s = -1.0;    ///< < 0: the scenario's
  long long seed = -1;
  double push_force_N = -1.0;  ///< scales the first push to this magnitude
  double push_time_s = -1.0;
  double step_length_m = -1.0, step_duration_s = -1.0;  ///< walk: stride and step time
  int steps = -1;                                        ///< walk: number of steps
  /// Teleoperation: a recorded operator motion (wbc-teleop-motion, docs/teleoperation.md)
  /// replayed through the teleop pipeline, as `wbc-sim --motion FILE`; resolved path.
  std::string motion;
  int line = 0;
  std::string Label() const;   ///< name plus the overrides, for reports
};

/// Per-run metrics an objective can weigh (docs/tuning.md defines each).
inline constexpr const char* kMetricNames[] = {"joint_rms",     "com_rms",      "com_max",       "cop_rms",
                                               "dcm_rms",       "dcm_max",      "fall",          "cop_margin",
                                               "qp_failures",   "walk_dcm_rms", "walk_dcm_max",  "steps_missed",
                                               "cop_tracking_rms"};
inline constexpr int kNumMetrics = static_cast<int>(sizeof(kMetricNames) / sizeof(kMetricNames[0]));
int MetricIndex(const std::string& name);  ///< -1 when unknown

struct Objective {
  std::string name;
  std::vector<std::pair<int, double>> terms;  ///< metric index, coefficient
};

struct OptimizerSettings {
  int population = 8;      ///< NSGA-II needs a multiple of 4, at least 8
  int generations = 2;
  uint64_t seed = 1;
  double crossover = 0.9, eta_c = 10.0;
  double mutation = -1.0;  ///< < 0: 1 / number of parameters
  double eta_m = 20.0;
  bool include_default = true;  ///< the hand-tuned configuration is one of the first generation
};

struct TuningSpec {
  std::string file;            ///< the tuning file
  std::string controller_yaml; ///< the configuration to start from (resolved)
  std::string robot_yaml;      ///< robot.yaml (resolved)
  std::vector<Parameter> parameters;
  std::vector<ScenarioRun> training, held_out;
  std::vector<Objective> objectives;
  OptimizerSettings optimizer;
};

/// Relative paths in the file resolve against the file's folder, then
/// `source_dir`; scenario names against source_dir/host_sim/scenarios.
/// Throws TuningError. Does not check the paths against the controller
/// YAML: ControllerTemplate does (it has the tree).
TuningSpec LoadTuningFile(const std::string& path, const std::string& source_dir);

}  // namespace wbc::tune
