// Properties of the solver beyond one answer: the fixed-capacity and the
// runtime-capacity variants are the same code and agree; solves are
// bit-for-bit repeatable; warm starts save steps on perturbed problems; the
// least-squares cost form keeps the digits of weights down to 1e-13; the fast
// paths of a whole-body tick (the cost folded by rows, the zero-skipping
// triangular inverse, the sparse-row products) give the plain paths' answers.
#include <gtest/gtest.h>

#include <Eigen/LU>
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


// The by-rows fold (least_squares_cost.hpp, LeastSquaresRows) skips the
// columns where both rows are zero and rotates contiguous rows; it must give
// the row-by-row fold's factor. Rows of whole-body shape: a dense block over
// the first columns, sparse rows, diagonal regularisation, zero rows.
TEST(SolverProperties, FoldByRowsEqualsTheRowByRowFold) {
  constexpr int n = 60, me = 12, mi = 40;
  using Cap = DynCap;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Bundle<Cap> by_row(n, me, mi), by_rows(n, me, mi);
    testing::RandomShape shape;
    shape.num_vars = n;
    shape.num_eq = me;
    shape.num_ineq = mi;
    testing::FillFeasible(shape, rng, by_row.problem);
    CopyProblem(by_row.problem, by_rows.problem);
    BeginLeastSquaresCost(by_row.problem);
    LeastSquaresRows<Cap> rows(n);
    BeginLeastSquaresCost(by_rows.problem, rows);
    Cap::VectorN scratch = Cap::VectorN::Zero(n);
    const auto add = [&](const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double w) {
      AddLeastSquaresTask(by_row.problem, A, b, w, scratch);
      AddLeastSquaresTask(by_rows.problem, A, b, w, rows);
    };
    Eigen::MatrixXd dense_block = Eigen::MatrixXd::Zero(25, n);  // over the first 20 columns
    for (int i = 0; i < 25; ++i)
      for (int j = 0; j < 20; ++j) dense_block(i, j) = normal(rng);
    Eigen::MatrixXd sparse = Eigen::MatrixXd::Zero(15, n);
    for (int i = 0; i < 15; ++i)
      for (int j = 0; j < n; ++j)
        if (uniform(rng) < 0.2) sparse(i, j) = normal(rng);
    Eigen::MatrixXd full(5, n);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < n; ++j) full(i, j) = normal(rng);
    Eigen::VectorXd b25(25), b15(15), b5(5);
    for (int i = 0; i < 25; ++i) b25(i) = normal(rng);
    for (int i = 0; i < 15; ++i) b15(i) = (i % 3 == 0) ? 0.0 : normal(rng);
    for (int i = 0; i < 5; ++i) b5(i) = normal(rng);
    add(dense_block, b25, 1.0);
    add(Eigen::MatrixXd::Zero(2, n), Eigen::VectorXd::Zero(2), 1.0);
    add(Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Zero(n), 1e-6);
    add(sparse, b15, 0.1);
    if (trial % 2 == 1) add(full, b5, 1e-3);
    EndLeastSquaresCost(by_rows.problem, rows);

    const auto R_row = by_row.problem.R.topLeftCorner(n, n).triangularView<Eigen::Upper>().toDenseMatrix();
    const auto R_rows = by_rows.problem.R.topLeftCorner(n, n).triangularView<Eigen::Upper>().toDenseMatrix();
    const double scale = R_row.cwiseAbs().maxCoeff();
    EXPECT_LE((R_row - R_rows).cwiseAbs().maxCoeff(), 1e-12 * scale) << "trial " << trial;
    EXPECT_LE((by_row.problem.factor_rhs.head(n) - by_rows.problem.factor_rhs.head(n)).cwiseAbs().maxCoeff(),
              1e-12 * std::max(1.0, by_row.problem.factor_rhs.head(n).cwiseAbs().maxCoeff()));
    EXPECT_LE((by_row.problem.g.head(n) - by_rows.problem.g.head(n)).cwiseAbs().maxCoeff(),
              1e-12 * std::max(1.0, by_row.problem.g.head(n).cwiseAbs().maxCoeff()));

    Options<double> options;
    ASSERT_EQ(by_row.workspace.Solve(by_row.problem, options, by_row.solution), Status::kOptimal);
    ASSERT_EQ(by_rows.workspace.Solve(by_rows.problem, options, by_rows.solution), Status::kOptimal);
    EXPECT_EQ(by_row.solution.num_active, by_rows.solution.num_active);
    EXPECT_LE((by_row.solution.x.head(n) - by_rows.solution.x.head(n)).cwiseAbs().maxCoeff(),
              1e-9 * std::max(1.0, by_row.solution.x.head(n).cwiseAbs().maxCoeff()));
  }
}

