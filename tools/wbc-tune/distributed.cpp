#include "tools/wbc-tune/distributed.hpp"

#include <cstdio>
#include <cstdlib>

#ifdef WBC_TUNE_HAS_MPI
// The C API only: the deprecated C++ bindings need their own library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace wbc::tune {
namespace {

bool LaunchedByMpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

}  // namespace

Distributed::Distributed(int* argc, char*** argv) {
#ifdef WBC_TUNE_HAS_MPI
  if (!LaunchedByMpi()) return;
  // The evaluations fork workers that never touch MPI; Open MPI's warning
  // about fork() is for children that do.
  setenv("OMPI_MCA_mpi_warn_on_fork", "0", 0);
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
#else
  (void)argc;
  (void)argv;
  if (LaunchedByMpi()) {
    std::fprintf(stderr, "wbc-tune: launched by mpirun, but built without MPI (apt-get install libopenmpi-dev)\n");
    std::exit(1);
  }
#endif
}

Distributed::~Distributed() {
#ifdef WBC_TUNE_HAS_MPI
  if (mpi_) {
    if (rank_ == 0 && !stopped_) Stop();
    MPI_Finalize();
  }
#endif
}

bool Distributed::AgreeSetup(bool ok) {
#ifdef WBC_TUNE_HAS_MPI
  if (!mpi_) return ok;
  // Every rank's verdict: one failed rank stops them all (none waits forever).
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (all == 0) stopped_ = true;
  if (all == 0 && ok && rank_ == 0) std::fprintf(stderr, "wbc-tune: another rank failed to set up (its stderr says why)\n");
  return all != 0;
#else
  return ok;
#endif
}

std::vector<double> Distributed::Share(const Evaluator& evaluator, const std::vector<double>& flat_x, ScenarioSet set) {
  const size_t dim = evaluator.Dimension();
  const size_t n = flat_x.size() / dim;
  const size_t per_x = evaluator.Runs(set).size() * kNumMetrics;
  std::vector<double> mine;
  std::vector<size_t> owned;
  for (size_t i = static_cast<size_t>(rank_); i < n; i += static_cast<size_t>(size_)) {
    owned.push_back(i);
    mine.insert(mine.end(), flat_x.begin() + static_cast<long>(i * dim), flat_x.begin() + static_cast<long>((i + 1) * dim));
  }
  const std::vector<double> local = mine.empty() ? std::vector<double>{} : evaluator.BatchMetrics(mine, set);
  std::vector<double> all(n * per_x, 0.0);
  for (size_t k = 0; k < owned.size(); ++k) {
    for (size_t j = 0; j < per_x; ++j) all[owned[k] * per_x + j] = local[k * per_x + j];
  }
  return all;
}

std::vector<double> Distributed::BatchMetrics(const Evaluator& evaluator, const std::vector<double>& flat_x,
                                              ScenarioSet set) {
  if (!mpi_) return evaluator.BatchMetrics(flat_x, set);
#ifdef WBC_TUNE_HAS_MPI
  long long header[2] = {static_cast<long long>(flat_x.size()), static_cast<long long>(set)};
  MPI_Bcast(header, 2, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<double> x = flat_x;
  MPI_Bcast(x.data(), static_cast<int>(x.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::vector<double> all = Share(evaluator, x, set);
  std::vector<double> sum(all.size(), 0.0);
  MPI_Reduce(all.data(), sum.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  return sum;
#else
  return {};
#endif
}

void Distributed::Serve(const Evaluator& evaluator) {
#ifdef WBC_TUNE_HAS_MPI
  if (!mpi_ || rank_ == 0) return;
  for (;;) {
    long long header[2] = {0, 0};
    MPI_Bcast(header, 2, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    if (header[0] < 0) return;
    std::vector<double> x(static_cast<size_t>(header[0]));
    MPI_Bcast(x.data(), static_cast<int>(x.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::vector<double> all = Share(evaluator, x, static_cast<ScenarioSet>(header[1]));
    MPI_Reduce(all.data(), nullptr, static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  }
#else
  (void)evaluator;
#endif
}

void Distributed::Stop() {
#ifdef WBC_TUNE_HAS_MPI
  if (!mpi_ || rank_ != 0 || stopped_) return;
  long long header[2] = {-1, 0};
  MPI_Bcast(header, 2, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
#endif
  stopped_ = true;
}

}  // namespace wbc::tune
