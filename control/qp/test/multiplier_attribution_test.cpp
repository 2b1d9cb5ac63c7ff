// The split of a solution's multipliers among its cost terms: a problem whose
// split is known by hand, and random weighted-least-squares problems solved
// by the solver, whose multipliers the terms' shares must add up to.
#include "control/qp/multiplier_attribution.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control/qp/least_squares_cost.hpp"
#include "control/qp/solver_instances.hpp"

namespace {

using Cap = wbc::qp::DynamicCapacity<double>;
using wbc::qp::ActiveConstraint;

struct Term {
  double weight;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
};

struct Solved {
  wbc::qp::Problem<Cap> problem{8, 4, 8};
  wbc::qp::Solution<Cap> solution{8, 4, 8};
  wbc::qp::Status status = wbc::qp::Status::kInvalidInput;
};

/// Folds the terms into the problem's cost (constraints already set) and solves.
void FoldAndSolve(const std::vector<Term>& terms, Solved& s) {
  Cap::VectorN scratch = Cap::VectorN::Zero(8);
  wbc::qp::BeginLeastSquaresCost(s.problem);
  for (const Term& t : terms) wbc::qp::AddLeastSquaresTask(s.problem, t.A, t.b, t.weight, scratch);
  wbc::qp::Workspace<Cap> workspace{8, 4, 8};
  s.status = workspace.Solve(s.problem, wbc::qp::Options<double>{}, s.solution);
}

Eigen::MatrixXd Gradients(const std::vector<Term>& terms, const Eigen::VectorXd& x) {
  Eigen::MatrixXd g(x.size(), static_cast<Eigen::Index>(terms.size()));
  for (std::size_t i = 0; i < terms.size(); ++i) {
    g.col(static_cast<Eigen::Index>(i)) = wbc::qp::LeastSquaresGradient(terms[i].weight, terms[i].A, terms[i].b, x);
  }
  return g;
}

// |x - (2, 0)|^2 + |x - (0, 1)|^2 with x0 <= 0.5: x = (0.5, 0.5). The first
// term's gradient (-3, 1) pushes x0 up into the bound, the second's (1, -1)
// pulls it away: shares -3 and +1 of the bound's multiplier -2.
TEST(MultiplierAttribution, SplitsABoundsMultiplierBetweenThePushAndThePull) {
  Solved s;
  s.problem.Reset(2, 0, 0);
  s.problem.x_upper(0) = 0.5;
  const std::vector<Term> terms = {{1.0, Eigen::Matrix2d::Identity(), Eigen::Vector2d(2.0, 0.0)},
                                   {1.0, Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.0, 1.0)}};
  FoldAndSolve(terms, s);
  ASSERT_EQ(s.status, wbc::qp::Status::kOptimal);
  const Eigen::VectorXd x = s.solution.x.head(2);
  EXPECT_NEAR(x(0), 0.5, 1e-12);
  EXPECT_NEAR(x(1), 0.5, 1e-12);

  const std::vector<ActiveConstraint> active = wbc::qp::ActiveConstraintsOf(s.problem, s.solution);
  ASSERT_EQ(active.size(), 1u);
  EXPECT_EQ(active[0].kind, ActiveConstraint::kBound);
  EXPECT_EQ(active[0].index, 0);
  EXPECT_EQ(active[0].side, -1);
  EXPECT_NEAR(active[0].multiplier, -2.0, 1e-12);

  const auto a = wbc::qp::AttributeMultipliers(wbc::qp::ActiveNormals(s.problem, active), Gradients(terms, x));
  EXPECT_NEAR(a.share(0, 0), -3.0, 1e-12);
  EXPECT_NEAR(a.share(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(a.multiplier(0), active[0].multiplier, 1e-12);
  EXPECT_LT(a.stationarity, 1e-12);
}

// Random terms under random equalities, rows of C and bounds: the shares of
// every active constraint add up to the solver's own multiplier, and nothing
// of the gradient is left unheld.
TEST(MultiplierAttribution, TheSharesAddUpToTheSolversMultipliers) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int constraints_seen = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 6, me = 2, mi = 5;
    Solved s;
    s.problem.Reset(n, me, mi);
    Eigen::VectorXd x0(n);
    for (int j = 0; j < n; ++j) x0(j) = u(rng);
    for (int e = 0; e < me; ++e) {
      for (int j = 0; j < n; ++j) s.problem.A_eq(e, j) = u(rng);
      s.problem.b_eq(e) = s.problem.A_eq.row(e).head(n).dot(x0);
    }
    for (int i = 0; i < mi; ++i) {
      for (int j = 0; j < n; ++j) s.problem.C(i, j) = u(rng);
      const double a = s.problem.C.row(i).head(n).dot(x0);
      s.problem.c_lower(i) = a - 0.1 - 0.3 * (u(rng) + 1.0);
      s.problem.c_upper(i) = a + 0.1 + 0.3 * (u(rng) + 1.0);
    }
    for (int j = 0; j < n; ++j) {
      s.problem.x_lower(j) = x0(j) - 0.2 - 0.3 * (u(rng) + 1.0);
      s.problem.x_upper(j) = x0(j) + 0.2 + 0.3 * (u(rng) + 1.0);
    }
    std::vector<Term> terms;
    for (int t = 0; t < 4; ++t) {
      const int rows = 1 + t;
      Term term{0.1 + 10.0 * (u(rng) + 1.0), Eigen::MatrixXd(rows, n), Eigen::VectorXd(rows)};
      for (int r = 0; r < rows; ++r) {
        for (int j = 0; j < n; ++j) term.A(r, j) = u(rng);
        term.b(r) = 5.0 * u(rng);
      }
      terms.push_back(term);
    }
    terms.push_back({1e-3, Eigen::MatrixXd::Identity(n, n), Eigen::VectorXd::Zero(n)});  // makes H definite
    FoldAndSolve(terms, s);
    ASSERT_EQ(s.status, wbc::qp::Status::kOptimal) << "trial " << trial;
    const Eigen::VectorXd x = s.solution.x.head(n);
    const auto active = wbc::qp::ActiveConstraintsOf(s.problem, s.solution);
    const auto a = wbc::qp::AttributeMultipliers(wbc::qp::ActiveNormals(s.problem, active), Gradients(terms, x));
    ASSERT_EQ(a.multiplier.size(), static_cast<Eigen::Index>(active.size()));
    const double scale = std::max(1.0, Gradients(terms, x).cwiseAbs().maxCoeff());
    EXPECT_LT(a.stationarity, 1e-8 * scale) << "trial " << trial;
    for (std::size_t k = 0; k < active.size(); ++k) {
      EXPECT_NEAR(a.multiplier(static_cast<Eigen::Index>(k)), active[k].multiplier,
                  1e-7 * std::max(1.0, std::abs(active[k].multiplier)))
          << "trial " << trial << ", constraint " << k;
    }
    constraints_seen += static_cast<int>(active.size()) - me;
  }
  EXPECT_GT(constraints_seen, 200);  // the inequalities and bounds were exercised, not only the equalities
}

}  // namespace
