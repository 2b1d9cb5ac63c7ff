#pragma once
// The cost's triangular factor for the dual active-set solver
// (dual_active_set.hpp): U upper triangular with U'U = H + rho I, from
// Eigen's in-place LLT of H (CostForm::kHessian) or from the given R with
// sqrt(rho) I folded in by Givens rotations (CostForm::kFactor), then
// J0 = U^-1. A pivot with U_jj^2 below singular_tolerance times the largest
// diagonal entry of H + rho I makes H singular (the caller then regularises
// or reports). No heap: the LLT works on the caller's storage.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "control/qp/factor_updates.hpp"
#include "control/qp/qp_problem.hpp"

namespace wbc::qp::internal {

/// F and J0 are n x n storage (F receives U, J0 receives U^-1); work is a
/// vector of n entries; diag_scale receives max_j H_jj. Returns false when
/// H + rho I is singular to the tolerance (or not positive definite).
template <class Cap, class MatrixF, class VectorW>
bool FactorCost(const Problem<Cap>& p, Eigen::Index n, typename Cap::Scalar rho,
                typename Cap::Scalar singular_tolerance, MatrixF& F_storage, MatrixF& J0, VectorW& work,
                typename Cap::Scalar* diag_scale) {
  using Scalar = typename Cap::Scalar;
  using Index = Eigen::Index;
  constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();
  using std::abs;
  using std::max;
  using std::sqrt;
  auto F = F_storage.topLeftCorner(n, n);
  Scalar scale = 0;
  if (p.cost_form == CostForm::kHessian) {
    // Eigen's in-place LLT on our storage (no copy, no heap), lower triangle.
    for (Index j = 0; j < n; ++j) {
      F.col(j).tail(n - j) = p.H.col(j).segment(j, n - j);
      scale = max(scale, abs(p.H(j, j)));
      F(j, j) += rho;
    }
    Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> F_ref(F);
    Eigen::LLT<Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>>, Eigen::Lower> llt(F_ref);
    if (llt.info() != Eigen::Success) {
      *diag_scale = scale;
      return false;
    }
    // U = L': copy the strict lower triangle across.
    for (Index j = 0; j < n; ++j) {
      for (Index i = j + 1; i < n; ++i) {
        F(j, i) = F(i, j);
        F(i, j) = 0;
      }
    }
  } else {
    for (Index j = 0; j < n; ++j) {
      F.col(j).head(j + 1) = p.R.col(j).head(j + 1);
      F.col(j).tail(n - j - 1).setZero();
      scale = max(scale, p.R.col(j).head(j + 1).squaredNorm());
    }
    if (rho > 0) {
      const Scalar root = sqrt(rho);
      for (Index j = 0; j < n; ++j) {
        work.head(n).setZero();
        work(j) = root;
        internal::FoldRowIntoUpperFactor(F_storage, work, n, static_cast<VectorW*>(nullptr), Scalar(0));
      }
    }
  }
  *diag_scale = scale;
  // A pivot this small makes U^-1 meaningless: treat H as singular.
  Scalar min_pivot = kInf;
  for (Index j = 0; j < n; ++j) min_pivot = std::min(min_pivot, F(j, j) * F(j, j));
  if (!(min_pivot > singular_tolerance * max(scale + rho, std::numeric_limits<Scalar>::min()))) {
    return false;
  }
  internal::InvertUpperTriangular(F_storage, J0, n);
  return J0.topLeftCorner(n, n).allFinite();
}

}  // namespace wbc::qp::internal
