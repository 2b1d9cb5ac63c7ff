// The counter must see what it claims to see, or "zero allocations" proves
// nothing.
#include "tests/harness/allocation_counter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <vector>

namespace {

using wbc::testing::AllocationCounter;

TEST(AllocationCounter, SeesOperatorNew) {
  AllocationCounter counter;
  auto p = std::make_unique<int>(3);
  std::vector<double> v(100);
  EXPECT_GE(counter.Count(), 2u);
  EXPECT_EQ(*p + static_cast<int>(v.size()), 103);
}

TEST(AllocationCounter, SeesEigenDynamicMatrices) {
  if (!AllocationCounter::CountsMalloc()) {
    GTEST_SKIP() << "Eigen allocates with malloc, which the sanitizer runtime owns in this build";
  }
  AllocationCounter counter;
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(20, 20);
  EXPECT_GE(counter.Count(), 1u);
  EXPECT_EQ(m.trace(), 20.0);
}

TEST(AllocationCounter, SeesMallocWhereHooked) {
  if (!AllocationCounter::CountsMalloc()) {
    GTEST_SKIP() << "malloc belongs to the sanitizer runtime in this build; only operator new is counted";
  }
  AllocationCounter counter;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_EQ(counter.Count(), 1u);
}

TEST(AllocationCounter, FixedSizeEigenDoesNotAllocate) {
  AllocationCounter counter;
  Eigen::Matrix<double, 12, 12> a = Eigen::Matrix<double, 12, 12>::Random();
  const Eigen::Matrix<double, 12, 12> b = a * a.transpose();
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_GT(b.trace(), 0.0);
}

}  // namespace
