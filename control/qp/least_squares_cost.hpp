#pragma once
// The cost as a stack of weighted least-squares tasks, which is how the
// whole-body controller's tasks arrive:
//   sum_i w_i |A_i x - b_i|^2  =  1/2 x'(R'R)x + g'x + constant,
// with R upper triangular built by folding each weighted row sqrt(2 w_i) a'
// (and its right-hand side) into R with Givens rotations (a row-wise QR). A'WA is never formed, so a
// task with weight 1e-13 keeps its digits where forming H would lose them
// to the weight-1 tasks (cond(R) = sqrt(cond(H))), and the solver takes R as
// its Cholesky factor directly (CostForm::kFactor).
#include <cmath>

#include "control/qp/factor_updates.hpp"
#include "control/qp/qp_problem.hpp"

namespace wbc::qp {

/// Starts an empty least-squares cost on the problem's num_vars variables.
template <class Cap>
void BeginLeastSquaresCost(Problem<Cap>& problem) {
  problem.cost_form = CostForm::kFactor;
  problem.R.setZero();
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
    problem.g.head(n) -= Scalar(2) * weight * b_task(row) * A_task.row(row).head(n).transpose();
  }
  return weight * b_task.squaredNorm();
}

}  // namespace wbc::qp
