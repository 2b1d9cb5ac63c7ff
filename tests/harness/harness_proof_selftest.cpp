// Images that must NOT pass, proving the Cortex-M4 harness can fail. Which
// misbehaviour is chosen at compile time; tests/CMakeLists.txt checks that
// each one is reported as a failure with the expected exit code.
#include "tests/harness/selftest.hpp"

int main() {
  wbc::selftest::Begin("harness_proof");
#if defined(WBC_PROOF_FAILED_CHECK)
  volatile float one = 1.0f;
  WBC_SELFTEST_NEAR(one, 2.0f, 0.5f);
  return wbc::selftest::End();
#elif defined(WBC_PROOF_HANG)
  volatile unsigned spin = 0;
  for (;;) {
    spin = spin + 1u;
  }
#elif defined(WBC_PROOF_FAULT)
  // An undefined instruction: the board's fault handler must end the run.
  __asm__ volatile("udf #0");
  return 0;
#else
#error "choose WBC_PROOF_FAILED_CHECK, WBC_PROOF_HANG or WBC_PROOF_FAULT"
#endif
}
