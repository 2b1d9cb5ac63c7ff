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
#include <algorithm>
#include <cmath>

namespace wbc::qp::internal {

/// Appends a constraint whose d = J' n_new is given (d has n entries, and is
/// overwritten): reflects d(q..n-1) onto its first entry, applies the same
/// reflection to J's columns q..n-1 and to h = J'g, and writes R's column q.
/// The caller has checked that d(q..n-1) is not (numerically) zero, so q < n.
///
/// col_end(k) is one past the last row where J's column k can be nonzero
/// (J0 = U^-1 is upper triangular: k + 1). The reflection only mixes the
/// columns q..e-1, e one past d's last nonzero (beyond it v is zero), and
/// only over the rows where one of them is nonzero: a whole-body QP whose U
/// is block diagonal (the q̈, τ and ρ tasks do not share columns) and whose
/// equality rows are sparse reflects blocks of J instead of all n rows and
/// n - q columns. Same reflection, same J to rounding (the skipped
/// operations are 0 = 0 - tau 0).
template <class MatrixJ, class MatrixR, class VectorD, class VectorH, class VectorW, class VectorE>
void AppendConstraint(MatrixJ& J, MatrixR& R, VectorD& d, VectorH& h, VectorW& work, VectorE& col_end,
                      Eigen::Index n, Eigen::Index q) {
  using Scalar = typename MatrixJ::Scalar;
  using Index = Eigen::Index;
  Index end = n;
  while (end > q + 1 && d(end - 1) == Scalar(0)) --end;
  const Index tail = end - q;
  if (tail > 1) {
    Index rows = 0;
    for (Index k = q; k < end; ++k) rows = std::max<Index>(rows, static_cast<Index>(col_end(k)));
    Scalar tau;
    Scalar beta;
    auto d_tail = d.segment(q, tail);
    d_tail.makeHouseholderInPlace(tau, beta);
    auto J_tail = J.block(0, q, rows, tail);
    J_tail.applyHouseholderOnTheRight(d.segment(q + 1, tail - 1), tau, work.data());
    auto h_tail = h.segment(q, tail);
    h_tail.applyHouseholderOnTheLeft(d.segment(q + 1, tail - 1), tau, work.data());
    d(q) = beta;
    for (Index k = q; k < end; ++k) col_end(k) = static_cast<typename VectorE::Scalar>(rows);
  }
  R.col(q).head(q + 1) = d.head(q + 1);
}

/// Removes the active constraint at position k of q: shifts R's columns
/// k+1..q-1 left and rotates the Hessenberg part back to triangular, rotating
/// J's columns (over the rows where either can be nonzero, col_end as in
/// AppendConstraint) and h = J'g alike.
template <class MatrixJ, class MatrixR, class VectorH, class VectorE>
void RemoveConstraint(MatrixJ& J, MatrixR& R, VectorH& h, VectorE& col_end, Eigen::Index n, Eigen::Index q,
                      Eigen::Index k) {
  using Scalar = typename MatrixJ::Scalar;
  using Index = Eigen::Index;
  for (Index j = k; j + 1 < q; ++j) {
    R.col(j).head(j + 2) = R.col(j + 1).head(j + 2);
  }
  for (Index j = k; j + 1 < q; ++j) {
    const Scalar a = R(j, j);
    const Scalar b = R(j + 1, j);
    if (b == Scalar(0)) continue;
    const Scalar radius = std::hypot(a, b);
    const Scalar c = a / radius;
    const Scalar s = b / radius;
    // Rows j, j+1 of R over the columns j..q-2 that remain.
    for (Index col = j; col + 1 < q; ++col) {
      const Scalar r0 = R(j, col);
      const Scalar r1 = R(j + 1, col);
      R(j, col) = c * r0 + s * r1;
      R(j + 1, col) = -s * r0 + c * r1;
    }
    R(j + 1, j) = Scalar(0);
    // J' N = R must still hold: J's columns j, j+1 take the same rotation.
    const Index rows = std::min<Index>(n, std::max<Index>(col_end(j), col_end(j + 1)));
    col_end(j) = col_end(j + 1) = static_cast<typename VectorE::Scalar>(rows);
    auto J_j = J.col(j).head(rows);
    auto J_j1 = J.col(j + 1).head(rows);
    for (Index i = 0; i < rows; ++i) {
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

/// The same fold on U stored by rows: Ut = U' (column k of Ut is row k of U,
/// contiguous, so the rotation of two rows is one vectorised Eigen kernel)
/// with row_end(k) one past the last column where row k of U can be nonzero
/// (0 for a row not yet touched). The rotation at k then stops at
/// max(row_end(k), end of v's nonzeros): beyond it both rows are zero. A
/// whole-body cost has a dense q̈ block and diagonal τ, ρ regularisation:
/// its q̈ rows fold in O(nq̈^2) and each diagonal row in O(1) instead of
/// O(n^2). Same rotations as FoldRowIntoUpperFactor, same U (to rounding of
/// the vectorised kernel; the skipped operations are 0 = c 0 + s 0).
/// temp: a vector of n entries (overwritten).
template <class MatrixUt, class VectorEnd, class VectorV, class VectorC>
void FoldRowIntoUpperFactorByRows(MatrixUt& Ut, VectorEnd& row_end, VectorV& v, Eigen::Index n,
                                  VectorC& c_rhs, typename MatrixUt::Scalar beta, VectorV& temp) {
  using Scalar = typename MatrixUt::Scalar;
  using Index = Eigen::Index;
  Index v_end = n;
  while (v_end > 0 && v(v_end - 1) == Scalar(0)) --v_end;
  for (Index k = 0; k < v_end; ++k) {
    const Scalar b = v(k);
    if (b == Scalar(0)) continue;
    const Scalar a = Ut(k, k);
    const Scalar h = std::hypot(a, b);
    const Scalar c = a / h;
    const Scalar s = b / h;
    Ut(k, k) = h;
    v(k) = Scalar(0);
    const Scalar c0 = c_rhs(k);
    c_rhs(k) = c * c0 + s * beta;
    beta = -s * c0 + c * beta;
    const Index end = std::max<Index>(static_cast<Index>(row_end(k)), v_end);
    if (end > k + 1) {
      // Three whole-segment expressions (vectorised) through temp, not a
      // loop over pairs (Eigen's apply_rotation_in_the_plane took its scalar
      // path here: 3x the instructions).
      const Index len = end - k - 1;
      auto u_row = Ut.col(k).segment(k + 1, len);
      auto v_part = v.segment(k + 1, len);
      auto t = temp.head(len);
      t = c * u_row + s * v_part;
      v_part = c * v_part - s * u_row;
      u_row = t;
    }
    row_end(k) = static_cast<typename VectorEnd::Scalar>(std::max<Index>(end, k + 1));
    v_end = std::max(v_end, end);
  }
}

/// Folds a block of m rows at once (A: the rows, column k of A contiguous;
/// b: their right-hand sides; both destroyed) into the by-rows factor of
/// FoldRowIntoUpperFactorByRows: one Householder reflection per column k
/// maps [U_kk; A(0:m, k)] onto [|.|; 0] and is applied to row k of U and to
/// A over the columns k+1..e-1, e = max(row_end(k), the block's extent).
/// That is the QR of [U; A] (Golub & Van Loan 5.2): 4 flops per entry of A
/// and column where the rotations of m single rows take 6 and m hypot
/// calls, as one GEMV and one rank-1 update per column. temp: n entries. The diagonal stays positive (beta = +|.|, with
/// U_kk - beta = -sigma / (U_kk + beta) when U_kk > 0, which does not
/// cancel), so U is the one with a positive diagonal, like the rotations'.
template <class MatrixUt, class VectorEnd, class MatrixA, class VectorB, class VectorC>
void FoldRowBlockIntoUpperFactorByRows(MatrixUt& Ut, VectorEnd& row_end, MatrixA& A, VectorB& b, Eigen::Index m,
                                       Eigen::Index n, VectorC& c_rhs, VectorC& temp) {
  using Scalar = typename MatrixUt::Scalar;
  using Index = Eigen::Index;
  using std::sqrt;
  if (m <= 0) return;
  Index a_end = n;
  while (a_end > 0 && !(A.col(a_end - 1).head(m).array() != Scalar(0)).any()) --a_end;
  auto b_block = b.head(m);
  for (Index k = 0; k < a_end; ++k) {
    auto x = A.col(k).head(m);
    const Scalar sigma = x.squaredNorm();
    if (sigma == Scalar(0)) continue;
    const Scalar alpha = Ut(k, k);
    const Scalar beta = sqrt(alpha * alpha + sigma);
    const Scalar v0 = alpha > Scalar(0) ? -sigma / (alpha + beta) : alpha - beta;
    const Scalar tau = -v0 / beta;
    x /= v0;  // the reflector's tail, v = [1; x]
    Ut(k, k) = beta;
    const Index end = std::max<Index>(static_cast<Index>(row_end(k)), a_end);
    if (end > k + 1) {
      // w = tau (U_k,k+1.. + A' v): one GEMV; then a rank-1 update of A.
      const Index len = end - k - 1;
      auto A_right = A.block(0, k + 1, m, len);
      auto u_row = Ut.col(k).segment(k + 1, len);
      auto w = temp.head(len);
      w.noalias() = A_right.transpose() * x;
      w += u_row;
      w *= tau;
      u_row -= w;
      A_right.noalias() -= x * w.transpose();
    }
    const Scalar s = tau * (c_rhs(k) + b_block.dot(x));
    c_rhs(k) -= s;
    b_block -= s * x;
    row_end(k) = static_cast<typename VectorEnd::Scalar>(std::max<Index>(end, k + 1));
    a_end = std::max(a_end, end);
  }
}

/// Uinv = U^-1 for upper triangular U (n x n), column by column: column j
/// solves U x = e_j by back substitution in column form (x_k /= U_kk, then
/// x_0..k-1 -= x_k U_0..k-1,k), skipping every k with x_k == 0. At most
/// n^3/6 multiply-adds; a U with zero blocks (a whole-body cost whose τ and ρ
/// parts are diagonal) costs only its dense blocks'.
template <class MatrixU, class MatrixOut>
void InvertUpperTriangular(const MatrixU& U, MatrixOut& U_inv, Eigen::Index n) {
  using Scalar = typename MatrixU::Scalar;
  U_inv.topLeftCorner(n, n).setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    auto x = U_inv.col(j);
    x(j) = Scalar(1);
    for (Eigen::Index k = j; k >= 0; --k) {
      if (x(k) == Scalar(0)) continue;
      x(k) /= U(k, k);
      if (k > 0) x.head(k) -= x(k) * U.col(k).head(k);
    }
  }
}

}  // namespace wbc::qp::internal
