#pragma once
// The cost as a stack of weighted least-squares tasks, which is how the
// whole-body controller's tasks arrive:
//   sum_i w_i |A_i x - b_i|^2  =  1/2 x'(R'R)x + g'x + constant,
// with R upper triangular built by folding each weighted row sqrt(2 w_i) a'
// (and its right-hand side) into R with Givens rotations (a row-wise QR). A'WA is never formed, so a
// task with weight 1e-13 keeps its digits where forming H would lose them
// to the weight-1 tasks (cond(R) = sqrt(cond(H))), and the solver takes R as
// its Cholesky factor directly (CostForm::kFactor).
//
// Two ways to fold: into problem.R directly (AddLeastSquaresTask with a
// scratch vector), or, for a caller that folds many rows every tick, into a
// LeastSquaresRows (R stored by rows, each row's extent known; see
// FoldRowIntoUpperFactorByRows), written to problem.R by EndLeastSquaresCost.
// The second is ~3x fewer instructions on a whole-body cost (docs/
// whole-body-controller.md) and gives the same R to rounding.
#include <cmath>

#include "control/qp/factor_updates.hpp"
#include "control/qp/qp_problem.hpp"

namespace wbc::qp {

/// Starts an empty least-squares cost on the problem's num_vars variables.
template <class Cap>
void BeginLeastSquaresCost(Problem<Cap>& problem) {
  problem.cost_form = CostForm::kFactor;
  // Only the used corner: the solver reads nothing beyond num_vars.
  const Eigen::Index n = problem.num_vars;
  problem.R.topLeftCorner(n, n).setZero();
  problem.factor_rhs.setZero();
  problem.g.setZero();
}

/// Adds w |A_task x - b_task|^2 (A_task: rows x num_vars). scratch is a
/// vector of the variable capacity (no allocation here). Returns the task's
/// constant term w |b_task|^2, which the solver's objective leaves out.
template <class Cap, class DerivedA, class DerivedB>
typename Cap::Scalar AddLeastSquaresTask(Problem<Cap>& problem, const Eigen::MatrixBase<DerivedA>& A_task,
                                         const Eigen::MatrixBase<DerivedB>& b_task,
                                         typename Cap::Scalar weight, typename Cap::VectorN& scratch) {
  using Scalar = typename Cap::Scalar;
  const Eigen::Index n = problem.num_vars;
  const Scalar root = std::sqrt(Scalar(2) * weight);
  for (Eigen::Index row = 0; row < A_task.rows(); ++row) {
    scratch.head(n) = root * A_task.row(row).head(n).transpose();
    internal::FoldRowIntoUpperFactor(problem.R, scratch, n, &problem.factor_rhs, root * b_task(row));
    if (b_task(row) != Scalar(0)) {
      problem.g.head(n) -= Scalar(2) * weight * b_task(row) * A_task.row(row).head(n).transpose();
    }
  }
  return weight * b_task.squaredNorm();
}

/// Storage of the by-rows fold: R' (lower triangular) and each row's extent.
/// Fixed capacity: inline. Runtime capacity: allocated once, here.
template <class Cap>
struct LeastSquaresRows {
  LeastSquaresRows() requires(Cap::kFixed) { Init(Cap::kMaxVars); }
  explicit LeastSquaresRows(int max_vars) requires(!Cap::kFixed) { Init(max_vars); }

  typename Cap::MatrixNN R_transposed;
  typename Cap::IndexN row_end;
  typename Cap::VectorN scratch;
  typename Cap::VectorN temp;

 private:
  void Init(int max_vars) {
    internal::InitStorage(R_transposed, max_vars, max_vars);
    internal::InitStorage(row_end, max_vars, 1);
    internal::InitStorage(scratch, max_vars, 1);
    internal::InitStorage(temp, max_vars, 1);
  }
};

/// Starts an empty least-squares cost folded by rows (problem.R is written
/// by EndLeastSquaresCost).
template <class Cap>
void BeginLeastSquaresCost(Problem<Cap>& problem, LeastSquaresRows<Cap>& rows) {
  const Eigen::Index n = problem.num_vars;
  problem.cost_form = CostForm::kFactor;
  problem.factor_rhs.setZero();
  problem.g.setZero();
  rows.R_transposed.topLeftCorner(n, n).setZero();
  rows.row_end.head(n).setZero();
}

/// AddLeastSquaresTask into the by-rows storage; same arguments and result.
template <class Cap, class DerivedA, class DerivedB>
typename Cap::Scalar AddLeastSquaresTask(Problem<Cap>& problem, const Eigen::MatrixBase<DerivedA>& A_task,
                                         const Eigen::MatrixBase<DerivedB>& b_task,
                                         typename Cap::Scalar weight, LeastSquaresRows<Cap>& rows) {
  using Scalar = typename Cap::Scalar;
  const Eigen::Index n = problem.num_vars;
  const Scalar root = std::sqrt(Scalar(2) * weight);
  for (Eigen::Index row = 0; row < A_task.rows(); ++row) {
    rows.scratch.head(n) = root * A_task.row(row).head(n).transpose();
    internal::FoldRowIntoUpperFactorByRows(rows.R_transposed, rows.row_end, rows.scratch, n, problem.factor_rhs,
                                           root * b_task(row), rows.temp);
    if (b_task(row) != Scalar(0)) {
      problem.g.head(n) -= Scalar(2) * weight * b_task(row) * A_task.row(row).head(n).transpose();
    }
  }
  return weight * b_task.squaredNorm();
}

/// Writes the folded factor into problem.R's upper triangle (what the solver
/// reads; the strict lower triangle is not read).
template <class Cap>
void EndLeastSquaresCost(Problem<Cap>& problem, const LeastSquaresRows<Cap>& rows) {
  const Eigen::Index n = problem.num_vars;
  problem.R.topLeftCorner(n, n).template triangularView<Eigen::Upper>() =
      rows.R_transposed.topLeftCorner(n, n).transpose();
}

}  // namespace wbc::qp
