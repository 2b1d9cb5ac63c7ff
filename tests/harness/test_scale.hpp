#pragma once
// How many random cases a property test runs on each build. The same code
// runs about 5x slower under the sanitizers and 20x slower under
// qemu-aarch64; those builds exist to catch memory errors and target
// differences, which a few cases find, so they run fewer, never none.
#include "tests/harness/sanitizer.hpp"

namespace wbc::testing {

enum class TestBuild { kNative, kSanitized, kEmulated };

constexpr TestBuild kThisBuild =
#if defined(__aarch64__)
    TestBuild::kEmulated;
#elif WBC_ADDRESS_SANITIZER
    TestBuild::kSanitized;
#else
    TestBuild::kNative;
#endif

/// `native` cases natively, `sanitized` under ASan/UBSan, `emulated` under qemu.
constexpr int CasesForThisBuild(int native, int sanitized, int emulated) {
  switch (kThisBuild) {
    case TestBuild::kEmulated: return emulated;
    case TestBuild::kSanitized: return sanitized;
    case TestBuild::kNative: break;
  }
  return native;
}

}  // namespace wbc::testing
