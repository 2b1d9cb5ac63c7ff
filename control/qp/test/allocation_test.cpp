// Solve touches no heap: a counting allocator (tests/harness) around Solve
// of the fixed-capacity variant at the largest WBC size, cold and warm,
// Hessian and least-squares forms, and the proximal path of a singular H.
// (Under ASan only operator new is counted; elsewhere malloc too.)
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "control/qp/solver_instances.hpp"
#include "control/qp/test/random_qp.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::qp {
namespace {

using FixedCap = Capacity<double, 110, 70, 150>;

struct Fixed {
  Problem<FixedCap> problem;
  Workspace<FixedCap> workspace;
  Solution<FixedCap> solution;
};

TEST(QpAllocation, FixedCapacitySolveAllocatesNothing) {
  auto f = std::make_unique<Fixed>();  // the objects themselves are built before counting
  Options<double> options;
  int solves = 0;
  for (int seed = 0; seed < 12; ++seed) {
    std::mt19937_64 rng(2024u + static_cast<std::uint64_t>(seed));
    testing::RandomShape shape = testing::DrawWbcShape(rng);
    if (seed == 0) {
      shape.num_vars = 110;
      shape.num_eq = 70;
      shape.num_ineq = 150;
    }
    testing::FillFeasible(shape, rng, f->problem, nullptr, seed % 2 == 1);
    if (seed == 11) {
      // Singular H: the proximal path.
      f->problem.cost_form = CostForm::kHessian;
      f->problem.H.row(0).setZero();
      f->problem.H.col(0).setZero();
    }
    for (const bool warm : {false, true}) {
      options.warm_start = warm;
      wbc::testing::AllocationCounter counter;
      const Status status = f->workspace.Solve(f->problem, options, f->solution);
      EXPECT_EQ(counter.Count(), 0u) << "seed " << seed << " warm " << warm;
      EXPECT_EQ(status, Status::kOptimal) << "seed " << seed << " " << ToString(status);
      ++solves;
    }
  }
  EXPECT_EQ(solves, 24);
  EXPECT_GT(f->solution.proximal_iterations, 0);  // the last solve took the proximal path
}

TEST(QpAllocation, TheCounterSeesAnAllocation) {
  // The proof above means something only if the counter counts.
  wbc::testing::AllocationCounter counter;
  auto v = std::make_unique<Eigen::VectorXd>(Eigen::VectorXd::Zero(100));
  EXPECT_GT(counter.Count(), 0u);
}

}  // namespace
}  // namespace wbc::qp
