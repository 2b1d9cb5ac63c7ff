#pragma once
// Dense convex QP by the dual active-set method of Goldfarb and Idnani
// ("A numerically stable dual method for solving strictly convex quadratic
// programs", Math. Programming 27, 1983), with the problem form, storage and
// options of qp_problem.hpp.
//
// Why this method. Measured (this implementation; the alternatives were
// weighed by their operation counts, not implemented):
// - The cost arrives as weighted least-squares tasks (weights 1e-13..1). The
//   dual method needs only a triangular factor U of H (H = U'U), which
//   least_squares_cost.hpp builds by QR of the weighted rows without ever
//   forming A'WA: cond(U) = sqrt(cond(H)). On a problem whose free
//   directions only a 1e-13 task sets, the solution's relative error is
//   below 1e-6 from the factor and 2.9e-3 from H = A'WA
//   (SolverProperties.LeastSquaresFormKeepsTinyWeightTasks). A primal
//   null-space or KKT method (qpOASES) works with H itself.
// - It starts from the unconstrained minimiser, is dual feasible throughout
//   and adds only violated constraints, so an infeasible problem ends after
//   finitely many steps with a certificate (a violated row that is a
//   nonpositive combination of active ones) instead of looping; a primal
//   method first needs a feasible point (a phase 1), which is where peers
//   loop on an infeasible wrench QP. Measured: 500 random infeasible WBC
//   problems all reported kInfeasible, within the iteration bound.
// - Steps are O(n^2) with the Householder/Givens updates of
//   factor_updates.hpp, never a refactorisation. On random WBC shapes
//   (control_qp_bench, x86-64 host; table in docs/readme-qp.md) a cold
//   solve of n = 110, 70 equalities, 150 rows takes 145 add/drop steps and
//   1.39 ms CPU, 27x one Eigen LLT of H (51 us); a warm solve of the next
//   tick re-adds 40 rows, needs 0 further steps and takes 0.56 ms, 11x the
//   LLT. A profile of that warm solve (perf): 35% J'n products and the
//   Householder reflections' own products, 20% applying reflections to J,
//   9% inverting U, 7% the LLT. The warm cost is dominated by rebuilding
//   J = U^-1 Q for a near-full active set (O(n^2 q) with q ~ n), which a
//   dual LDL' method (DAQP) would also pay on every tick where H changes;
//   the 3x-LLT aim of the issue is not met (see the README).
// - Warm start: the previous tick's active set is re-added with factor
//   updates only, x and the multipliers are recomputed in closed form on that
//   face, and rows whose multiplier came out negative are dropped (each drop
//   keeps the pair dual feasible), so the main loop starts from a valid dual
//   point. Measured: on 100 perturbed WBC problems every warm solve took
//   fewer add/drop steps than the cold one (SolverProperties.WarmStart...).
//
// Semidefinite H: when a Cholesky pivot is below Options::singular_tolerance
// the solver either reports kNotStrictlyConvex or (default) runs proximal
// point rounds: min 1/2 x'Hx + g'x + rho/2 |x - x_k|^2, each strictly convex
// and warm-started from the last, until the step is below
// Options::proximal_step_tolerance; the answer is checked against the
// original H and g.
//
// Honesty: before kOptimal is returned, the point passes its own KKT check
// (kkt_residuals.hpp) or the status is kNumericalFailure; kInfeasible is
// returned only with a Farkas certificate that holds beyond tolerance; x never
// holds NaN. A violated row whose certificate holds only within tolerance is
// round-off of rows the face already implies (a strict cascade's kept
// equalities, computed from an optimum that met an inequality to round-off,
// give exactly that): it is settled for the round, not added, and the face's
// point and multipliers are recomputed; the final KKT check still judges
// the answer. Every loop is bounded: the main loop by Options::max_iterations
// per round, the warm-start repair by the active-set size, the proximal
// rounds by Options::max_proximal_iterations. No heap in Solve (the
// allocation test proves it for fixed capacities); the same input and
// workspace state give bit-identical output.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "control/qp/cost_factor.hpp"
#include "control/qp/factor_updates.hpp"
#include "control/qp/kkt_residuals.hpp"
#include "control/qp/qp_problem.hpp"

