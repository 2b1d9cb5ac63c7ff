// Budgets of the joint tick on the Cortex-M4 image, measured under QEMU with
// -icount shift=0 (one instruction = 1 ns of virtual time, deterministic):
//  - instructions per period (frame intake + Tick + state encode), read from
//    SysTick around each period of the recorded replay run. SysTick counts
//    the 25 MHz core clock of the mps2 board, i.e. one count per 40
//    instructions; the ratio is not assumed but calibrated against a loop of
//    known instruction count, and the per-period figures carry that 40-
//    instruction quantum (the worst case is rounded up by one count).
//  - worst-case stack depth of the replay loop including the tick, by stack
//    painting: the unused stack is filled with a pattern, the run executes,
//    and the lowest overwritten word gives the depth.
#include <cstdint>

#include "firmware/joint/replay.hpp"
#include "tests/harness/selftest.hpp"
#include "wbc/board/board.h"

#include "firmware/joint/test/replay_trace.inc"

extern "C" uint32_t __stack_bottom;

namespace {

// SysTick (Armv7-M ARM B3.3).
volatile uint32_t& kSystCsr = *reinterpret_cast<volatile uint32_t*>(0xE000E010u);
volatile uint32_t& kSystRvr = *reinterpret_cast<volatile uint32_t*>(0xE000E014u);
volatile uint32_t& kSystCvr = *reinterpret_cast<volatile uint32_t*>(0xE000E018u);
constexpr uint32_t kSystickMask = 0x00FFFFFFu;

// Bounds the test holds the firmware to.
constexpr uint32_t kMaxInstructionsPerTick = 2000;
constexpr uint32_t kMaxStackBytes = 1024;
constexpr uint32_t kPaint = 0xA5C3A5C3u;

uint32_t start_count = 0;
uint32_t worst_counts = 0;
uint64_t total_counts = 0;

void BeforeTick() { start_count = kSystCvr; }
void AfterTick() {
  const uint32_t elapsed = (start_count - kSystCvr) & kSystickMask;  // counts down
  total_counts += elapsed;
  if (elapsed > worst_counts) worst_counts = elapsed;
}

void WriteNumber(const char* label, uint32_t value, const char* unit) {
  char digits[12];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u && n < 11);
  char text[16];
  int pos = 0;
  while (n > 0) text[pos++] = digits[--n];
  text[pos] = '\0';
  wbc_board_console_write(label);
  wbc_board_console_write(text);
  wbc_board_console_write(unit);
}

/// SysTick counts for `iterations` of a two-instruction loop.
uint32_t CountsForLoop(uint32_t iterations) {
  const uint32_t before = kSystCvr;
  uint32_t n = iterations;
  __asm__ volatile(
      "1: subs %0, %0, #1\n\t"
      "bne 1b\n\t"
      : "+r"(n)::"cc");
  return (before - kSystCvr) & kSystickMask;
}

uint32_t torque_bits[WBC_REPLAY_TICKS];
wbc::firmware::replay::FrameRecord states[64];
constexpr uint32_t kFrameCount = sizeof kReplayFrames / sizeof kReplayFrames[0];

__attribute__((noinline)) uint32_t RunMeasured() {
  return wbc::firmware::replay::RunReplay(kReplaySensors, WBC_REPLAY_TICKS, kReplayFrames, kFrameCount, torque_bits,
                                          states, 64, BeforeTick, AfterTick);
}

}  // namespace

int main() {
  wbc::selftest::Begin("joint_tick_budget");
  kSystRvr = kSystickMask;
  kSystCvr = 0;
  kSystCsr = 0x5u;  // enable, core clock, no interrupt

  // Calibration: 200000 iterations = 400000 instructions (+ a few around).
  const uint32_t calibration_counts = CountsForLoop(200000);
  WBC_SELFTEST_CHECK(calibration_counts > 0);
  const uint32_t instructions_per_count = (400000u + calibration_counts / 2u) / calibration_counts;
  WriteNumber("[figure] SysTick calibration: ", instructions_per_count, " instructions per SysTick count\n");

  // Paint the stack below the current stack pointer (keep 64 bytes clear).
  uint32_t* sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  uint32_t* const bottom = &__stack_bottom;
  for (uint32_t* p = bottom; p < sp - 16; ++p) *p = kPaint;

  const uint32_t states_sent = RunMeasured();
  WBC_SELFTEST_CHECK(states_sent > 0);

  uint32_t* lowest = bottom;
  while (lowest < sp && *lowest == kPaint) ++lowest;
  const uint32_t stack_bytes = static_cast<uint32_t>(reinterpret_cast<uintptr_t>(sp) - reinterpret_cast<uintptr_t>(lowest));
  WBC_SELFTEST_CHECK(lowest > bottom);  // the paint was not exhausted

  // Breakdown of one period's parts, each run 100 times (so the 40-instruction
  // quantum becomes 0.4 per call).
  {
    wbc::hal::JointCommand command;
    command.mode = wbc::hal::JointMode::kImpedance;
    command.position_rad = 0.1f;
    command.stiffness_Nm_per_rad = 100.0f;
    wbc::hal::CanFrame frame;
    uint32_t before = kSystCvr;
    for (int i = 0; i < 100; ++i) (void)wbc::protocol::EncodeJointCommand(command, static_cast<uint8_t>(i), 0x101, frame);
    const uint32_t encode = (before - kSystCvr) & kSystickMask;
    wbc::hal::JointCommand decoded;
    uint8_t counter = 0;
    before = kSystCvr;
    for (int i = 0; i < 100; ++i) (void)wbc::protocol::DecodeJointCommand(frame, 0x101, decoded, counter);
    const uint32_t decode = (before - kSystCvr) & kSystickMask;
    WriteNumber("[figure] encode one native frame: ", encode * instructions_per_count / 100u, " instructions\n");
    WriteNumber("[figure] decode + check one native frame: ", decode * instructions_per_count / 100u, " instructions\n");
  }
  const uint32_t worst_instructions = (worst_counts + 1u) * instructions_per_count;
  const uint32_t mean_instructions =
      static_cast<uint32_t>(total_counts * instructions_per_count / WBC_REPLAY_TICKS);
  WriteNumber("[figure] joint period (frames + tick + state), worst: <= ", worst_instructions, " instructions\n");
  WriteNumber("[figure] joint period, mean over the replay: ", mean_instructions, " instructions\n");
  WriteNumber("[figure] joint loop stack depth (painted): ", stack_bytes, " bytes\n");
  WBC_SELFTEST_CHECK(worst_instructions <= kMaxInstructionsPerTick);
  WBC_SELFTEST_CHECK(stack_bytes <= kMaxStackBytes);
  return wbc::selftest::End();
}
