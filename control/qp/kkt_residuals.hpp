#pragma once
// KKT residuals of a QP solution (qp_problem.hpp), each relative to the size
// of the terms it is made of, so one tolerance fits any scaling:
//   stationarity     |H x + g - A'y - C'z - z_x|_inf / max(1, |Hx|, |g|, |A'y|, |C'z|, |z_x|)
//   primal           worst violation of A x = b, l <= C x <= u, x_l <= x <= x_u,
//                    each over max(1, |b|, |row| |x|)
//   dual             worst multiplier of the wrong sign (z > 0 on a row whose lower
//                    side is infinite, z < 0 where the upper side is), over max(1, |z|)
//   complementarity  worst |z| * slack of the side it belongs to, over max(1, |z| |row| |x|)
// The solver checks its own answer with this before it says "optimal"; the
// tests check it independently.
#include <algorithm>
#include <cmath>

#include "control/qp/qp_problem.hpp"

namespace wbc::qp {

template <typename Scalar>
struct KktResiduals {
  Scalar stationarity = 0;
  Scalar primal = 0;
  Scalar dual = 0;
  Scalar complementarity = 0;
  Scalar Max() const { return std::max(std::max(stationarity, primal), std::max(dual, complementarity)); }
};

namespace internal {
template <typename Scalar>
bool IsFiniteBound(Scalar value, Scalar infinity) {
  return std::abs(value) < infinity;
}

/// Residual contribution of one two-sided constraint lower <= a <= upper
/// with multiplier z and scale (|row| |x|).
template <typename Scalar>
void AccumulateSide(Scalar activity, Scalar lower, Scalar upper, Scalar z, Scalar scale,
                    Scalar infinity, KktResiduals<Scalar>& out) {
  using std::abs;
  using std::max;
  const bool has_lower = IsFiniteBound(lower, infinity);
  const bool has_upper = IsFiniteBound(upper, infinity);
  if (has_lower) {
    out.primal = max(out.primal, (lower - activity) / max(Scalar(1), max(abs(lower), scale)));
  }
  if (has_upper) {
    out.primal = max(out.primal, (activity - upper) / max(Scalar(1), max(abs(upper), scale)));
  }
  const Scalar z_scale = max(Scalar(1), abs(z));
  if (z > 0) {
    if (!has_lower) {
      out.dual = max(out.dual, z / z_scale);
    } else {
      out.complementarity = max(out.complementarity,
                                abs(z * (activity - lower)) / max(Scalar(1), abs(z) * max(scale, abs(lower))));
    }
  } else if (z < 0) {
    if (!has_upper) {
      out.dual = max(out.dual, -z / z_scale);
    } else {
      out.complementarity = max(out.complementarity,
                                abs(z * (upper - activity)) / max(Scalar(1), abs(z) * max(scale, abs(upper))));
    }
  }
}
}  // namespace internal

/// H x for either cost form, into out (size n).
template <class Cap, typename OutVector>
void MultiplyHessian(const Problem<Cap>& problem, const typename Cap::VectorN& x, OutVector& out) {
  const Eigen::Index n = problem.num_vars;
  if (problem.cost_form == CostForm::kHessian) {
    out.head(n).noalias() =
        problem.H.topLeftCorner(n, n).template selfadjointView<Eigen::Lower>() * x.head(n);
  } else {
    out.head(n).noalias() = problem.R.topLeftCorner(n, n).template triangularView<Eigen::Upper>() * x.head(n);
    out.head(n) = problem.R.topLeftCorner(n, n).template triangularView<Eigen::Upper>().transpose() *
                  out.head(n);
  }
}

/// Residuals of (x, multipliers) for the problem. scratch_n1, scratch_n2 are
/// vectors of the problem's variable capacity (kept by the caller, so this
/// allocates nothing).
template <class Cap>
KktResiduals<typename Cap::Scalar> ComputeKktResiduals(const Problem<Cap>& problem,
                                                      const Solution<Cap>& solution,
                                                      typename Cap::VectorN& scratch_n1,
                                                      typename Cap::VectorN& scratch_n2,
                                                      typename Cap::Scalar infinity) {
  using Scalar = typename Cap::Scalar;
  using std::abs;
  using std::max;
  const Eigen::Index n = problem.num_vars;
  const Eigen::Index me = problem.num_eq;
  const Eigen::Index mi = problem.num_ineq;
  KktResiduals<Scalar> out;
  const auto x = solution.x.head(n);
  const Scalar x_norm = n > 0 ? x.cwiseAbs().maxCoeff() : Scalar(0);

  // Stationarity: r = Hx + g - A'y - C'z - z_x, accumulated term by term so
  // the scale is the largest of the terms.
  MultiplyHessian(problem, solution.x, scratch_n1);
  Scalar scale = max(Scalar(1), n > 0 ? scratch_n1.head(n).cwiseAbs().maxCoeff() : Scalar(0));
  if (n > 0) scale = max(scale, problem.g.head(n).cwiseAbs().maxCoeff());
  scratch_n1.head(n) += problem.g.head(n);
  if (me > 0) {
    scratch_n2.head(n).noalias() = problem.A_eq.topLeftCorner(me, n).transpose() * solution.y_eq.head(me);
    scale = max(scale, scratch_n2.head(n).cwiseAbs().maxCoeff());
    scratch_n1.head(n) -= scratch_n2.head(n);
  }
  if (mi > 0) {
    scratch_n2.head(n).noalias() = problem.C.topLeftCorner(mi, n).transpose() * solution.z_ineq.head(mi);
    scale = max(scale, scratch_n2.head(n).cwiseAbs().maxCoeff());
    scratch_n1.head(n) -= scratch_n2.head(n);
  }
  if (n > 0) {
    scale = max(scale, solution.z_bounds.head(n).cwiseAbs().maxCoeff());
    scratch_n1.head(n) -= solution.z_bounds.head(n);
    out.stationarity = scratch_n1.head(n).cwiseAbs().maxCoeff() / scale;
  }

  for (Eigen::Index i = 0; i < me; ++i) {
    const Scalar row_scale = problem.A_eq.row(i).head(n).cwiseAbs().maxCoeff() * x_norm;
    const Scalar activity = problem.A_eq.row(i).head(n).dot(x);
    out.primal = max(out.primal, abs(activity - problem.b_eq(i)) /
                                     max(Scalar(1), max(abs(problem.b_eq(i)), row_scale)));
  }
  for (Eigen::Index i = 0; i < mi; ++i) {
    const Scalar row_scale = problem.C.row(i).head(n).cwiseAbs().maxCoeff() * x_norm;
    internal::AccumulateSide(problem.C.row(i).head(n).dot(x), problem.c_lower(i), problem.c_upper(i),
                             solution.z_ineq(i), row_scale, infinity, out);
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    internal::AccumulateSide(x(j), problem.x_lower(j), problem.x_upper(j), solution.z_bounds(j),
                             abs(x(j)), infinity, out);
  }
  return out;
}

}  // namespace wbc::qp
