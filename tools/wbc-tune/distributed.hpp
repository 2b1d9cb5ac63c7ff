#pragma once
// Batch evaluation over MPI ranks (Open MPI; the same binary under
// `mpirun -np N` or srun). Rank 0 runs NSGA-II; for each batch it
// broadcasts the decision vectors, every rank evaluates the individuals
// i with i % size == rank on its own cores (Evaluator, forked workers), and
// a sum-reduction returns the metrics to rank 0 (each slot is written by
// exactly one rank, the others add +0.0, so the values arrive bit-exact).
// Without MPI (not launched by mpirun, or built without it) it is one rank.
#include <functional>
#include <vector>

#include "tools/wbc-tune/evaluator.hpp"

namespace wbc::tune {

class Distributed {
 public:
  /// Initialises MPI when the process was launched by mpirun/srun.
  Distributed(int* argc, char*** argv);
  ~Distributed();
  int Rank() const { return rank_; }
  int Size() const { return size_; }
  bool UsesMpi() const { return mpi_; }
  /// Rank 0: the metrics of all decision vectors (as Evaluator::BatchMetrics).
  std::vector<double> BatchMetrics(const Evaluator& evaluator, const std::vector<double>& flat_x, ScenarioSet set);
  /// Ranks > 0: evaluate what rank 0 broadcasts until it calls Stop().
  void Serve(const Evaluator& evaluator);
  /// Rank 0: releases the serving ranks.
  void Stop();
  /// Rank 0 tells the others whether setup succeeded (they wait for it);
  /// false on the others when rank 0 failed.
  bool AgreeSetup(bool ok);

 private:
  std::vector<double> Share(const Evaluator& evaluator, const std::vector<double>& flat_x, ScenarioSet set);
  bool mpi_ = false;
  bool stopped_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace wbc::tune
