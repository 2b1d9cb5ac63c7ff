#pragma once
// Random QPs of whole-body-control shape for the solver's tests and
// benchmark: feasible by construction (a known point satisfies every row),
// with a linear term large enough that many rows end up active, or
// infeasible by construction (with the reason built in).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "control/qp/least_squares_cost.hpp"
#include "control/qp/qp_problem.hpp"

namespace wbc::qp::testing {

struct RandomShape {
  int num_vars = 80;
  int num_eq = 20;
  int num_ineq = 100;
  double active_push = 10.0;       // size of g relative to H: more active rows when larger
  double infinite_side_share = 0.3; // share of row sides left infinite
  double bound_share = 0.5;        // share of variables with finite bounds
};

/// A WBC-sized shape drawn from the ranges: 60-110 variables,
/// 6-70 equalities (fewer than variables), 50-150 inequality rows.
inline RandomShape DrawWbcShape(std::mt19937_64& rng) {
  RandomShape shape;
  shape.num_vars = std::uniform_int_distribution<int>(60, 110)(rng);
  shape.num_eq = std::uniform_int_distribution<int>(6, std::min(70, shape.num_vars - 10))(rng);
  shape.num_ineq = std::uniform_int_distribution<int>(50, 150)(rng);
  return shape;
}

/// Fills a feasible problem; x_feasible receives the interior point used.
template <class Cap>
void FillFeasible(const RandomShape& shape, std::mt19937_64& rng, Problem<Cap>& p,
                  Eigen::VectorXd* x_feasible = nullptr, bool least_squares = false) {
  using Scalar = typename Cap::Scalar;
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = shape.num_vars;
  p.Reset(n, shape.num_eq, shape.num_ineq);
  Eigen::VectorXd x0(n);
  for (int j = 0; j < n; ++j) x0(j) = normal(rng);
  const auto random_matrix = [&](int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
    return m;
  };
  if (least_squares) {
    // Three tasks of falling weight, the last full rank so H is definite.
    BeginLeastSquaresCost(p);
    typename Cap::VectorN scratch = p.g;
    const double weights[] = {1.0, 1e-3, 1e-6};
    const int rows[] = {n / 2, n / 3, n};
    for (int t = 0; t < 3; ++t) {
      const Eigen::MatrixXd A_task = random_matrix(rows[t], n);
      Eigen::VectorXd b_task(rows[t]);
      for (int i = 0; i < rows[t]; ++i) b_task(i) = shape.active_push * normal(rng);
      AddLeastSquaresTask(p, A_task.cast<Scalar>(), b_task.cast<Scalar>(), Scalar(weights[t]), scratch);
    }
  } else {
    const Eigen::MatrixXd M = random_matrix(n, n);
    const Eigen::MatrixXd H = M.transpose() * M / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
    p.H.topLeftCorner(n, n) = H.cast<Scalar>();
    for (int j = 0; j < n; ++j) p.g(j) = static_cast<Scalar>(shape.active_push * normal(rng));
  }
  const Eigen::MatrixXd A = random_matrix(shape.num_eq, n);
  p.A_eq.topLeftCorner(shape.num_eq, n) = A.cast<Scalar>();
  p.b_eq.head(shape.num_eq) = (A * x0).cast<Scalar>();
  const Eigen::MatrixXd C = random_matrix(shape.num_ineq, n);
  p.C.topLeftCorner(shape.num_ineq, n) = C.cast<Scalar>();
  const Eigen::VectorXd Cx = C * x0;
  for (int i = 0; i < shape.num_ineq; ++i) {
    const double lo = Cx(i) - 0.1 - uniform(rng);
    const double hi = Cx(i) + 0.1 + uniform(rng);
    const double pick = uniform(rng);
    const double inf_share = shape.infinite_side_share;
    p.c_lower(i) = pick < inf_share ? -Problem<Cap>::kInfinity : static_cast<Scalar>(lo);
    p.c_upper(i) = (pick >= inf_share && pick < 2 * inf_share) ? Problem<Cap>::kInfinity
                                                               : static_cast<Scalar>(hi);
  }
  for (int j = 0; j < n; ++j) {
    if (uniform(rng) < shape.bound_share) {
      p.x_lower(j) = static_cast<Scalar>(x0(j) - 0.05 - uniform(rng));
      p.x_upper(j) = static_cast<Scalar>(x0(j) + 0.05 + uniform(rng));
    }
  }
  if (x_feasible != nullptr) *x_feasible = x0;
}

/// Makes a feasible problem infeasible in one of three ways (kind % 3):
/// 0: the last inequality row is a positive combination of three others'
///    upper sides, demanding more than their sum allows;
/// 1: the last equality is a combination of two others with a shifted right-hand side;
/// 2: one row demands more than the variable bounds allow.
template <class Cap>
void MakeInfeasible(int kind, std::mt19937_64& rng, Problem<Cap>& p) {
  using Scalar = typename Cap::Scalar;
  std::uniform_real_distribution<double> uniform(0.5, 1.5);
  const int n = p.num_vars;
  const int last = p.num_ineq - 1;
  switch (kind % 3) {
    case 0: {
      double implied = 0;
      p.C.row(last).setZero();
      for (int k = 0; k < 3; ++k) {
        const double alpha = uniform(rng);
        if (std::isinf(p.c_upper(k))) p.c_upper(k) = std::isinf(p.c_lower(k)) ? Scalar(0) : p.c_lower(k) + Scalar(2);
        p.C.row(last) += static_cast<Scalar>(alpha) * p.C.row(k);
        implied += alpha * static_cast<double>(p.c_upper(k));
      }
      p.c_lower(last) = static_cast<Scalar>(implied + 0.5);
      p.c_upper(last) = Problem<Cap>::kInfinity;
      break;
    }
    case 1: {
      const int e = p.num_eq - 1;
      const double a = uniform(rng), b = uniform(rng);
      p.A_eq.row(e) = static_cast<Scalar>(a) * p.A_eq.row(0) + static_cast<Scalar>(b) * p.A_eq.row(1);
      p.b_eq(e) = static_cast<Scalar>(a * p.b_eq(0) + b * p.b_eq(1) + 0.5);
      break;
    }
    default: {
      // Row: sum of x >= (sum of upper bounds) + 1 with every variable bounded.
      double sum_upper = 0;
      for (int j = 0; j < n; ++j) {
        if (std::isinf(p.x_upper(j))) p.x_upper(j) = Scalar(1);
        if (std::isinf(p.x_lower(j)) || p.x_lower(j) > p.x_upper(j)) p.x_lower(j) = p.x_upper(j) - Scalar(2);
        sum_upper += static_cast<double>(p.x_upper(j));
      }
      p.C.row(last).setZero();
      p.C.row(last).head(n).setOnes();
      p.c_lower(last) = static_cast<Scalar>(sum_upper + 1.0);
      p.c_upper(last) = Problem<Cap>::kInfinity;
      break;
    }
  }
}

}  // namespace wbc::qp::testing
