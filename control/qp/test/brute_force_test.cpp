// The solver against brute force on small problems: every subset of the
// inequality sides is tried as the active set, its equality-constrained
// minimiser is kept if it is feasible, and the best such point is the
// optimum (a strictly convex QP's minimiser solves the equality problem of
// its active set). No subset feasible means the problem is infeasible.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "control/qp/solver_instances.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::qp {
namespace {

using Cap = DynamicCapacity<double>;

constexpr int kProblems = wbc::testing::CasesForThisBuild(600, 150, 60);

struct Side {
  Eigen::VectorXd normal;
  double rhs;
};

struct BruteForceResult {
  bool feasible = false;
  double objective = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x;
};

BruteForceResult Enumerate(const Problem<Cap>& p) {
  const int n = p.num_vars;
  std::vector<Side> sides;
  for (int i = 0; i < p.num_ineq; ++i) {
    if (std::isfinite(p.c_lower(i))) sides.push_back({p.C.row(i).head(n).transpose(), p.c_lower(i)});
    if (std::isfinite(p.c_upper(i))) sides.push_back({-p.C.row(i).head(n).transpose(), -p.c_upper(i)});
  }
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j);
    if (std::isfinite(p.x_lower(j))) sides.push_back({e, p.x_lower(j)});
    if (std::isfinite(p.x_upper(j))) sides.push_back({-e, -p.x_upper(j)});
  }
  const Eigen::MatrixXd H = p.H.topLeftCorner(n, n).selfadjointView<Eigen::Lower>();
  BruteForceResult best;
  const int num_sides = static_cast<int>(sides.size());
  for (std::uint32_t mask = 0; mask < (1u << num_sides); ++mask) {
    int m = p.num_eq;
    for (int s = 0; s < num_sides; ++s) m += (mask >> s) & 1u;
    if (m > n) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
    K.topLeftCorner(n, n) = H;
    rhs.head(n) = -p.g.head(n);
    int row = n;
    for (int e = 0; e < p.num_eq; ++e, ++row) {
      K.block(row, 0, 1, n) = p.A_eq.row(e).head(n);
      rhs(row) = p.b_eq(e);
    }
    for (int s = 0; s < num_sides; ++s) {
      if (((mask >> s) & 1u) == 0) continue;
      K.block(row, 0, 1, n) = sides[s].normal.transpose();
      rhs(row) = sides[s].rhs;
      ++row;
    }
    K.topRightCorner(n, m) = K.bottomLeftCorner(m, n).transpose();
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (lu.rank() < n + m) continue;  // dependent active normals: another subset covers the point
    const Eigen::VectorXd x = lu.solve(rhs).head(n);
    bool feasible = p.num_eq == 0 ||
                    (p.A_eq.topLeftCorner(p.num_eq, n) * x - p.b_eq.head(p.num_eq)).cwiseAbs().maxCoeff() < 1e-9;
    for (const Side& s : sides) feasible = feasible && s.normal.dot(x) >= s.rhs - 1e-9;
    if (!feasible) continue;
    const double objective = 0.5 * x.dot(H * x) + p.g.head(n).dot(x);
    best.feasible = true;
    if (objective < best.objective) {
      best.objective = objective;
      best.x = x;
    }
  }
  return best;
}

TEST(DualActiveSetBruteForce, AgreesWithEnumerationOfActiveSets) {
  auto problem = std::make_unique<Problem<Cap>>(6, 2, 4);
  auto workspace = std::make_unique<Workspace<Cap>>(6, 2, 4);
  auto solution = std::make_unique<Solution<Cap>>(6, 2, 4);
  Options<double> options;
  options.warm_start = false;
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int infeasible = 0;
  for (int seed = 0; seed < kProblems; ++seed) {
    std::mt19937_64 rng(77u + static_cast<std::uint64_t>(seed));
    const int n = 2 + seed % 4;
    const int me = seed % 3 == 0 ? 1 : 0;
    const int mi = 1 + seed % 4;
    Problem<Cap>& p = *problem;
    p.Reset(n, me, mi);
    Eigen::MatrixXd M(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) M(i, j) = normal(rng);
    p.H.topLeftCorner(n, n) = M.transpose() * M + 0.05 * Eigen::MatrixXd::Identity(n, n);
    for (int j = 0; j < n; ++j) p.g(j) = 3.0 * normal(rng);
    for (int e = 0; e < me; ++e) {
      for (int j = 0; j < n; ++j) p.A_eq(e, j) = normal(rng);
      p.b_eq(e) = normal(rng);
    }
    // Random rows and bounds, not built around a feasible point: some
    // problems come out infeasible, and the verdicts must agree too.
    for (int i = 0; i < mi; ++i) {
      for (int j = 0; j < n; ++j) p.C(i, j) = normal(rng);
      const double a = normal(rng), b = normal(rng);
      if (uniform(rng) < 0.7) p.c_lower(i) = std::min(a, b);
      if (uniform(rng) < 0.7) p.c_upper(i) = std::max(a, b) + (seed % 5 == 0 ? -2.0 : 0.0);
    }
    for (int j = 0; j < n; ++j) {
      if (uniform(rng) < 0.4) p.x_lower(j) = -0.5 - uniform(rng);
      if (uniform(rng) < 0.4) p.x_upper(j) = 0.5 + uniform(rng);
    }
    const BruteForceResult expected = Enumerate(p);
    const Status status = workspace->Solve(p, options, *solution);
    if (!expected.feasible) {
      ++infeasible;
      EXPECT_EQ(status, Status::kInfeasible) << "seed " << seed;
      continue;
    }
    ASSERT_EQ(status, Status::kOptimal) << "seed " << seed << " " << ToString(status);
    EXPECT_NEAR(solution->objective, expected.objective, 1e-8 * std::max(1.0, std::abs(expected.objective)))
        << "seed " << seed;
    EXPECT_LT((solution->x.head(n) - expected.x).cwiseAbs().maxCoeff(), 1e-7) << "seed " << seed;
  }
  // Both verdicts must occur for the comparison to mean anything.
  EXPECT_GT(infeasible, kProblems / 50);
  EXPECT_LT(infeasible, kProblems / 2);
}

}  // namespace
}  // namespace wbc::qp
