#pragma once
// The dual active-set solver's working-set operations (dual_active_set.hpp
// declares the Workspace and includes this file after it): a constraint code's
// row and right-hand side, d = J'n for a normal n, the linear-dependence test,
// adding and dropping a constraint by factor updates, and the order in which
// the equalities are added. Not meant to be included on its own.
#include "control/qp/dual_active_set.hpp"

namespace wbc::qp {

// Constraint codes: -1-i is equality row i; 0 <= k < 2 mi is side k%2 of
// row k/2 (0: C_i x >= l_i, 1: -C_i x >= -u_i); 2 mi <= k is side k%2 of the
// bound on variable (k - 2 mi)/2. Every inequality side reads n'x >= b.

template <class Cap>
auto Workspace<Cap>::Rhs(const Problem<Cap>& p, int code) const -> Scalar {
  if (code < 0) return p.b_eq(-1 - code);
  const Index k = code;
  if (k < 2 * mi_) {
    return (k % 2 == 0) ? p.c_lower(k / 2) : -p.c_upper(k / 2);
  }
  const Index j = (k - 2 * mi_) / 2;
  return (k % 2 == 0) ? p.x_lower(j) : -p.x_upper(j);
}

template <class Cap>
auto Workspace<Cap>::Activity(const Problem<Cap>& p, int code) const -> Scalar {
  if (code < 0) return p.A_eq.row(-1 - code).head(n_).dot(x_.head(n_));
  const Index k = code;
  const Scalar sign = (k % 2 == 0) ? Scalar(1) : Scalar(-1);
  if (k < 2 * mi_) return sign * p.C.row(k / 2).head(n_).dot(x_.head(n_));
  return sign * x_((k - 2 * mi_) / 2);
}

template <class Cap>
void Workspace<Cap>::ComputeD(const Problem<Cap>& p, int code) {
  const auto J = J_.topLeftCorner(n_, n_);
  // d = J' a. The rows of a whole-body QP are sparse (a contact row touches
  // 3-12 of ~90 variables, a dynamics row ~20): with few nonzeros the sum of
  // a_k times row k of J costs nnz n instead of the dense product's n^2. The
  // row access is strided (~3x the cost per multiply-add of the dense
  // product), hence the cut at a quarter.
  // The sparse sum gathers a's nonzeros once, then takes for each column of
  // J (contiguous) the short dot product with them; a column whose nonzero
  // rows (col_end_) end above a's first nonzero gives 0 without a product.
  const auto multiply = [&](const auto& a) {
    Index nnz = 0;
    for (Index k = 0; k < n_; ++k) {
      if (a(k) != Scalar(0)) {
        nz_index_(nnz) = static_cast<int>(k);
        nz_value_(nnz) = a(k);
        ++nnz;
      }
    }
    if (4 * nnz > n_) {
      d_.head(n_).noalias() = J.transpose() * a.transpose();
      return;
    }
    const Index first = nnz > 0 ? nz_index_(0) : n_;
    const Index stride = J_.outerStride();
    for (Index k = 0; k < n_; ++k) {
      Scalar sum = 0;
      if (col_end_(k) > first) {
        const Scalar* column = J_.data() + k * stride;
        for (Index t = 0; t < nnz; ++t) sum += column[nz_index_(t)] * nz_value_(t);
      }
      d_(k) = sum;
    }
  };
  if (code < 0) {
    multiply(p.A_eq.row(-1 - code).head(n_));
    return;
  }
  const Index k = code;
  if (k < 2 * mi_) {
    multiply(p.C.row(k / 2).head(n_));
  } else {
    d_.head(n_) = J.row((k - 2 * mi_) / 2).transpose();
  }
  if (k % 2 == 1) d_.head(n_) = -d_.head(n_);
}

template <class Cap>
bool Workspace<Cap>::Dependent() const {
  if (q_ >= n_) return true;
  const Scalar tail = d_.segment(q_, n_ - q_).norm();
  return !(tail > options_.dependency_tolerance * d_.head(n_).norm());
}

template <class Cap>
void Workspace<Cap>::Append(int code) {
  internal::AppendConstraint(J_, R_, d_, h_, work_, col_end_, n_, q_);
  active_(q_) = code;
  if (code >= 0) is_active_(code) = 1;
  ++q_;
}

template <class Cap>
void Workspace<Cap>::Drop(Index position) {
  const int code = active_(position);
  if (code >= 0) is_active_(code) = 0;
  internal::RemoveConstraint(J_, R_, h_, col_end_, n_, q_, position);
  for (Index j = position; j + 1 < q_; ++j) {
    active_(j) = active_(j + 1);
    u_(j) = u_(j + 1);
  }
  --q_;
}

// The equalities are added in the order of their last nonzero column (ties
// by index): with a block-diagonal U (J0 = U^-1 block diagonal) a row over
// the first block only, like a whole-body QP's contact rows over q̈,
// reflects only that block of J (AppendConstraint), and its rows are added
// before the dense ones mix the blocks. Any order gives the same face; only
// which of two dependent rows is skipped can change. Insertion sort: at most
// me^2 / 2 comparisons, no heap, deterministic.
template <class Cap>
void Workspace<Cap>::OrderEqualities(const Problem<Cap>& p) {
  for (Index i = 0; i < me_; ++i) {
    Index last = n_;
    while (last > 0 && p.A_eq(i, last - 1) == Scalar(0)) --last;
    eq_key_(i) = static_cast<int>(last);
    Index j = i;
    while (j > 0 && eq_key_(eq_order_(j - 1)) > eq_key_(i)) {
      eq_order_(j) = eq_order_(j - 1);
      --j;
    }
    eq_order_(j) = static_cast<int>(i);
  }
}

}  // namespace wbc::qp
