// Properties of the solver beyond one answer: the fixed-capacity and the
// runtime-capacity variants are the same code and agree; solves are
// bit-for-bit repeatable; warm starts save steps on perturbed problems; the
// least-squares cost form keeps the digits of weights down to 1e-13.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cstring>
#include <memory>
#include <random>

#include "control/qp/solver_instances.hpp"
#include "control/qp/kkt_residuals.hpp"
#include "control/qp/least_squares_cost.hpp"
#include "control/qp/test/random_qp.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::qp {
namespace {

using DynCap = DynamicCapacity<double>;
using FixedCap = Capacity<double, 110, 70, 150>;

constexpr int kProblems = wbc::testing::CasesForThisBuild(100, 30, 10);

template <class Cap>
struct Bundle {
  Bundle() requires(Cap::kFixed) = default;
  Bundle(int n, int me, int mi) requires(!Cap::kFixed) : problem(n, me, mi), workspace(n, me, mi), solution(n, me, mi) {}
  Problem<Cap> problem;
  Workspace<Cap> workspace;
  Solution<Cap> solution;
};

template <class CapA, class CapB>
void CopyProblem(const Problem<CapA>& from, Problem<CapB>& to) {
  const int n = from.num_vars, me = from.num_eq, mi = from.num_ineq;
  to.Reset(n, me, mi);
  to.cost_form = from.cost_form;
  to.H.topLeftCorner(n, n) = from.H.topLeftCorner(n, n);
  to.R.topLeftCorner(n, n) = from.R.topLeftCorner(n, n);
  to.factor_rhs.head(n) = from.factor_rhs.head(n);
  to.g.head(n) = from.g.head(n);
  to.A_eq.topLeftCorner(me, n) = from.A_eq.topLeftCorner(me, n);
  to.b_eq.head(me) = from.b_eq.head(me);
  to.C.topLeftCorner(mi, n) = from.C.topLeftCorner(mi, n);
  to.c_lower.head(mi) = from.c_lower.head(mi);
  to.c_upper.head(mi) = from.c_upper.head(mi);
  to.x_lower.head(n) = from.x_lower.head(n);
  to.x_upper.head(n) = from.x_upper.head(n);
}

TEST(SolverProperties, FixedAndRuntimeVariantsAgree) {
  auto dyn = std::make_unique<Bundle<DynCap>>(110, 70, 150);
  auto fixed = std::make_unique<Bundle<FixedCap>>();
  Options<double> options;
  options.warm_start = false;
  for (int seed = 0; seed < kProblems; ++seed) {
    std::mt19937_64 rng(500u + static_cast<std::uint64_t>(seed));
    testing::FillFeasible(testing::DrawWbcShape(rng), rng, dyn->problem, nullptr, seed % 2 == 0);
    CopyProblem(dyn->problem, fixed->problem);
    ASSERT_EQ(dyn->workspace.Solve(dyn->problem, options, dyn->solution), Status::kOptimal);
    ASSERT_EQ(fixed->workspace.Solve(fixed->problem, options, fixed->solution), Status::kOptimal);
    const int n = dyn->problem.num_vars;
    EXPECT_EQ(dyn->solution.iterations, fixed->solution.iterations) << "seed " << seed;
    EXPECT_LT((dyn->solution.x.head(n) - fixed->solution.x.head(n)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(SolverProperties, SolvesAreBitIdentical) {
  auto a = std::make_unique<Bundle<FixedCap>>();
  auto b = std::make_unique<Bundle<DynCap>>(110, 70, 150);
  auto b2 = std::make_unique<Bundle<DynCap>>(110, 70, 150);
  const Options<double> options;
  for (int seed = 0; seed < kProblems / 5 + 1; ++seed) {
    std::mt19937_64 rng(900u + static_cast<std::uint64_t>(seed));
    testing::FillFeasible(testing::DrawWbcShape(rng), rng, a->problem);
    CopyProblem(a->problem, b->problem);
    CopyProblem(a->problem, b2->problem);
    const int n = a->problem.num_vars;
    // The same workspace twice, from the same (cold) state.
    a->workspace.ClearWarmStart();
    ASSERT_EQ(a->workspace.Solve(a->problem, options, a->solution), Status::kOptimal);
    const Eigen::VectorXd first = a->solution.x.head(n);
    const int first_iterations = a->solution.iterations;
    a->workspace.ClearWarmStart();
    ASSERT_EQ(a->workspace.Solve(a->problem, options, a->solution), Status::kOptimal);
    EXPECT_EQ(std::memcmp(first.data(), a->solution.x.data(), sizeof(double) * static_cast<std::size_t>(n)), 0);
    EXPECT_EQ(first_iterations, a->solution.iterations);
    // A warm solve from the same state twice (its state is the first solve's).
    const double objective_before = a->solution.objective;
    ASSERT_EQ(a->workspace.Solve(a->problem, options, a->solution), Status::kOptimal);
    EXPECT_NEAR(a->solution.objective, objective_before, 1e-9 * std::max(1.0, std::abs(objective_before)));
    // Two distinct runtime workspaces.
    b->workspace.Solve(b->problem, options, b->solution);
    b2->workspace.Solve(b2->problem, options, b2->solution);
    EXPECT_EQ(std::memcmp(b->solution.x.data(), b2->solution.x.data(), sizeof(double) * static_cast<std::size_t>(n)), 0);
    EXPECT_EQ(b->solution.iterations, b2->solution.iterations);
  }
}

TEST(SolverProperties, WarmStartSavesStepsOnPerturbedProblems) {
  auto warm = std::make_unique<Bundle<DynCap>>(110, 70, 150);
  auto cold = std::make_unique<Bundle<DynCap>>(110, 70, 150);
  Options<double> warm_options;
  Options<double> cold_options;
  cold_options.warm_start = false;
  std::normal_distribution<double> normal(0.0, 1.0);
  long warm_total = 0, cold_total = 0;
  int fewer = 0;
  for (int seed = 0; seed < kProblems; ++seed) {
    std::mt19937_64 rng(1300u + static_cast<std::uint64_t>(seed));
    testing::FillFeasible(testing::DrawWbcShape(rng), rng, warm->problem);
    warm->workspace.ClearWarmStart();
    ASSERT_EQ(warm->workspace.Solve(warm->problem, warm_options, warm->solution), Status::kOptimal);
    // The next tick: a slightly different cost and right-hand sides.
    const int n = warm->problem.num_vars;
    for (int j = 0; j < n; ++j) warm->problem.g(j) += 0.01 * normal(rng);
    for (int e = 0; e < warm->problem.num_eq; ++e) warm->problem.b_eq(e) += 0.001 * normal(rng);
    CopyProblem(warm->problem, cold->problem);
    ASSERT_EQ(warm->workspace.Solve(warm->problem, warm_options, warm->solution), Status::kOptimal);
    ASSERT_EQ(cold->workspace.Solve(cold->problem, cold_options, cold->solution), Status::kOptimal);
    EXPECT_GT(warm->solution.warm_start_additions, 0);
    EXPECT_LT((warm->solution.x.head(n) - cold->solution.x.head(n)).cwiseAbs().maxCoeff(), 1e-7);
    warm_total += warm->solution.iterations;
    cold_total += cold->solution.iterations;
    fewer += warm->solution.iterations < cold->solution.iterations ? 1 : 0;
  }
  EXPECT_LT(warm_total * 4, cold_total) << "warm " << warm_total << " cold " << cold_total;
  EXPECT_EQ(fewer, kProblems);
}

TEST(SolverProperties, LeastSquaresFormKeepsTinyWeightTasks) {
  // Two tasks: weight 1 on n/2 rows (rank n/2), weight 1e-13 on n rows (a
  // regulariser, as in the controller). The n/2 directions the first task
  // leaves free are set by the 1e-13 task alone; in H = A'WA its entries sit
  // 13 orders below the first task's in the same places and lose most of
  // their digits to rounding, while the factor form keeps them (QR of the
  // weighted rows is backward stable). Reference: QR of the stacked weighted
  // rows in long double.
  constexpr int n = 20;
  using Cap = DynCap;
  Bundle<Cap> ls(n, 0, 0);
  Bundle<Cap> hessian(n, 0, 0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd A1(n / 2, n), A2(n, n);
  Eigen::VectorXd b1(n / 2), b2(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n / 2; ++i) A1(i, j) = normal(rng);
    for (int i = 0; i < n; ++i) A2(i, j) = normal(rng);
  }
  for (int i = 0; i < n / 2; ++i) b1(i) = normal(rng);
  for (int i = 0; i < n; ++i) b2(i) = normal(rng);
  const double w1 = 1.0, w2 = 1e-13;
  ls.problem.Reset(n, 0, 0);
  BeginLeastSquaresCost(ls.problem);
  Cap::VectorN scratch = Cap::VectorN::Zero(n);
  AddLeastSquaresTask(ls.problem, A1, b1, w1, scratch);
  AddLeastSquaresTask(ls.problem, A2, b2, w2, scratch);
  hessian.problem.Reset(n, 0, 0);
  hessian.problem.H.topLeftCorner(n, n) = 2.0 * (w1 * A1.transpose() * A1 + w2 * A2.transpose() * A2);
  hessian.problem.g.head(n) = -2.0 * (w1 * A1.transpose() * b1 + w2 * A2.transpose() * b2);

  using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  MatrixL stacked(n / 2 + n, n);
  Eigen::Matrix<long double, Eigen::Dynamic, 1> rhs(n / 2 + n);
  stacked.topRows(n / 2) = A1.cast<long double>() * std::sqrt(static_cast<long double>(w1));
  stacked.bottomRows(n) = A2.cast<long double>() * std::sqrt(static_cast<long double>(w2));
  rhs.head(n / 2) = b1.cast<long double>() * std::sqrt(static_cast<long double>(w1));
  rhs.tail(n) = b2.cast<long double>() * std::sqrt(static_cast<long double>(w2));
  const Eigen::VectorXd reference = stacked.colPivHouseholderQr().solve(rhs).cast<double>();

  Options<double> options;
  options.semidefinite = SemidefiniteHandling::kReport;
  options.singular_tolerance = 1e-30;  // the point is the digits, not the singularity test
  ASSERT_EQ(ls.workspace.Solve(ls.problem, options, ls.solution), Status::kOptimal);
  const double ls_error = (ls.solution.x.head(n) - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
  EXPECT_LT(ls_error, 1e-6);
  const Status hessian_status = hessian.workspace.Solve(hessian.problem, options, hessian.solution);
  if (hessian_status == Status::kOptimal) {
    const double hessian_error =
        (hessian.solution.x.head(n) - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
    // Record, and require, that the factor form is the more accurate one.
    EXPECT_LT(ls_error, hessian_error);
    RecordProperty("hessian_form_error", std::to_string(hessian_error));
  }
  RecordProperty("factor_form_error", std::to_string(ls_error));
}

}  // namespace
}  // namespace wbc::qp