// The block fold (FoldRowBlockIntoUpperFactorByRows: one Householder
// reflection per column over a block of rows) must give the rotations' factor
// and right-hand side: from a factor with untouched (zero) rows, a negative
// diagonal entry (the one-sided stable formula's other branch), rows that end
// before the factor's rows (fill-in to row_end), and zero columns in the block.
TEST(SolverProperties, BlockFoldEqualsTheRotations) {
  constexpr int n = 40, m = 12;
  std::mt19937_64 rng(23);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, n);  // rows 30.. untouched
  for (int i = 0; i < 30; ++i) {
    U(i, i) = 1.0 + std::abs(normal(rng));
    for (int j = i + 1; j < n; ++j) U(i, j) = 0.5 * normal(rng);
  }
  U(3, 3) = -U(3, 3);  // a sign the rotations keep (they only rotate)
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < 30; ++i) c(i) = normal(rng);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  Eigen::VectorXd b(m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < 25; ++j) A(i, j) = (j % 7 == 5) ? 0.0 : normal(rng);  // columns 5, 12, 19 zero
    b(i) = normal(rng);
  }
  // Reference: the rotations, row by row, on U (stored upright).
  Eigen::MatrixXd U_ref = U;
  Eigen::VectorXd c_ref = c;
  Eigen::VectorXd v(n);
  for (int i = 0; i < m; ++i) {
    v = A.row(i).transpose();
    internal::FoldRowIntoUpperFactor(U_ref, v, n, &c_ref, b(i));
  }
  // The block fold on U' with the row extents of U.
  Eigen::MatrixXd Ut = U.transpose();
  Eigen::VectorXi row_end = Eigen::VectorXi::Zero(n);
  for (int i = 0; i < 30; ++i) row_end(i) = n;
  Eigen::MatrixXd A_block = A;
  Eigen::VectorXd b_block = b;
  Eigen::VectorXd temp(n);
  internal::FoldRowBlockIntoUpperFactorByRows(Ut, row_end, A_block, b_block, m, n, c, temp);
  // Equal up to the sign of each row (the rotations keep U_33 < 0, the
  // reflections make every diagonal entry positive): compare R'R-invariant
  // forms, sign-normalised rows.
  Eigen::MatrixXd U_block = Ut.transpose();
  for (int i = 0; i < n; ++i) {
    const double s_ref = U_ref(i, i) < 0 ? -1.0 : 1.0;
    const double s_blk = U_block(i, i) < 0 ? -1.0 : 1.0;
    U_ref.row(i) *= s_ref;
    c_ref(i) *= s_ref;
    U_block.row(i) *= s_blk;
    c(i) *= s_blk;
  }
  const double scale = U_ref.cwiseAbs().maxCoeff();
  EXPECT_LE((U_ref.triangularView<Eigen::Upper>().toDenseMatrix() - U_block.triangularView<Eigen::Upper>().toDenseMatrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-12 * scale);
  EXPECT_EQ(U_block.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE((c_ref - c).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, c_ref.cwiseAbs().maxCoeff()));
  for (int i = 0; i < 25; ++i) EXPECT_GE(U_block(i, i), 0.0);
  // The fill reached the untouched rows: their extent is recorded.
  EXPECT_EQ(row_end(29), n);
  EXPECT_EQ(row_end(24), n);
}

// A whole-body QP's shape: a block-diagonal U and sparse equality rows given
// in an order the solver changes (by last nonzero column, AppendConstraint
// then reflects only the blocks of J a row touches), with a dependent
// (repeated) row. The answer must be the dense KKT system's, and the same
// whatever the order of the rows in the problem.
TEST(SolverProperties, BlockStructuredEqualitiesGiveTheKktSolution) {
  constexpr int n = 45, me = 16;
  using Cap = DynCap;
  std::mt19937_64 rng(29);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    // H = U'U, U = blockdiag(dense 20, diagonal 15, dense 10).
    Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) U(i, i) = 1.0 + uniform(rng);
    for (int i = 0; i < 20; ++i)
      for (int j = i + 1; j < 20; ++j) U(i, j) = 0.3 * normal(rng);
    for (int i = 35; i < n; ++i)
      for (int j = i + 1; j < n; ++j) U(i, j) = 0.3 * normal(rng);
    const Eigen::MatrixXd H = U.transpose() * U;
    Eigen::VectorXd g(n);
    for (int j = 0; j < n; ++j) g(j) = normal(rng);
    // Rows 0..5 over the first block, 6..9 over the first two (one τ-like
    // entry each), 10..14 dense, 15 a copy of row 2 (consistent).
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(me, n);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 20; ++j) A(i, j) = uniform(rng) < 0.6 ? normal(rng) : 0.0;
    for (int i = 6; i < 10; ++i) {
      for (int j = 0; j < 20; ++j) A(i, j) = normal(rng);
      A(i, 20 + 3 * (i - 6)) = -1.0;
    }
    for (int i = 10; i < 15; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = normal(rng);
    A.row(15) = A.row(2);
    Eigen::VectorXd x0(n);
    for (int j = 0; j < n; ++j) x0(j) = normal(rng);
    const Eigen::VectorXd b = A * x0;
    // Reference: the KKT system without the repeated row.
    const int m = me - 1;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = H;
    K.block(0, n, n, m) = A.topRows(m).transpose();
    K.block(n, 0, m, n) = A.topRows(m);
    Eigen::VectorXd rhs(n + m);
    rhs << -g, b.head(m);
    const Eigen::VectorXd reference = K.fullPivLu().solve(rhs).head(n);
    // The rows as given, and reversed (dense rows first).
    for (bool reversed : {false, true}) {
      Bundle<Cap> s(n, me, 0);
      s.problem.Reset(n, me, 0);
      s.problem.cost_form = CostForm::kHessian;
      s.problem.H.topLeftCorner(n, n) = H;
      s.problem.g.head(n) = g;
      for (int i = 0; i < me; ++i) {
        const int from = reversed ? me - 1 - i : i;
        s.problem.A_eq.row(i).head(n) = A.row(from);
        s.problem.b_eq(i) = b(from);
      }
      Options<double> options;
      ASSERT_EQ(s.workspace.Solve(s.problem, options, s.solution), Status::kOptimal) << "trial " << trial;
      EXPECT_LE((s.solution.x.head(n) - reference).cwiseAbs().maxCoeff(),
                1e-9 * std::max(1.0, reference.cwiseAbs().maxCoeff()))
          << "trial " << trial << (reversed ? " reversed" : "");
      EXPECT_EQ(s.solution.num_active, me - 1);  // the repeated row is skipped
    }
  }
}

