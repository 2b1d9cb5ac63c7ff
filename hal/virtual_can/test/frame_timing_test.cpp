// Frame durations against values computed by hand from the frame layouts
// (frame_timing.hpp gives the formulas; the arithmetic is repeated here).
#include <gtest/gtest.h>

#include "hal/virtual_can/frame_timing.hpp"

namespace wbc::hal {
namespace {

CanFrame Frame(bool fd, bool brs, bool ext, uint8_t length) {
  CanFrame f;
  f.fd = fd;
  f.bit_rate_switch = brs;
  f.extended_id = ext;
  f.length = length;
  return f;
}

TEST(FrameTiming, ClassicMatchesDavisFormula) {
  // 8 bytes, 11-bit id: 34 + 64 + 13 + floor(97 / 4) = 135 bits = 135 us at 1 Mbit/s.
  EXPECT_EQ(WorstCaseFrameBits(Frame(false, false, false, 8)).nominal_bits, 135u);
  EXPECT_EQ(WorstCaseFrameDurationNs(Frame(false, false, false, 8), CanBitTiming{}), 135000u);
  // 0 bytes: 34 + 13 + floor(33 / 4) = 55 bits. 6 bytes (MIT reply): 34+48+13+20 = 115.
  EXPECT_EQ(WorstCaseFrameBits(Frame(false, false, false, 0)).nominal_bits, 55u);
  EXPECT_EQ(WorstCaseFrameBits(Frame(false, false, false, 6)).nominal_bits, 115u);
  // 8 bytes, 29-bit id: 54 + 64 + 13 + floor(117 / 4) = 160 bits.
  EXPECT_EQ(WorstCaseFrameBits(Frame(false, false, true, 8)).nominal_bits, 160u);
  // At 500 kbit/s every bit takes 2 us.
  EXPECT_EQ(WorstCaseFrameDurationNs(Frame(false, false, false, 8), CanBitTiming{500000, 500000}), 270000u);
}

TEST(FrameTiming, FdWithBitRateSwitch) {
  // 12 bytes, 11-bit id, BRS, 1 / 5 Mbit/s:
  //   nominal: 17 arbitration + floor(16/4) = 4 stuff + 13 tail = 34 bits → 34 us
  //   data: 5 + 96 + (floor(117/4) - 4 = 25) + 4 + 17 + ceil(21/4) = 6 → 153 bits → 30.6 us
  const FrameBits bits = WorstCaseFrameBits(Frame(true, true, false, 12));
  EXPECT_EQ(bits.nominal_bits, 34u);
  EXPECT_EQ(bits.data_bits, 153u);
  EXPECT_EQ(WorstCaseFrameDurationNs(Frame(true, true, false, 12), CanBitTiming{1000000, 5000000}), 64600u);
  // 64 bytes: data 5 + 512 + (floor(533/4) - 4 = 129) + 4 + 21 + ceil(25/4) = 7 → 678 bits.
  const FrameBits big = WorstCaseFrameBits(Frame(true, true, false, 64));
  EXPECT_EQ(big.nominal_bits, 34u);
  EXPECT_EQ(big.data_bits, 678u);
  EXPECT_EQ(WorstCaseFrameDurationNs(Frame(true, true, false, 64), CanBitTiming{1000000, 2000000}), 34000u + 339000u);
}

TEST(FrameTiming, FdWithoutBitRateSwitchIsAllNominal) {
  const FrameBits bits = WorstCaseFrameBits(Frame(true, false, false, 12));
  EXPECT_EQ(bits.data_bits, 0u);
  EXPECT_EQ(bits.nominal_bits, 34u + 153u);
  // Extended id: arbitration 36 + floor(35/4) = 8 stuff + 13 = 57 nominal bits.
  EXPECT_EQ(WorstCaseFrameBits(Frame(true, true, true, 12)).nominal_bits, 57u);
}

}  // namespace
}  // namespace wbc::hal
