#pragma once
// Counts heap allocations made by this thread, to prove a code path (a
// controller tick, a QP solve) never touches the heap instead of assuming it.
//
//   wbc::testing::AllocationCounter counter;   // starts counting
//   Tick();
//   EXPECT_EQ(counter.Count(), 0);
//
// Linking wbc::allocation_counter replaces global operator new/delete and,
// outside sanitizer builds (which own malloc themselves), malloc, calloc,
// realloc and free, so allocations from C code and from Eigen's dynamic
// matrices are seen too.
#include <cstddef>

namespace wbc::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Allocations (new, new[], malloc, calloc, realloc) since construction.
  std::size_t Count() const;

  /// True when malloc itself is hooked (false under ASan, where only
  /// operator new is counted).
  static bool CountsMalloc();

 private:
  std::size_t start_;
};

}  // namespace wbc::testing
