// Speed of the dual active-set solver on random QPs of WBC shape, cold and
// warm, each printed beside the time of one Eigen LLT of an H of the same
// size (the floor: any method that factors H pays it). Warm: two ticks'
// problems (the second with a perturbed g and b_eq) solved alternately, each
// warm-started from the other's active set, as in a control loop.
//   build/host/bench/control_qp_bench
// Counters: iterations and warm_adds per solve, llt_floor_us (median of 201
// LLTs), x_floor (mean wall time of one solve over llt_floor_us).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <vector>

#include "control/qp/solver_instances.hpp"
#include "control/qp/test/random_qp.hpp"

namespace {

using Cap = wbc::qp::Capacity<double, 110, 70, 150>;

struct Tick {
  wbc::qp::Problem<Cap> problem[2];
  wbc::qp::Workspace<Cap> workspace;
  wbc::qp::Solution<Cap> solution;
};

/// Median time of one Eigen LLT of H (dynamic n x n, as a user would call it).
double LltFloorMicroseconds(const Eigen::MatrixXd& H) {
  Eigen::LLT<Eigen::MatrixXd> llt(H.rows());
  std::vector<double> times;
  for (int k = 0; k < 201; ++k) {
    const auto start = std::chrono::steady_clock::now();
    llt.compute(H);
    benchmark::DoNotOptimize(llt.matrixLLT().data());
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + 100, times.end());
  return times[100];
}

std::unique_ptr<Tick> MakeTicks(int n, int me, int mi, bool least_squares) {
  auto tick = std::make_unique<Tick>();
  std::mt19937_64 rng(static_cast<std::uint64_t>(n * 10007 + me * 101 + mi));
  wbc::qp::testing::RandomShape shape;
  shape.num_vars = n;
  shape.num_eq = me;
  shape.num_ineq = mi;
  wbc::qp::testing::FillFeasible(shape, rng, tick->problem[0], nullptr, least_squares);
  tick->problem[1] = tick->problem[0];
  std::normal_distribution<double> normal(0.0, 1.0);
  wbc::qp::Problem<Cap>& next = tick->problem[1];
  if (least_squares) {
    // The factor form reads factor_rhs; g = -R' factor_rhs must stay consistent.
    for (int j = 0; j < n; ++j) next.factor_rhs(j) += 0.02 * normal(rng);
    next.g.head(n) = -(next.R.topLeftCorner(n, n).transpose() * next.factor_rhs.head(n));
  } else {
    for (int j = 0; j < n; ++j) next.g(j) += 0.02 * normal(rng);
  }
  for (int e = 0; e < me; ++e) next.b_eq(e) += 0.002 * normal(rng);
  return tick;
}

void Solve(benchmark::State& state, bool warm, bool least_squares) {
  const int n = static_cast<int>(state.range(0));
  const int me = static_cast<int>(state.range(1));
  const int mi = static_cast<int>(state.range(2));
  auto tick = MakeTicks(n, me, mi, least_squares);
  Eigen::MatrixXd H = tick->problem[0].H.topLeftCorner(n, n);
  if (least_squares) H = tick->problem[0].R.topLeftCorner(n, n).transpose() * tick->problem[0].R.topLeftCorner(n, n);
  const double floor_us = LltFloorMicroseconds(H);
  wbc::qp::Options<double> options;
  options.warm_start = warm;
  tick->workspace.Solve(tick->problem[1], options, tick->solution);
  long k = 0;
  long iterations = 0, warm_adds = 0;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const wbc::qp::Status status = tick->workspace.Solve(tick->problem[k % 2], options, tick->solution);
    if (status != wbc::qp::Status::kOptimal) state.SkipWithError("not optimal");
    iterations += tick->solution.iterations;
    warm_adds += tick->solution.warm_start_additions;
    ++k;
  }
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(std::max(1L, k));
  state.counters["warm_adds"] = static_cast<double>(warm_adds) / static_cast<double>(std::max(1L, k));
  state.counters["active"] = tick->solution.num_active;
  state.counters["llt_floor_us"] = floor_us;
  const double elapsed_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  // Wall time of one solve over one LLT (both measured here, same thread).
  state.counters["x_floor"] = elapsed_us / static_cast<double>(std::max(1L, k)) / floor_us;
}

void BM_Cold(benchmark::State& state) { Solve(state, false, false); }
void BM_Warm(benchmark::State& state) { Solve(state, true, false); }
void BM_ColdLeastSquares(benchmark::State& state) { Solve(state, false, true); }
void BM_WarmLeastSquares(benchmark::State& state) { Solve(state, true, true); }

void BM_EigenLlt(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) = normal(rng);
  const Eigen::MatrixXd H = M.transpose() * M + Eigen::MatrixXd::Identity(n, n);
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  for (auto _ : state) {
    llt.compute(H);
    benchmark::DoNotOptimize(llt.matrixLLT().data());
  }
}

// (n, n_eq, n_ineq): the small, middle and large end of the WBC range.
#define WBC_QP_SHAPES Args({60, 6, 50})->Args({90, 30, 100})->Args({110, 70, 150})->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_EigenLlt)->Arg(60)->Arg(90)->Arg(110)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cold)->WBC_QP_SHAPES;
BENCHMARK(BM_Warm)->WBC_QP_SHAPES;
BENCHMARK(BM_ColdLeastSquares)->WBC_QP_SHAPES;
BENCHMARK(BM_WarmLeastSquares)->WBC_QP_SHAPES;

}  // namespace

BENCHMARK_MAIN();