namespace wbc::qp {

/// Everything Solve needs besides the problem: factors, iterates, the active
/// set and the warm-start memory. Fixed capacity: no heap ever (put it in
/// static storage on a board, it is large). Runtime capacity: allocated once
/// in the constructor.
template <class Cap>
class Workspace {
 public:
  using Scalar = typename Cap::Scalar;

  Workspace() requires(Cap::kFixed) { Init(Cap::kMaxVars, Cap::kMaxEq, Cap::kMaxIneq); }
  Workspace(int max_vars, int max_eq, int max_ineq) requires(!Cap::kFixed) {
    Init(max_vars, max_eq, max_ineq);
  }

  /// Forget the previous active set: the next solve starts cold.
  void ClearWarmStart() { warm_count_ = 0; }
  int WarmStartSize() const { return warm_count_; }

  /// Solves the problem; the status is also in solution.status.
  Status Solve(const Problem<Cap>& problem, const Options<Scalar>& options, Solution<Cap>& solution);

 private:
  using Index = Eigen::Index;
  static constexpr int kMaxSides =
      Cap::kFixed ? 2 * (Cap::kMaxIneq + Cap::kMaxVars) : Eigen::Dynamic;
  static constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();

  void Init(int max_vars, int max_eq, int max_ineq);
  bool CheckInput(const Problem<Cap>& p, const Solution<Cap>& s) const;
  bool Factor(const Problem<Cap>& p, Scalar rho, Scalar* diag_scale);
  Status SolveFace(const Problem<Cap>& p, const typename Cap::VectorN* g, bool warm);
  Status MainLoop(const Problem<Cap>& p);
  void ClosedForm(const Problem<Cap>& p);
  void ComputeD(const Problem<Cap>& p, int code);
  Scalar Rhs(const Problem<Cap>& p, int code) const;
  Scalar Activity(const Problem<Cap>& p, int code) const;
  bool Dependent() const;
  int MostViolated(const Problem<Cap>& p);
  void Append(int code);
  void OrderEqualities(const Problem<Cap>& p);
  void Drop(Index position);
  void RepairDualFeasibility(const Problem<Cap>& p);
  Status CertifyInfeasible(const Problem<Cap>& p, int code);
  Status Finish(const Problem<Cap>& p, Status status, Solution<Cap>& solution);
  bool IsFinite(Scalar v) const { return std::abs(v) < options_.infinity; }

  Options<Scalar> options_;
  Index n_ = 0, me_ = 0, mi_ = 0;
  Index q_ = 0;     // active constraints (equalities first)
  Index q_eq_ = 0;  // of which equalities
  int iterations_ = 0;
  int round_iterations_ = 0;
  int max_iterations_ = 0;
  int warm_additions_ = 0;
  int warm_count_ = 0;
  int skipped_eq_count_ = 0;

