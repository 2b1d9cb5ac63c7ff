#pragma once
// Which cost term holds each active constraint of a QP solution.
//
// A weighted least-squares cost is a sum of terms f_i(x) = w_i |A_i x - b_i|^2.
// At the optimum, stationarity (kkt_residuals.hpp) reads
//   Σ_i ∇f_i(x) = H x + g = N λ,
// N's columns the normals of the active constraints (A_eq's rows, the active
// rows of C, unit vectors for the active bounds), λ their multipliers. The
// map from a gradient to multipliers is linear, so each term's gradient,
// projected on its own, λ_i = N⁺ ∇f_i(x), says what that term asks of each
// constraint, and Σ_i λ_i = λ. A multiplier held mostly by one term names the
// task that drives the solution onto that constraint: the question "which
// task puts this sole's CoP in its corner" has a number per task.
//
// N⁺ is the minimum-norm pseudo-inverse: with linearly dependent active
// constraints the split among them is the smallest one, which need not be
// the solver's; the report says how far the two are apart.
//
// Only the sum of the gradients lies in the range of N; each term's own
// gradient has a part outside it (what the term would move along the active
// set, held by the other terms), which the Euclidean projection drops. So a
// term's share depends on the units of X's variables (q̈ in rad/s², τ in N m,
// forces in N): scale one and the shares move, their sum does not. Read the
// shares as which terms lean on a constraint and with what sign, not as exact
// fractions. (A split in the metric of the reduced Hessian would be free of
// units, and dearer.)
//
// Host-side diagnostics (the simulator's QP report, tests): run-time sized
// Eigen, allocates. Never in a tick.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "control/qp/qp_problem.hpp"

namespace wbc::qp {

/// One constraint of a solution's active set.
struct ActiveConstraint {
  enum Kind { kEquality, kInequality, kBound };
  Kind kind;
  int index;          ///< the row of A_eq or C, or the variable
  int side;           ///< +1 at the lower side, -1 at the upper, 0 an equality
  double multiplier;  ///< the solver's (y_eq, z_ineq or z_bounds; > 0 at a lower side)
  double value;       ///< the constrained quantity at x (A x, C x or x)
};

/// The active set the solver reports: the equalities, and every inequality
/// and bound with a non-zero multiplier (a side at its bound with a zero
/// multiplier holds nothing, so it is left out).
template <class Cap>
std::vector<ActiveConstraint> ActiveConstraintsOf(const Problem<Cap>& p, const Solution<Cap>& s) {
  std::vector<ActiveConstraint> out;
  const Eigen::Index n = p.num_vars;
  const auto x = s.x.head(n);
  for (int e = 0; e < p.num_eq; ++e) {
    out.push_back({ActiveConstraint::kEquality, e, 0, s.y_eq(e), p.A_eq.row(e).head(n).dot(x)});
  }
  for (int i = 0; i < p.num_ineq; ++i) {
    const double z = s.z_ineq(i);
    if (z != 0.0) out.push_back({ActiveConstraint::kInequality, i, z > 0.0 ? 1 : -1, z, p.C.row(i).head(n).dot(x)});
  }
  for (int j = 0; j < n; ++j) {
    const double z = s.z_bounds(j);
    if (z != 0.0) out.push_back({ActiveConstraint::kBound, j, z > 0.0 ? 1 : -1, z, x(j)});
  }
  return out;
}

/// The normals of `active` as the columns of an n x m matrix (N above).
template <class Cap>
Eigen::MatrixXd ActiveNormals(const Problem<Cap>& p, const std::vector<ActiveConstraint>& active) {
  const Eigen::Index n = p.num_vars;
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(active.size()));
  for (std::size_t k = 0; k < active.size(); ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    const ActiveConstraint& a = active[k];
    if (a.kind == ActiveConstraint::kEquality) N.col(col) = p.A_eq.row(a.index).head(n).transpose();
    if (a.kind == ActiveConstraint::kInequality) N.col(col) = p.C.row(a.index).head(n).transpose();
    if (a.kind == ActiveConstraint::kBound) N(a.index, col) = 1.0;
  }
  return N;
}

struct MultiplierAttribution {
  Eigen::MatrixXd share;     ///< active constraints x terms: λ_i, column i the term's
  Eigen::VectorXd multiplier;  ///< Σ_i λ_i = N⁺ Σ_i ∇f_i
  /// |Σ_i ∇f_i - N Σ_i λ_i|_inf: the part of the gradient no active
  /// constraint holds (zero at an optimum, to rounding).
  double stationarity = 0.0;
};

/// gradients: n x terms, column i the gradient of term i at the solution.
inline MultiplierAttribution AttributeMultipliers(const Eigen::MatrixXd& normals, const Eigen::MatrixXd& gradients) {
  MultiplierAttribution out;
  if (normals.cols() == 0 || normals.rows() == 0) {
    out.share = Eigen::MatrixXd::Zero(normals.cols(), gradients.cols());
    out.multiplier = Eigen::VectorXd::Zero(normals.cols());
    out.stationarity = gradients.size() == 0 ? 0.0 : gradients.rowwise().sum().cwiseAbs().maxCoeff();
    return out;
  }
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(normals);
  out.share = cod.solve(gradients);
  out.multiplier = out.share.rowwise().sum();
  const Eigen::VectorXd total = gradients.rowwise().sum();
  out.stationarity = (total - normals * out.multiplier).cwiseAbs().maxCoeff();
  return out;
}

/// The gradient of w |A x - b|^2 at x: 2 w A' (A x - b).
template <class DerivedA, class DerivedB, class DerivedX>
Eigen::VectorXd LeastSquaresGradient(double weight, const Eigen::MatrixBase<DerivedA>& A,
                                     const Eigen::MatrixBase<DerivedB>& b, const Eigen::MatrixBase<DerivedX>& x) {
  return 2.0 * weight * (A.transpose() * (A * x - b));
}

}  // namespace wbc::qp
