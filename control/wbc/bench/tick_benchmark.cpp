// The full controller tick of the default robot with 8 contact points, each
// formulation, cold (no warm start) and warm: time per tick, QP iterations,
// and the shares of model update / QP build / solve (counters). Also writes
// the tick's QPs in the wbc-qp dense text format (tools/wbc-qp) for the
// solver's benchmark when $WBC_QP_DUMP_DIR names a folder: files
// wbc_tick_full.qp and wbc_tick_reduced.qp there (nothing is written without it).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "control/wbc/bench/tick_setup.hpp"

namespace wbc::whole_body::bench {
namespace {

void WriteDense(const Controller& c, const std::string& path, const char* name) {
  const auto& p = c.problem();
  const int n = p.num_vars;
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return;
  std::fprintf(f, "wbc-qp-dense 1\n# whole-body controller tick, default robot, 8 contact points\nname %s\n", name);
  std::fprintf(f, "dims %d %d %d\nH\n", n, p.num_eq, p.num_ineq);
  // The solver got the cost as the factor R (H = R'R, g = -R' factor_rhs).
  const Eigen::MatrixXd R = p.R.topLeftCorner(n, n).template triangularView<Eigen::Upper>();
  const Eigen::MatrixXd H = R.transpose() * R;
  auto row = [&](auto&& v, int len) {
    for (int k = 0; k < len; ++k) {
      const double x = v(k);
      if (std::isinf(x)) {
        std::fprintf(f, "%s%s", k ? " " : "", x > 0 ? "inf" : "-inf");
      } else {
        std::fprintf(f, "%s%.17g", k ? " " : "", x);
      }
    }
    std::fprintf(f, "\n");
  };
  for (int i = 0; i < n; ++i) row(H.row(i), n);
  std::fprintf(f, "g\n");
  row(p.g, n);
  std::fprintf(f, "A_eq\n");
  for (int i = 0; i < p.num_eq; ++i) row(p.A_eq.row(i), n);
  std::fprintf(f, "b_eq\n");
  row(p.b_eq, p.num_eq);
  std::fprintf(f, "C\n");
  for (int i = 0; i < p.num_ineq; ++i) row(p.C.row(i), n);
  std::fprintf(f, "c_lower\n");
  row(p.c_lower, p.num_ineq);
  std::fprintf(f, "c_upper\n");
  row(p.c_upper, p.num_ineq);
  std::fprintf(f, "x_lower\n");
  row(p.x_lower, n);
  std::fprintf(f, "x_upper\n");
  row(p.x_upper, n);
  std::fprintf(f, "end\n");
  std::fclose(f);
}

void BM_Tick(benchmark::State& state, Formulation formulation, bool warm) {
  auto ctrl = std::make_unique<Controller>(TickConfig(formulation, warm));
  const auto q = TickState();
  for (int i = 0; i < 5; ++i) Tick(*ctrl, q, i);
  using Clock = std::chrono::steady_clock;
  double t_model = 0, t_build_solve = 0, t_total = 0;
  long iterations = 0, ticks = 0;
  int i = 5;
  for (auto _ : state) {
    ctrl->SetState(q, model::TangentVector<Model, double>::Zero());
    ctrl->SetFrameReference(5, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.3 + 0.05 * std::sin(0.01 * i), -0.25, 0.9));
    const auto t0 = Clock::now();
    ctrl->PrepareTick();
    ctrl->UpdateModel();
    const auto t1 = Clock::now();
    const bool ok = ctrl->SolveProblem();
    const auto t2 = Clock::now();
    ctrl->FinishTick(ok);
    const auto t3 = Clock::now();
    t_model += std::chrono::duration<double>(t1 - t0).count();
    t_build_solve += std::chrono::duration<double>(t2 - t1).count();
    t_total += std::chrono::duration<double>(t3 - t0).count();
    iterations += ctrl->outputs().iterations;
    ++ticks;
    ++i;
    if (ctrl->outputs().status != SolveStatus::kOk) state.SkipWithError("tick failed");
  }
  // Build vs solve inside SolveProblem: one more tick, the build alone.
  const auto tb0 = Clock::now();
  constexpr int kBuilds = 200;
  double t_build = 0;
  for (int k = 0; k < kBuilds; ++k) {
    const auto a = Clock::now();
    ctrl->BuildOnly();
    t_build += std::chrono::duration<double>(Clock::now() - a).count();
  }
  (void)tb0;
  const double build_per_tick = t_build / kBuilds;
  const double per_tick = t_total / static_cast<double>(ticks);
  state.counters["us_per_tick"] = 1e6 * per_tick;
  state.counters["qp_iterations"] = static_cast<double>(iterations) / static_cast<double>(ticks);
  state.counters["share_model"] = (t_model / static_cast<double>(ticks)) / per_tick;
  state.counters["share_build"] = build_per_tick / per_tick;
  state.counters["share_solve"] = (t_build_solve / static_cast<double>(ticks) - build_per_tick) / per_tick;
  state.counters["n"] = ctrl->NumVariables();
  const char* dir = std::getenv("WBC_QP_DUMP_DIR");
  const std::string name = formulation == Formulation::kFull ? "wbc_tick_full" : "wbc_tick_reduced";
  if (warm && dir != nullptr && dir[0] != '\0') {
    Tick(*ctrl, q, i);
    WriteDense(*ctrl, std::string(dir) + "/" + name + ".qp", name.c_str());
  }
}

void BM_FullCold(benchmark::State& s) { BM_Tick(s, Formulation::kFull, false); }
void BM_FullWarm(benchmark::State& s) { BM_Tick(s, Formulation::kFull, true); }
void BM_ReducedCold(benchmark::State& s) { BM_Tick(s, Formulation::kReduced, false); }
void BM_ReducedWarm(benchmark::State& s) { BM_Tick(s, Formulation::kReduced, true); }
BENCHMARK(BM_FullCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReducedCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReducedWarm)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace wbc::whole_body::bench

BENCHMARK_MAIN();
