#pragma once
// The factorisation updates of the dual active-set solver (dual_active_set.hpp).
//
// The solver keeps, for the active constraint normals N (n x q),
//   J = L^-T Q  (n x n),   J' N = [R; 0]  with R (q x q) upper triangular,
// where H = L L' and Q is orthogonal (Goldfarb & Idnani 1983). Adding a
// constraint applies one Householder reflection to the columns q..n-1 of J;
// dropping one restores R to triangular with Givens rotations and applies them
// to pairs of columns of J. Neither refactorises: O(n (n - q)) and O(n (q - k)).
//
// All functions take whole storage matrices plus the used sizes, so they work
// on fixed-size and runtime-sized storage alike and never allocate.
#include <Eigen/Core>
#include <Eigen/Householder>
#include <cmath>

namespace wbc::qp::internal {

/// Appends a constraint whose d = J' n_new is given (d has n entries, and is
/// overwritten): reflects d(q..n-1) onto its first entry, applies the same
/// reflection to J's columns q..n-1 and to h = J'g, and writes R's column q.
/// The caller has checked that d(q..n-1) is not (numerically) zero, so q < n.
template <class MatrixJ, class MatrixR, class VectorD, class VectorH, class VectorW>
void AppendConstraint(MatrixJ& J, MatrixR& R, VectorD& d, VectorH& h, VectorW& work,
                      Eigen::Index n, Eigen::Index q) {
  using Scalar = typename MatrixJ::Scalar;
  const Eigen::Index tail = n - q;
  if (tail > 1) {
    Scalar tau;
    Scalar beta;
    auto d_tail = d.segment(q, tail);
    d_tail.makeHouseholderInPlace(tau, beta);
    auto J_tail = J.block(0, q, n, tail);
    J_tail.applyHouseholderOnTheRight(d.segment(q + 1, tail - 1), tau, work.data());
    auto h_tail = h.segment(q, tail);
    h_tail.applyHouseholderOnTheLeft(d.segment(q + 1, tail - 1), tau, work.data());
    d(q) = beta;
  }
  R.col(q).head(q + 1) = d.head(q + 1);
}

/// Removes the active constraint at position k of q: shifts R's columns
/// k+1..q-1 left and rotates the Hessenberg part back to triangular, rotating
/// J's columns and h = J'g alike.
template <class MatrixJ, class MatrixR, class VectorH>
void RemoveConstraint(MatrixJ& J, MatrixR& R, VectorH& h, Eigen::Index n, Eigen::Index q,
                      Eigen::Index k) {
  using Scalar = typename MatrixJ::Scalar;
  for (Eigen::Index j = k; j + 1 < q; ++j) {
    R.col(j).head(j + 2) = R.col(j + 1).head(j + 2);
  }
  for (Eigen::Index j = k; j + 1 < q; ++j) {
    const Scalar a = R(j, j);
    const Scalar b = R(j + 1, j);
    if (b == Scalar(0)) continue;
    const Scalar radius = std::hypot(a, b);
    const Scalar c = a / radius;
    const Scalar s = b / radius;
    // Rows j, j+1 of R over the columns j..q-2 that remain.
    for (Eigen::Index col = j; col + 1 < q; ++col) {
      const Scalar r0 = R(j, col);
      const Scalar r1 = R(j + 1, col);
      R(j, col) = c * r0 + s * r1;
      R(j + 1, col) = -s * r0 + c * r1;
    }
    R(j + 1, j) = Scalar(0);
    // J' N = R must still hold: J's columns j, j+1 take the same rotation.
    auto J_j = J.col(j).head(n);
    auto J_j1 = J.col(j + 1).head(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar v0 = J_j(i);
      const Scalar v1 = J_j1(i);
      J_j(i) = c * v0 + s * v1;
      J_j1(i) = -s * v0 + c * v1;
    }
    const Scalar h0 = h(j);
    const Scalar h1 = h(j + 1);
    h(j) = c * h0 + s * h1;
    h(j + 1) = -s * h0 + c * h1;
  }
  R.col(q - 1).head(q).setZero();
}

/// Folds one more row v' (with right-hand side beta) into an upper
/// triangular U (n x n) and its right-hand side c, so that the new U'U equals
/// the old U'U + v v' and U'c gains v beta (a row-wise QR update by Givens
/// rotations; the product U'U is never formed, so its condition number is
/// never squared). v is destroyed. Pass c == nullptr for no right-hand side.
template <class MatrixU, class VectorV, class VectorC>
void FoldRowIntoUpperFactor(MatrixU& U, VectorV& v, Eigen::Index n, VectorC* c_rhs,
                            typename MatrixU::Scalar beta) {
  using Scalar = typename MatrixU::Scalar;
  for (Eigen::Index k = 0; k < n; ++k) {
    const Scalar b = v(k);
    if (b == Scalar(0)) continue;
    const Scalar a = U(k, k);
    const Scalar h = std::hypot(a, b);
    const Scalar c = a / h;
    const Scalar s = b / h;
    U(k, k) = h;
    v(k) = Scalar(0);
    if (c_rhs != nullptr) {
      const Scalar c0 = (*c_rhs)(k);
      (*c_rhs)(k) = c * c0 + s * beta;
      beta = -s * c0 + c * beta;
    }
    for (Eigen::Index col = k + 1; col < n; ++col) {
      const Scalar u0 = U(k, col);
      const Scalar v0 = v(col);
      U(k, col) = c * u0 + s * v0;
      v(col) = -s * u0 + c * v0;
    }
  }
}

/// Uinv = U^-1 for upper triangular U (n x n), column by column on the
/// triangle only: n^3/6 multiply-adds, the same as one Cholesky.
template <class MatrixU, class MatrixOut>
void InvertUpperTriangular(const MatrixU& U, MatrixOut& U_inv, Eigen::Index n) {
  using Scalar = typename MatrixU::Scalar;
  U_inv.topLeftCorner(n, n).setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    auto column = U_inv.col(j).head(j + 1);
    column(j) = Scalar(1);
    U.topLeftCorner(j + 1, j + 1).template triangularView<Eigen::Upper>().solveInPlace(column);
  }
}

}  // namespace wbc::qp::internal
