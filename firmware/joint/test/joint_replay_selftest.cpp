// The recorded virtual-bus run (replay_trace.inc, produced by the host build)
// replayed into the joint firmware on the Cortex-M4: every motor torque and
// every state frame must equal the host build's, bit for bit. Both builds are
// IEEE-754 single precision with round-to-nearest and no fused multiply-add
// (ISO C++ mode: -ffp-contract=off), and the tick uses no libm, so the
// comparison is exact, not within a tolerance.
#include "firmware/joint/replay.hpp"
#include "tests/harness/selftest.hpp"

#include "firmware/joint/test/replay_trace.inc"

namespace {

constexpr uint32_t kFrameCount = sizeof kReplayFrames / sizeof kReplayFrames[0];
constexpr uint32_t kStateCount = sizeof kReplayStates / sizeof kReplayStates[0];
uint32_t torque_bits[WBC_REPLAY_TICKS];
wbc::firmware::replay::FrameRecord states[64];

}  // namespace

int main() {
  wbc::selftest::Begin("joint_replay");
  const uint32_t n = wbc::firmware::replay::RunReplay(kReplaySensors, WBC_REPLAY_TICKS, kReplayFrames, kFrameCount,
                                                      torque_bits, states, 64, nullptr, nullptr);
  WBC_SELFTEST_CHECK(n == kStateCount);
  uint32_t torque_mismatches = 0;
  for (uint32_t i = 0; i < WBC_REPLAY_TICKS; ++i) torque_mismatches += torque_bits[i] != kReplayTorqueBits[i] ? 1u : 0u;
  WBC_SELFTEST_CHECK(torque_mismatches == 0);
  uint32_t state_mismatches = 0;
  for (uint32_t i = 0; i < n && i < kStateCount; ++i) {
    const auto& a = states[i];
    const auto& b = kReplayStates[i];
    bool same = a.tick == b.tick && a.id == b.id && a.flags == b.flags && a.length == b.length;
    for (int k = 0; k < 12; ++k) same = same && a.data[k] == b.data[k];
    state_mismatches += same ? 0u : 1u;
  }
  WBC_SELFTEST_CHECK(state_mismatches == 0);
  return wbc::selftest::End();
}