  typename Cap::MatrixNN F_;   // upper factor U of the (regularised) Hessian, H = U'U
  typename Cap::MatrixNN J0_;  // U^-1, the J of an empty active set
  typename Cap::MatrixNN J_;   // J = U^-1 Q
  typename Cap::MatrixNN R_;   // active normals in J coordinates: J'N = [R; 0]
  typename Cap::VectorN x_, x_center_, g_eff_, d_, z_, r_, u_, h_, work_, work2_, nz_value_;
  typename Cap::IndexN active_;       // codes: -1-i equality i, else an inequality side
  typename Cap::IndexN warm_active_;  // inequality sides active at the end of the last solve
  Eigen::Matrix<int, Cap::kMaxEq, 1> skipped_eq_;
  Eigen::Matrix<int, Cap::kMaxEq, 1> eq_order_;  // equalities by their last nonzero column
  Eigen::Matrix<int, Cap::kMaxEq, 1> eq_key_;
  typename Cap::IndexN col_end_;   // one past the last row where J's column k can be nonzero
  typename Cap::IndexN nz_index_;  // ComputeD: the nonzero columns of a row
  typename Cap::VectorI activity_, row_norm_;
  Eigen::Matrix<std::uint8_t, kMaxSides, 1> is_active_;
};

template <class Cap>
void Workspace<Cap>::Init(int max_vars, int max_eq, int max_ineq) {
  internal::InitStorage(F_, max_vars, max_vars);
  internal::InitStorage(J0_, max_vars, max_vars);
  internal::InitStorage(J_, max_vars, max_vars);
  internal::InitStorage(R_, max_vars, max_vars);
  for (auto* v : {&x_, &x_center_, &g_eff_, &d_, &z_, &r_, &u_, &h_, &work_, &work2_, &nz_value_}) {
    internal::InitStorage(*v, max_vars, 1);
  }
  internal::InitStorage(active_, max_vars, 1);
  internal::InitStorage(warm_active_, max_vars, 1);
  internal::InitStorage(skipped_eq_, max_eq, 1);
  internal::InitStorage(eq_order_, max_eq, 1);
  internal::InitStorage(eq_key_, max_eq, 1);
  internal::InitStorage(col_end_, max_vars, 1);
  internal::InitStorage(nz_index_, max_vars, 1);
  internal::InitStorage(activity_, max_ineq, 1);
  internal::InitStorage(row_norm_, max_ineq, 1);
  internal::InitStorage(is_active_, 2 * (max_ineq + max_vars), 1);
}

// x and u on the current face, from the factors alone (h = J'g, kept
// through every update):
//   x = -J2 h2 + J1 R^-T b_A,   u = R^-1 (R^-T b_A + h1).
template <class Cap>
void Workspace<Cap>::ClosedForm(const Problem<Cap>& p) {
  const Index n2 = n_ - q_;
  x_.head(n_).setZero();
  if (n2 > 0) x_.head(n_).noalias() -= J_.block(0, q_, n_, n2) * h_.segment(q_, n2);
  if (q_ > 0) {
    for (Index j = 0; j < q_; ++j) work2_(j) = Rhs(p, active_(j));
    const auto R = R_.topLeftCorner(q_, q_).template triangularView<Eigen::Upper>();
    R.transpose().solveInPlace(work2_.head(q_));
    x_.head(n_).noalias() += J_.block(0, 0, n_, q_) * work2_.head(q_);
    u_.head(q_) = work2_.head(q_) + h_.head(q_);
    R.solveInPlace(u_.head(q_));
  }
}

template <class Cap>
int Workspace<Cap>::MostViolated(const Problem<Cap>& p) {
  using std::abs;
  using std::max;
  const Scalar tol = options_.feasibility_tolerance;
  int best = -1;
  Scalar best_violation = 0;
  auto consider = [&](int code, Scalar violation, Scalar b, Scalar norm) {
    if (is_active_(code)) return;
    if (violation > tol * max(Scalar(1), abs(b) / norm) && violation > best_violation) {
      best_violation = violation;
      best = code;
    }
  };
  if (mi_ > 0) {
    activity_.head(mi_).noalias() = p.C.topLeftCorner(mi_, n_) * x_.head(n_);
    for (Index i = 0; i < mi_; ++i) {
      const Scalar norm = row_norm_(i);
      if (!(norm > 0)) continue;  // zero rows were settled by CheckInput
      const int code = static_cast<int>(2 * i);
      if (IsFinite(p.c_lower(i))) consider(code, (p.c_lower(i) - activity_(i)) / norm, p.c_lower(i), norm);
      if (IsFinite(p.c_upper(i))) consider(code + 1, (activity_(i) - p.c_upper(i)) / norm, p.c_upper(i), norm);
    }
  }
  for (Index j = 0; j < n_; ++j) {
    const int code = static_cast<int>(2 * mi_ + 2 * j);
    if (IsFinite(p.x_lower(j))) consider(code, p.x_lower(j) - x_(j), p.x_lower(j), Scalar(1));
    if (IsFinite(p.x_upper(j))) consider(code + 1, x_(j) - p.x_upper(j), p.x_upper(j), Scalar(1));
  }
  return best;
}

// The violated side `code` is (numerically) a combination N r of the active
// normals with r <= 0 on every active inequality. Any feasible x' then has
// n'x' = sum r_j n_j'x' <= sum r_j b_j, so b > sum r_j b_j proves that
// n'x' >= b cannot hold: infeasible. If the margin is within tolerance the
// violation itself was round-off: report that instead of a false verdict.
template <class Cap>
Status Workspace<Cap>::CertifyInfeasible(const Problem<Cap>& p, int code) {
  using std::abs;
  using std::max;
  Scalar implied = 0;
  Scalar scale = abs(Rhs(p, code));
  for (Index j = 0; j < q_; ++j) {
    const Scalar term = r_(j) * Rhs(p, active_(j));
    implied += term;
    scale = max(scale, abs(term));
  }
  const Scalar margin = Rhs(p, code) - implied;
  if (margin > options_.feasibility_tolerance * max(Scalar(1), scale)) return Status::kInfeasible;
  return Status::kNumericalFailure;
}

template <class Cap>
bool Workspace<Cap>::Factor(const Problem<Cap>& p, Scalar rho, Scalar* diag_scale) {
  return internal::FactorCost(p, n_, rho, options_.singular_tolerance, F_, J0_, work_, diag_scale);
}

template <class Cap>
bool Workspace<Cap>::CheckInput(const Problem<Cap>& p, const Solution<Cap>& s) const {
  const auto within = [](Index used, Index cap) { return used >= 0 && used <= cap; };
  if (p.num_vars < 1 || !within(p.num_vars, p.MaxVars()) || !within(p.num_eq, p.MaxEq()) ||
      !within(p.num_ineq, p.MaxIneq()) || !within(p.num_vars, x_.size()) ||
      !within(p.num_eq, skipped_eq_.size()) || !within(p.num_ineq, activity_.size()) ||
      !within(p.num_vars, s.x.size()) || !within(p.num_eq, s.y_eq.size()) ||
      !within(p.num_ineq, s.z_ineq.size())) {
    return false;
  }
  const Index n = p.num_vars;
  for (Index j = 0; j < n; ++j) {
    const bool column_ok = p.cost_form == CostForm::kHessian ? p.H.col(j).segment(j, n - j).allFinite()
                                                             : p.R.col(j).head(j + 1).allFinite();
    if (!column_ok) return false;
  }
  const auto no_nan = [](const auto& v) { return !(v.array() != v.array()).any(); };
  if (p.cost_form == CostForm::kFactor && !p.factor_rhs.head(n).allFinite()) return false;
  return p.g.head(n).allFinite() && p.A_eq.topLeftCorner(p.num_eq, n).allFinite() &&
         p.b_eq.head(p.num_eq).allFinite() && p.C.topLeftCorner(p.num_ineq, n).allFinite() &&
         no_nan(p.c_lower.head(p.num_ineq)) && no_nan(p.c_upper.head(p.num_ineq)) &&
         no_nan(p.x_lower.head(n)) && no_nan(p.x_upper.head(n));
}

template <class Cap>
Status Workspace<Cap>::Solve(const Problem<Cap>& problem, const Options<Scalar>& options,
                             Solution<Cap>& solution) {
  using std::abs;
  using std::max;
  options_ = options;
  iterations_ = 0;
  warm_additions_ = 0;
  q_ = 0;
  q_eq_ = 0;
  solution.iterations = 0;
  solution.warm_start_additions = 0;
  solution.proximal_iterations = 0;
  solution.num_active = 0;
  solution.objective = 0;
  solution.x.setZero();
  solution.y_eq.setZero();
  solution.z_ineq.setZero();
  solution.z_bounds.setZero();
  if (!CheckInput(problem, solution)) {
    solution.status = Status::kInvalidInput;
    return solution.status;
  }
  n_ = problem.num_vars;
  me_ = problem.num_eq;
  mi_ = problem.num_ineq;
  x_.head(n_).setZero();
  is_active_.head(2 * (mi_ + n_)).setZero();
  max_iterations_ = options.max_iterations > 0
                        ? options.max_iterations
                        : static_cast<int>(3 * (n_ + me_ + 2 * mi_ + 2 * n_) + 50);

  // Contradictory bounds and zero rows are decided before any arithmetic.
  const Scalar tol = options.feasibility_tolerance;
  for (Index i = 0; i < mi_; ++i) {
    row_norm_(i) = problem.C.row(i).head(n_).norm();
    const Scalar lo = problem.c_lower(i), hi = problem.c_upper(i);
    const Scalar slack_scale = max(Scalar(1), max(IsFinite(lo) ? abs(lo) : Scalar(0), IsFinite(hi) ? abs(hi) : Scalar(0)));
    if (IsFinite(lo) && IsFinite(hi) && lo > hi + tol * slack_scale) return Finish(problem, Status::kInfeasible, solution);
    if (!(row_norm_(i) > 0) && ((IsFinite(lo) && lo > tol * slack_scale) || (IsFinite(hi) && hi < -tol * slack_scale))) {
      return Finish(problem, Status::kInfeasible, solution);
    }
  }
  for (Index j = 0; j < n_; ++j) {
    const Scalar lo = problem.x_lower(j), hi = problem.x_upper(j);
    if (IsFinite(lo) && IsFinite(hi) && lo > hi + tol * max(Scalar(1), max(abs(lo), abs(hi)))) {
      return Finish(problem, Status::kInfeasible, solution);
    }
  }

  OrderEqualities(problem);
  Scalar diag_scale = 0;
  if (Factor(problem, Scalar(0), &diag_scale)) {
    return Finish(problem, SolveFace(problem, nullptr, options.warm_start), solution);
  }
  if (options.semidefinite == SemidefiniteHandling::kReport) {
    return Finish(problem, Status::kNotStrictlyConvex, solution);
  }
  const Scalar rho = options.proximal_weight * max(Scalar(1), diag_scale);
  if (!Factor(problem, rho, &diag_scale)) return Finish(problem, Status::kNumericalFailure, solution);
  x_center_.head(n_).setZero();
  Status status = Status::kIterationLimit;
  for (int round = 0; round < options.max_proximal_iterations; ++round) {
    g_eff_.head(n_) = problem.g.head(n_) - rho * x_center_.head(n_);
    solution.proximal_iterations = round + 1;
    const Status inner = SolveFace(problem, &g_eff_, round > 0 || options.warm_start);
    if (inner != Status::kOptimal) {
      status = inner;
      break;
    }
    const Scalar step = (x_.head(n_) - x_center_.head(n_)).cwiseAbs().maxCoeff();
    const Scalar size = x_.head(n_).cwiseAbs().maxCoeff();
    x_center_.head(n_) = x_.head(n_);
    // The warm set for the next round is this round's active set.
    warm_count_ = 0;
    for (Index j = q_eq_; j < q_; ++j) warm_active_(warm_count_++) = active_(j);
    if (step <= options.proximal_step_tolerance * (Scalar(1) + size)) {
      status = Status::kOptimal;
      break;
    }
  }
  return Finish(problem, status, solution);
}

// One strictly convex solve with the current factor and linear term g
// (nullptr: the problem's own, taken from factor_rhs in the factor form).
template <class Cap>
Status Workspace<Cap>::SolveFace(const Problem<Cap>& p, const typename Cap::VectorN* g, bool warm) {
  using std::abs;
  using std::max;
  J_.topLeftCorner(n_, n_) = J0_.topLeftCorner(n_, n_);
  for (Index k = 0; k < n_; ++k) col_end_(k) = static_cast<int>(k + 1);  // J0 is upper triangular
  if (g == nullptr && p.cost_form == CostForm::kFactor) {
    h_.head(n_) = -p.factor_rhs.head(n_);  // J0'g = R^-T (-R' factor_rhs)
  } else {
    const typename Cap::VectorN& g_used = g == nullptr ? p.g : *g;
    h_.head(n_).noalias() = J0_.topLeftCorner(n_, n_).transpose() * g_used.head(n_);
  }
  q_ = 0;
  round_iterations_ = 0;
  is_active_.head(2 * (mi_ + n_)).setZero();
  skipped_eq_count_ = 0;
  for (Index e = 0; e < me_; ++e) {
    const Index i = eq_order_(e);
    const int code = static_cast<int>(-1 - i);
    ComputeD(p, code);
    if (Dependent()) {
      skipped_eq_(skipped_eq_count_++) = static_cast<int>(i);
    } else {
      Append(code);
    }
  }
  q_eq_ = q_;
  if (warm) {
    for (int w = 0; w < warm_count_; ++w) {
      const int code = warm_active_(w);
      if (code < 0 || code >= 2 * (mi_ + n_) || is_active_(code) || !IsFinite(Rhs(p, code))) continue;
      if (code < 2 * mi_ && !(row_norm_(code / 2) > 0)) continue;
      ComputeD(p, code);
      if (Dependent()) continue;
      Append(code);
      ++warm_additions_;
    }
  }
  ClosedForm(p);
  RepairDualFeasibility(p);
  // A dependent equality is redundant if the face already satisfies it.
  for (int k = 0; k < skipped_eq_count_; ++k) {
    const Index i = skipped_eq_(k);
    const Scalar residual = abs(p.A_eq.row(i).head(n_).dot(x_.head(n_)) - p.b_eq(i));
    const Scalar scale = max(Scalar(1), max(abs(p.b_eq(i)), p.A_eq.row(i).head(n_).cwiseAbs().dot(x_.head(n_).cwiseAbs())));
    if (residual > options_.feasibility_tolerance * scale) return Status::kInfeasible;
  }
  return MainLoop(p);
}

// A negative multiplier means that side would rather leave the face: drop the
// worst and recompute until the pair (x, u) is dual feasible (bounded by the
// active set's size).
template <class Cap>
void Workspace<Cap>::RepairDualFeasibility(const Problem<Cap>& p) {
  while (q_ > q_eq_) {
    Index worst = -1;
    Scalar worst_u = 0;
    for (Index j = q_eq_; j < q_; ++j) {
      if (u_(j) < worst_u) {
        worst_u = u_(j);
        worst = j;
      }
    }
    if (worst < 0) break;
    Drop(worst);
    ClosedForm(p);
  }
}

template <class Cap>
Status Workspace<Cap>::MainLoop(const Problem<Cap>& p) {
  using std::max;
  for (;;) {
    const int code = MostViolated(p);
    if (code < 0) {
      // Optimal on this face: recompute x and u from the factors, which is
      // more accurate than the sum of the steps that led here.
      ClosedForm(p);
      return Status::kOptimal;
    }
    Scalar slack = Activity(p, code) - Rhs(p, code);  // < 0: violated
    Scalar u_new = 0;
    for (;;) {
      if (round_iterations_ >= max_iterations_) return Status::kIterationLimit;
      ComputeD(p, code);
      const bool dependent = Dependent();
      // r = R^-1 d1: how the active multipliers change per unit of u_new.
      if (q_ > 0) {
        r_.head(q_) = d_.head(q_);
        R_.topLeftCorner(q_, q_).template triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
      }
      Scalar t1 = kInf;  // partial (dual) step: the first active inequality to reach u = 0
      Index blocking = -1;
      for (Index j = q_eq_; j < q_; ++j) {
        if (r_(j) > 0) {
          const Scalar ratio = u_(j) / r_(j);
          if (ratio < t1) {
            t1 = ratio;
            blocking = j;
          }
        }
      }
      Scalar t2 = kInf;  // full step: the violated side becomes active
      if (!dependent) {
        const Index n2 = n_ - q_;
        z_.head(n_).noalias() = J_.block(0, q_, n_, n2) * d_.segment(q_, n2);
        t2 = max(Scalar(0), -slack) / d_.segment(q_, n2).squaredNorm();
      }
      if (t1 == kInf && t2 == kInf) {
        if (CertifyInfeasible(p, code) == Status::kInfeasible) return Status::kInfeasible;
        // Round-off (see Honesty above): this side is settled for the round
        // (MostViolated skips it; is_active_ 2 is not in active_), and the
        // partial steps taken towards it are undone by solving on the face.
        is_active_(code) = 2;
        ClosedForm(p);
        RepairDualFeasibility(p);
        break;
      }
      ++iterations_;
      ++round_iterations_;
      if (t2 <= t1) {
        x_.head(n_) += t2 * z_.head(n_);
        if (q_ > 0) u_.head(q_) -= t2 * r_.head(q_);
        u_(q_) = u_new + t2;
        Append(code);
        break;
      }
      if (!dependent) {
        x_.head(n_) += t1 * z_.head(n_);
        slack = Activity(p, code) - Rhs(p, code);
      }
      u_.head(q_) -= t1 * r_.head(q_);
      u_new += t1;
      Drop(blocking);
    }
    if (!x_.head(n_).allFinite()) return Status::kNumericalFailure;
  }
}

template <class Cap>
Status Workspace<Cap>::Finish(const Problem<Cap>& p, Status status, Solution<Cap>& solution) {
  const Index n = n_ = p.num_vars;
  solution.iterations = iterations_;
  solution.warm_start_additions = warm_additions_;
  solution.num_active = static_cast<int>(q_);
  if (status != Status::kInvalidInput) {
    // Remember this active set for the next solve, whatever the outcome.
    warm_count_ = 0;
    for (Index j = q_eq_; j < q_; ++j) warm_active_(warm_count_++) = active_(j);
  }
  const bool finite = x_.head(n).allFinite() && (q_ == 0 || u_.head(q_).allFinite());
  if (finite) solution.x.head(n) = x_.head(n);
  if (status == Status::kOptimal && finite) {
    for (Index j = 0; j < q_; ++j) {
      const int code = active_(j);
      if (code < 0) {
        solution.y_eq(-1 - code) = u_(j);
        continue;
      }
      const Scalar signed_u = (code % 2 == 0) ? u_(j) : -u_(j);
      if (code < 2 * mi_) {
        solution.z_ineq(code / 2) += signed_u;
      } else {
        solution.z_bounds((code - 2 * mi_) / 2) += signed_u;
      }
    }
    MultiplyHessian(p, solution.x, work_);
    solution.objective = Scalar(0.5) * solution.x.head(n).dot(work_.head(n)) + p.g.head(n).dot(solution.x.head(n));
    const KktResiduals<Scalar> kkt = ComputeKktResiduals(p, solution, work_, work2_, options_.infinity);
    if (!(kkt.Max() <= options_.kkt_tolerance) || !std::isfinite(solution.objective)) {
      status = Status::kNumericalFailure;
    }
  } else if (!finite) {
    status = Status::kNumericalFailure;
  }
  if (status != Status::kOptimal) {
    solution.objective = 0;
    solution.y_eq.setZero();
    solution.z_ineq.setZero();
    solution.z_bounds.setZero();
  }
  solution.status = status;
  return status;
}

}  // namespace wbc::qp

// The working-set operations (constraint rows, J'n, add, drop, equality
// order) are in their own file, along the class's seam.
#include "control/qp/dual_active_set_working_set.hpp"
