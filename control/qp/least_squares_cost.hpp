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
// The second is several times fewer instructions on a whole-body cost (docs/
// whole-body-controller.md) and gives the same R to rounding.
#include <algorithm>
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

/// Storage of the by-rows fold: R' (lower triangular), each row's extent,
/// and a block of up to kBlockRows task rows folded at once by Householder
/// reflections (FoldRowBlockIntoUpperFactorByRows). Fixed capacity: inline.
/// Runtime capacity: allocated once, here.
template <class Cap>
struct LeastSquaresRows {
  static constexpr int kBlockRows = 32;
  using BlockMatrix = Eigen::Matrix<typename Cap::Scalar, kBlockRows, Cap::kMaxVars>;
  using BlockVector = Eigen::Matrix<typename Cap::Scalar, kBlockRows, 1>;

  LeastSquaresRows() requires(Cap::kFixed) { Init(Cap::kMaxVars); }
  explicit LeastSquaresRows(int max_vars) requires(!Cap::kFixed) { Init(max_vars); }

  typename Cap::MatrixNN R_transposed;
  typename Cap::IndexN row_end;
  typename Cap::VectorN scratch;
  typename Cap::VectorN temp;
  BlockMatrix block;
  BlockVector block_rhs;
  int block_used = 0;
  int block_end = 0;  // one past the last nonzero column of the gathered rows

 private:
  void Init(int max_vars) {
    internal::InitStorage(R_transposed, max_vars, max_vars);
    internal::InitStorage(row_end, max_vars, 1);
    internal::InitStorage(scratch, max_vars, 1);
    internal::InitStorage(temp, max_vars, 1);
    internal::InitStorage(block, kBlockRows, max_vars);
    block_rhs.setZero();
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
  rows.block_used = 0;
  rows.block_end = 0;
}

namespace internal {
/// Folds the rows gathered in rows.block (Householder, one per column).
template <class Cap>
void FlushRowBlock(Problem<Cap>& problem, LeastSquaresRows<Cap>& rows) {
  FoldRowBlockIntoUpperFactorByRows(rows.R_transposed, rows.row_end, rows.block, rows.block_rhs, rows.block_used,
                                    problem.num_vars, problem.factor_rhs, rows.temp);
  rows.block_used = 0;
  rows.block_end = 0;
}
}  // namespace internal

/// AddLeastSquaresTask into the by-rows storage; same arguments and result.
/// A row with at most kGivensMaxNonzeros nonzeros (a diagonal
/// regularisation row, a weight-share row) is rotated in alone, O(its
/// extent); denser rows are gathered and folded as a block of Householder
/// reflections (4 flops per block entry and column where a rotation takes 6,
/// no hypot; docs/whole-body-controller.md). The factor does not depend on the order
/// in which rows are folded (the R of a positive diagonal is unique), so the
/// split only changes rounding.
template <class Cap, class DerivedA, class DerivedB>
typename Cap::Scalar AddLeastSquaresTask(Problem<Cap>& problem, const Eigen::MatrixBase<DerivedA>& A_task,
                                         const Eigen::MatrixBase<DerivedB>& b_task,
                                         typename Cap::Scalar weight, LeastSquaresRows<Cap>& rows) {
  using Scalar = typename Cap::Scalar;
  constexpr Eigen::Index kGivensMaxNonzeros = 4;
  // A block's reflections run over its widest row: a row that ends far from
  // the gathered ones (a q̈ task row after ρ rows) starts a new block.
  constexpr Eigen::Index kExtentSlack = 8;
  const Eigen::Index n = problem.num_vars;
  const Scalar root = std::sqrt(Scalar(2) * weight);
  for (Eigen::Index row = 0; row < A_task.rows(); ++row) {
    const auto a = A_task.row(row).head(n);
    Eigen::Index nnz = 0;
    for (Eigen::Index k = 0; k < n && nnz <= kGivensMaxNonzeros; ++k) nnz += (a(k) != Scalar(0)) ? 1 : 0;
    if (nnz <= kGivensMaxNonzeros) {
      rows.scratch.head(n) = root * a.transpose();
      internal::FoldRowIntoUpperFactorByRows(rows.R_transposed, rows.row_end, rows.scratch, n, problem.factor_rhs,
                                             root * b_task(row), rows.temp);
    } else {
      Eigen::Index extent = n;
      while (extent > 0 && a(extent - 1) == Scalar(0)) --extent;
      if (rows.block_used > 0 &&
          (extent > rows.block_end + kExtentSlack || extent + kExtentSlack < rows.block_end)) {
        internal::FlushRowBlock(problem, rows);
      }
      rows.block_end = std::max<int>(rows.block_end, static_cast<int>(extent));
      rows.block.row(rows.block_used).head(n) = root * a;
      rows.block_rhs(rows.block_used) = root * b_task(row);
      if (++rows.block_used == LeastSquaresRows<Cap>::kBlockRows) internal::FlushRowBlock(problem, rows);
    }
    if (b_task(row) != Scalar(0)) {
      problem.g.head(n) -= Scalar(2) * weight * b_task(row) * a.transpose();
    }
  }
  return weight * b_task.squaredNorm();
}

/// Folds the rows still gathered, then writes the folded factor into problem.R's upper triangle (what the solver
/// reads; the strict lower triangle is not read).
template <class Cap>
void EndLeastSquaresCost(Problem<Cap>& problem, LeastSquaresRows<Cap>& rows) {
  const Eigen::Index n = problem.num_vars;
  if (rows.block_used > 0) internal::FlushRowBlock(problem, rows);
  problem.R.topLeftCorner(n, n).template triangularView<Eigen::Upper>() =
      rows.R_transposed.topLeftCorner(n, n).transpose();
}

}  // namespace wbc::qp
