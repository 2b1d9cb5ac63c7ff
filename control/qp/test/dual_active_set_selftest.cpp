// The fixed-capacity solver in float on the joint-controller target: random
// strictly convex problems built around a known feasible point must come out
// optimal and pass the KKT check; a problem made infeasible must be reported
// infeasible; a warm start must save steps; a second identical solve must be
// bit-identical. The workspace lives in static storage, as on a board.
#include <cstdint>
#include <cstring>

#include "control/qp/dual_active_set.hpp"
#include "control/qp/kkt_residuals.hpp"
#include "tests/harness/selftest.hpp"

namespace {

using Cap = wbc::qp::Capacity<float, 12, 3, 10>;
using wbc::qp::Status;

wbc::qp::Problem<Cap> g_problem;
wbc::qp::Workspace<Cap> g_workspace;
wbc::qp::Solution<Cap> g_solution;
Cap::VectorN g_scratch1, g_scratch2;

/// xorshift: a tiny deterministic generator (no <random> on the board).
struct Rng {
  std::uint32_t state;
  float Uniform() {  // in [-1, 1)
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return static_cast<float>(state >> 8) / 8388608.0f - 1.0f;
  }
};

void FillRandom(Rng& rng, int n, int me, int mi) {
  auto& p = g_problem;
  p.Reset(n, me, mi);
  float x0[12];
  for (int j = 0; j < n; ++j) x0[j] = rng.Uniform();
  Cap::MatrixNN M;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) = rng.Uniform();
  p.H.topLeftCorner(n, n) = M.topLeftCorner(n, n).transpose() * M.topLeftCorner(n, n);
  p.H.topLeftCorner(n, n).diagonal().array() += 0.5f;
  for (int j = 0; j < n; ++j) p.g(j) = 5.0f * rng.Uniform();
  for (int e = 0; e < me; ++e) {
    float b = 0;
    for (int j = 0; j < n; ++j) {
      p.A_eq(e, j) = rng.Uniform();
      b += p.A_eq(e, j) * x0[j];
    }
    p.b_eq(e) = b;
  }
  for (int i = 0; i < mi; ++i) {
    float a = 0;
    for (int j = 0; j < n; ++j) {
      p.C(i, j) = rng.Uniform();
      a += p.C(i, j) * x0[j];
    }
    p.c_lower(i) = a - 0.2f - 0.5f * (rng.Uniform() + 1.0f);
    p.c_upper(i) = a + 0.2f + 0.5f * (rng.Uniform() + 1.0f);
  }
  for (int j = 0; j < n; j += 2) {
    p.x_lower(j) = x0[j] - 0.1f;
    p.x_upper(j) = x0[j] + 0.3f;
  }
}

void RandomProblemsAreOptimalWithSmallKkt() {
  Rng rng{12345u};
  wbc::qp::Options<float> options;
  options.warm_start = false;
  for (int k = 0; k < 40; ++k) {
    FillRandom(rng, 6 + k % 7, k % 4, 4 + k % 7);
    const Status status = g_workspace.Solve(g_problem, options, g_solution);
    WBC_SELFTEST_CHECK(status == Status::kOptimal);
    const auto kkt = wbc::qp::ComputeKktResiduals(g_problem, g_solution, g_scratch1, g_scratch2, options.infinity);
    WBC_SELFTEST_NEAR(kkt.Max(), 0.0f, 1e-3f);
  }
}

void InfeasibleProblemIsReported() {
  Rng rng{777u};
  FillRandom(rng, 8, 1, 6);
  // Row 5 demands more than rows 0 and 1 allow together.
  g_problem.C.row(5) = g_problem.C.row(0) + g_problem.C.row(1);
  g_problem.c_lower(5) = g_problem.c_upper(0) + g_problem.c_upper(1) + 1.0f;
  g_problem.c_upper(5) = wbc::qp::Problem<Cap>::kInfinity;
  const Status status = g_workspace.Solve(g_problem, wbc::qp::Options<float>{}, g_solution);
  WBC_SELFTEST_CHECK(status == Status::kInfeasible);
  WBC_SELFTEST_CHECK(g_solution.x.allFinite());
}

void WarmStartSavesStepsAndRepeatsBitForBit() {
  Rng rng{4242u};
  FillRandom(rng, 12, 2, 10);
  wbc::qp::Options<float> cold;
  cold.warm_start = false;
  g_workspace.Solve(g_problem, cold, g_solution);
  const int cold_iterations = g_solution.iterations;
  Cap::VectorN first = g_solution.x;
  g_workspace.Solve(g_problem, cold, g_solution);
  WBC_SELFTEST_CHECK(std::memcmp(first.data(), g_solution.x.data(), sizeof(float) * 12) == 0);
  WBC_SELFTEST_CHECK(g_solution.iterations == cold_iterations);
  g_workspace.Solve(g_problem, wbc::qp::Options<float>{}, g_solution);
  WBC_SELFTEST_CHECK(g_solution.status == Status::kOptimal);
  WBC_SELFTEST_CHECK(cold_iterations > 0);
  WBC_SELFTEST_CHECK(g_solution.iterations < cold_iterations);
  WBC_SELFTEST_NEAR((g_solution.x - first).cwiseAbs().maxCoeff(), 0.0f, 1e-4f);
}

}  // namespace

int main() {
  wbc::selftest::Begin("control_qp_dual_active_set");
  RandomProblemsAreOptimalWithSmallKkt();
  InfeasibleProblemIsReported();
  WarmStartSavesStepsAndRepeatsBitForBit();
  return wbc::selftest::End();
}