// The inverse of the cost factor skips the zeros of a block-structured U (a
// whole-body cost's diagonal τ, ρ parts); it must equal the dense solve.
TEST(SolverProperties, TriangularInverseEqualsTheDenseSolve) {
  constexpr int n = 50;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    U(j, j) = 1.0 + uniform(rng);
    for (int i = 0; i < j; ++i) {
      if ((i < 20 && j < 20) || uniform(rng) < 0.05) U(i, j) = 0.3 * normal(rng);
    }
  }
  Eigen::MatrixXd U_inv(n, n);
  internal::InvertUpperTriangular(U, U_inv, n);
  const Eigen::MatrixXd reference = U.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(n, n));
  EXPECT_LE((U_inv - reference).cwiseAbs().maxCoeff(), 1e-12 * reference.cwiseAbs().maxCoeff());
  EXPECT_LE((U * U_inv - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(U_inv.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.0);
}

// Rows with a few nonzeros take ComputeD's sparse product (d = sum a_k J_k,:
// over the nonzero a_k) instead of the dense J'a: the answers must pass the
// independent KKT check and satisfy the equalities.
TEST(SolverProperties, SparseConstraintRowsMeetKkt) {
  constexpr int n = 80, me = 20, mi = 60;
  using Cap = DynCap;
  std::mt19937_64 rng(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    Bundle<Cap> b(n, me, mi);
    testing::RandomShape shape;
    shape.num_vars = n;
    shape.num_eq = me;
    shape.num_ineq = mi;
    testing::FillFeasible(shape, rng, b.problem);
    // 2-10 entries kept per row; the right-hand sides rebuilt around a point
    // x0 inside the bounds, so the problem stays feasible.
    Eigen::VectorXd x0(n);
    for (int j = 0; j < n; ++j) x0(j) = 0.1 * normal(rng);
    b.problem.x_lower.head(n).setConstant(-10.0);
    b.problem.x_upper.head(n).setConstant(10.0);
    int sparse_rows = 0;
    const auto sparsify = [&](auto&& row) {
      const double keep = 2.0 + uniform(rng) * 8.0;
      int nnz = 0;
      for (int j = 0; j < n; ++j) {
        if (uniform(rng) * n > keep) row(j) = 0.0;
        nnz += row(j) != 0.0 ? 1 : 0;
      }
      sparse_rows += (4 * nnz <= n) ? 1 : 0;
    };
    for (int i = 0; i < me; ++i) {
      sparsify(b.problem.A_eq.row(i));
      b.problem.b_eq(i) = b.problem.A_eq.row(i).head(n).dot(x0);
    }
    for (int i = 0; i < mi; ++i) {
      sparsify(b.problem.C.row(i));
      const double a = b.problem.C.row(i).head(n).dot(x0);
      b.problem.c_lower(i) = a - 0.05 - uniform(rng);
      b.problem.c_upper(i) = (uniform(rng) < 0.5) ? a + 0.05 : Problem<Cap>::kInfinity;
    }
    EXPECT_EQ(sparse_rows, me + mi);
    Options<double> options;
    ASSERT_EQ(b.workspace.Solve(b.problem, options, b.solution), Status::kOptimal) << "trial " << trial;
    Cap::VectorN w1 = Cap::VectorN::Zero(n), w2 = Cap::VectorN::Zero(n);
    EXPECT_LT(ComputeKktResiduals(b.problem, b.solution, w1, w2, options.infinity).Max(), 1e-8) << "trial " << trial;
    for (int j = 0; j < me; ++j) {
      EXPECT_NEAR(b.problem.A_eq.row(j).head(n).dot(b.solution.x.head(n)), b.problem.b_eq(j), 1e-8);
    }
  }
}

}  // namespace
}  // namespace wbc::qp
