// The dual active-set solver on random problems of whole-body-control shape:
// every "optimal" answer passes an independent KKT check, every problem made
// infeasible is reported infeasible, and the status and result are honest on
// the edge cases (semidefinite H, bad input, iteration cap).
#include "control/qp/solver_instances.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "control/qp/kkt_residuals.hpp"
#include "control/qp/test/random_qp.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::qp {
namespace {

using Cap = DynamicCapacity<double>;

constexpr int kRandomProblems = wbc::testing::CasesForThisBuild(2000, 300, 60);

constexpr int kMaxVars = 110, kMaxEq = 70, kMaxIneq = 150;

struct Fixture {
  Problem<Cap> problem{kMaxVars, kMaxEq, kMaxIneq};
  Workspace<Cap> workspace{kMaxVars, kMaxEq, kMaxIneq};
  Solution<Cap> solution{kMaxVars, kMaxEq, kMaxIneq};
  Cap::VectorN scratch1 = Cap::VectorN::Zero(kMaxVars), scratch2 = Cap::VectorN::Zero(kMaxVars);
  Options<double> options;

  KktResiduals<double> Kkt() {
    return ComputeKktResiduals(problem, solution, scratch1, scratch2, options.infinity);
  }
};

void ExpectKktBelow(Fixture& f, double tolerance, int seed) {
  const KktResiduals<double> kkt = f.Kkt();
  EXPECT_LT(kkt.stationarity, tolerance) << "seed " << seed;
  EXPECT_LT(kkt.primal, tolerance) << "seed " << seed;
  EXPECT_LT(kkt.dual, tolerance) << "seed " << seed;
  EXPECT_LT(kkt.complementarity, tolerance) << "seed " << seed;
}

TEST(DualActiveSet, RandomFeasibleWbcProblemsMeetKkt) {
  auto f = std::make_unique<Fixture>();
  f->options.warm_start = false;
  int total_active = 0;
  for (int seed = 0; seed < kRandomProblems; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const testing::RandomShape shape = testing::DrawWbcShape(rng);
    testing::FillFeasible(shape, rng, f->problem, nullptr, /*least_squares=*/seed % 2 == 1);
    ASSERT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kOptimal)
        << "seed " << seed << " status " << ToString(f->solution.status);
    ExpectKktBelow(*f, 1e-8, seed);
    total_active += f->solution.num_active - shape.num_eq;
  }
  // The problems must exercise the active set, not just the equalities.
  EXPECT_GT(total_active, 10 * kRandomProblems);
}

TEST(DualActiveSet, KktCheckRejectsAPerturbedAnswer) {
  // The KKT tolerance above means something only if a wrong answer fails it.
  auto f = std::make_unique<Fixture>();
  std::mt19937_64 rng(5);
  testing::FillFeasible(testing::RandomShape{}, rng, f->problem);
  ASSERT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kOptimal);
  ASSERT_LT(f->Kkt().Max(), 1e-8);
  f->solution.x(0) += 1e-4;
  EXPECT_GT(f->Kkt().Max(), 1e-8);
  f->solution.x(0) -= 1e-4;
  int bound = 0;
  while (bound < f->problem.num_vars && f->solution.z_bounds(bound) == 0.0) ++bound;
  ASSERT_LT(bound, f->problem.num_vars) << "no active bound to flip";
  f->solution.z_bounds(bound) = -f->solution.z_bounds(bound);
  EXPECT_GT(f->Kkt().Max(), 1e-8);
}

TEST(DualActiveSet, RandomInfeasibleProblemsAreReportedInfeasible) {
  auto f = std::make_unique<Fixture>();
  for (int seed = 0; seed < kRandomProblems / 4; ++seed) {
    std::mt19937_64 rng(1000003u + static_cast<std::uint64_t>(seed));
    const testing::RandomShape shape = testing::DrawWbcShape(rng);
    testing::FillFeasible(shape, rng, f->problem);
    testing::MakeInfeasible(seed, rng, f->problem);
    EXPECT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kInfeasible)
        << "seed " << seed << " kind " << seed % 3;
    EXPECT_TRUE(f->solution.x.allFinite());
    EXPECT_LE(f->solution.iterations, 3 * (shape.num_vars * 3 + shape.num_eq + 2 * shape.num_ineq) + 50);
  }
}

TEST(DualActiveSet, SemidefiniteHessianIsReportedOrRegularised) {
  auto f = std::make_unique<Fixture>();
  // min (x0 - 1)^2 + x1 s.t. x1 >= -2 + x0: H singular in x1, unique optimum.
  f->problem.Reset(2, 0, 1);
  f->problem.H(0, 0) = 2;
  f->problem.g << -2, 1;
  f->problem.C.row(0) << -1, 1;
  f->problem.c_lower(0) = -2;
  f->options.semidefinite = SemidefiniteHandling::kReport;
  EXPECT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kNotStrictlyConvex);
  EXPECT_TRUE(f->solution.x.allFinite());
  f->options.semidefinite = SemidefiniteHandling::kProximal;
  ASSERT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kOptimal);
  // Stationarity: 2(x0 - 1) = -z, 1 = z  => x0 = 0.5, x1 = -1.5.
  EXPECT_NEAR(f->solution.x(0), 0.5, 1e-8);
  EXPECT_NEAR(f->solution.x(1), -1.5, 1e-8);
  EXPECT_GT(f->solution.proximal_iterations, 0);
  ExpectKktBelow(*f, 1e-8, 0);
}

