#pragma once
// NSGA-II (pagmo2) over the decision vectors of ControllerTemplate, one
// generation at a time: after each, the population (decision vectors and
// fitness, bit-exact as hex floats) goes to a checkpoint from which a later
// run resumes as if it had not stopped. Generation g's NSGA-II draws from
// its own seed (the run's seed and g), so the front is a function of the
// seed, the tuning file and the generation count only.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tools/wbc-tune/tuning_file.hpp"

namespace wbc::tune {

class ControllerTemplate;

struct Individual {
  std::vector<double> x, f;
};

struct TuningState {
  uint64_t seed = 0;
  int generation = 0;           ///< generations evolved so far
  uint64_t evaluations = 0;
  std::vector<Individual> population;
  std::vector<double> default_f;  ///< the starting configuration's objectives (empty: not evaluated)
  std::string controller_fingerprint;  ///< ControllerTemplate::BaseFingerprint() of the run
};

/// Objectives of a batch (flat decision vectors in, flat objectives out).
using BatchObjectives = std::function<std::vector<double>(const std::vector<double>& flat_x)>;

struct TunerSettings {
  int generations = 0;  ///< total, counted from generation 0
  std::string checkpoint_path;
  bool quiet = false;
  const std::atomic<bool>* stop = nullptr;  ///< set by SIGINT: finish this generation, checkpoint, return
  std::string stop_file;                    ///< exists: as stop (for mpirun, which does not pass SIGINT on)
};

/// Generation 0: the starting configuration (when the optimizer asks for
/// it) and uniform random vectors, evaluated.
TuningState InitialState(const TuningSpec& spec, const ControllerTemplate& controller, const BatchObjectives& batch);
/// Evolves `state` to settings.generations (or until stopped), writing the
/// checkpoint after every generation. True when it got there.
bool Evolve(const TuningSpec& spec, const ControllerTemplate& controller, const BatchObjectives& batch,
            const TunerSettings& settings, TuningState& state);

void WriteCheckpoint(const std::string& path, const TuningSpec& spec, const TuningState& state);
/// Throws TuningError when the file does not match the tuning file.
TuningState ReadCheckpoint(const std::string& path, const TuningSpec& spec, size_t dimension);

/// Indices of the non-dominated individuals, sorted by the first objective.
std::vector<size_t> ParetoFront(const std::vector<Individual>& population);

}  // namespace wbc::tune
