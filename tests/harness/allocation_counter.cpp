#include "tests/harness/allocation_counter.hpp"

#include <cstdlib>
#include <new>

#include "tests/harness/sanitizer.hpp"

// ASan owns malloc; only operator new is counted there.
#define WBC_HOOK_MALLOC (!WBC_ADDRESS_SANITIZER)

namespace {
// Thread-local so a test's count is not disturbed by GoogleTest's or another
// thread's bookkeeping.
thread_local std::size_t allocations = 0;
}  // namespace

#if WBC_HOOK_MALLOC
// glibc's own entry points; defining malloc & co. here interposes them for
// the whole process, including operator new's default implementation.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  ++allocations;
  return __libc_realloc(pointer, size);
}
void free(void* pointer) {
  __libc_free(pointer);
}
}
#else
// Under ASan count at the C++ level only; ASan must keep its own malloc.
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* pointer) noexcept {
  std::free(pointer);
}
void operator delete[](void* pointer) noexcept {
  std::free(pointer);
}
void operator delete(void* pointer, std::size_t) noexcept {
  std::free(pointer);
}
void operator delete[](void* pointer, std::size_t) noexcept {
  std::free(pointer);
}
#endif

namespace wbc::testing {

AllocationCounter::AllocationCounter() : start_(allocations) {}
AllocationCounter::~AllocationCounter() = default;
std::size_t AllocationCounter::Count() const {
  return allocations - start_;
}
bool AllocationCounter::CountsMalloc() {
  return WBC_HOOK_MALLOC != 0;
}

}  // namespace wbc::testing