TEST(DualActiveSet, UnboundedSemidefiniteProblemIsNotOptimal) {
  auto f = std::make_unique<Fixture>();
  // min x1 with H = diag(1, 0), no constraint on x1: unbounded below.
  f->problem.Reset(2, 0, 0);
  f->problem.H(0, 0) = 1;
  f->problem.g << 0, 1;
  EXPECT_NE(f->workspace.Solve(f->problem, f->options, f->solution), Status::kOptimal);
  EXPECT_TRUE(f->solution.x.allFinite());
}

TEST(DualActiveSet, BadInputIsRejectedWithoutNaN) {
  auto f = std::make_unique<Fixture>();
  std::mt19937_64 rng(7);
  testing::FillFeasible(testing::RandomShape{}, rng, f->problem);
  f->problem.g(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kInvalidInput);
  EXPECT_TRUE(f->solution.x.allFinite());
  f->problem.g(3) = 0;
  f->problem.num_vars = kMaxVars + 1;
  EXPECT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kInvalidInput);
  f->problem.num_vars = 80;
  f->problem.x_lower(2) = 1;
  f->problem.x_upper(2) = 0;
  EXPECT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kInfeasible);
}

TEST(DualActiveSet, IterationCapIsHonoured) {
  auto f = std::make_unique<Fixture>();
  std::mt19937_64 rng(11);
  testing::FillFeasible(testing::RandomShape{}, rng, f->problem);
  f->options.warm_start = false;
  ASSERT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kOptimal);
  ASSERT_GT(f->solution.iterations, 3);
  f->options.max_iterations = 3;
  EXPECT_EQ(f->workspace.Solve(f->problem, f->options, f->solution), Status::kIterationLimit);
  EXPECT_EQ(f->solution.iterations, 3);
  EXPECT_TRUE(f->solution.x.allFinite());
  EXPECT_EQ(f->solution.z_ineq.cwiseAbs().maxCoeff(), 0.0);
}

TEST(DualActiveSet, DegenerateRowsAreSolved) {
  auto f = std::make_unique<Fixture>();
  std::mt19937_64 rng(13);
  testing::RandomShape shape;
  testing::FillFeasible(shape, rng, f->problem);
  Problem<Cap>& p = f->problem;
  // Redundant equality (a combination of two others, consistent), duplicated
  // inequality rows, and a row that is a scaled copy of another.
  p.A_eq.row(shape.num_eq - 1) = 2.0 * p.A_eq.row(0) - p.A_eq.row(1);
  p.b_eq(shape.num_eq - 1) = 2.0 * p.b_eq(0) - p.b_eq(1);
  for (int i = 0; i < 10; ++i) {
    p.C.row(shape.num_ineq - 1 - i) = p.C.row(i) * (i % 2 == 0 ? 1.0 : 3.0);
    p.c_lower(shape.num_ineq - 1 - i) = p.c_lower(i) * (i % 2 == 0 ? 1.0 : 3.0);
    p.c_upper(shape.num_ineq - 1 - i) = p.c_upper(i) * (i % 2 == 0 ? 1.0 : 3.0);
  }
  const Status status = f->workspace.Solve(p, f->options, f->solution);
  ASSERT_EQ(status, Status::kOptimal) << ToString(status);
  ExpectKktBelow(*f, 1e-8, 13);
}

TEST(DualActiveSet, ARoundOffViolationTheEqualitiesImplyIsNotAFailure) {
  // x1 = 1e5, x2 = 1 - 1e5 fix x1 + x2 = 1; the row x1 + x2 <= 1 - delta is a
  // combination of them. delta = 1e-7 is round-off at this scale (what a
  // strict cascade's kept equalities do to a row its upper level met only to
  // round-off): the answer is the equalities' point, not a failure. delta = 1
  // is a real contradiction: infeasible, with the certificate.
  for (const double delta : {1e-7, 1.0}) {
    auto f = std::make_unique<Fixture>();
    Problem<Cap>& p = f->problem;
    p.Reset(2, 2, 1);
    p.H.topLeftCorner(2, 2).setIdentity();
    p.A_eq.topLeftCorner(2, 2).setIdentity();
    p.b_eq.head(2) << 1e5, 1.0 - 1e5;
    p.C.row(0).head(2) << 1.0, 1.0;
    p.c_upper(0) = 1.0 - delta;
    const Status status = f->workspace.Solve(p, f->options, f->solution);
    if (delta < 1e-3) {
      ASSERT_EQ(status, Status::kOptimal) << ToString(status);
      EXPECT_EQ(f->solution.x(0), 1e5);
      EXPECT_EQ(f->solution.x(1), 1.0 - 1e5);
      ExpectKktBelow(*f, 1e-10, 0);
    } else {
      EXPECT_EQ(status, Status::kInfeasible) << ToString(status);
    }
  }
}

}  // namespace
}  // namespace wbc::qp
