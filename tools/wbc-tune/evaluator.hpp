#pragma once
// Evaluation of candidate configurations on one machine: every evaluation
// runs in its own forked process (the simulator's ODE world has global
// state, and a crash or a refused configuration must not take the tuner
// down), up to `jobs` at a time. An evaluation's metrics depend only on its
// decision vector and the scenarios (seeds included), never on which worker
// or rank ran it.
#include <functional>
#include <string>
#include <vector>

#include "tools/wbc-tune/controller_template.hpp"
#include "tools/wbc-tune/scenario_run.hpp"
#include "tools/wbc-tune/tuning_file.hpp"

namespace wbc::tune {

enum class ScenarioSet { kTraining = 0, kHeldOut = 1 };

/// Runs fn(i) for i in [0, n) in forked children, at most `jobs` at once;
/// each returns `result_size` doubles. A child that dies, or returns
/// nothing, gives NaNs (its stderr says why).
std::vector<std::vector<double>> ForkMap(int jobs, size_t n, size_t result_size,
                                         const std::function<std::vector<double>(size_t)>& fn);

class Evaluator {
 public:
  Evaluator(const TuningSpec& spec, const ControllerTemplate& controller, const RobotContext& robot,
            std::string scratch_dir, int jobs);
  const std::vector<ScenarioRun>& Runs(ScenarioSet set) const {
    return set == ScenarioSet::kTraining ? spec_.training : spec_.held_out;
  }
  /// Metrics of each decision vector (flat, dimension() each) on each run of
  /// `set`: n * runs * kNumMetrics doubles, x-major then run then metric.
  std::vector<double> BatchMetrics(const std::vector<double>& flat_x, ScenarioSet set) const;
  /// The objectives from one decision vector's metrics on `set`: mean over
  /// the runs of the objective's weighted sum. A failed evaluation (NaN)
  /// scores kFailedScore on every objective.
  std::vector<double> Objectives(const double* metrics, ScenarioSet set) const;
  /// Objective `o` of one run's metrics.
  double ObjectiveOfRun(size_t o, const double* run_metrics) const;
  size_t Dimension() const { return controller_.Dimension(); }
  static constexpr double kFailedScore = 1e6;

 private:
  const TuningSpec& spec_;
  const ControllerTemplate& controller_;
  const RobotContext& robot_;
  std::string scratch_dir_;
  int jobs_;
};

}  // namespace wbc::tune
