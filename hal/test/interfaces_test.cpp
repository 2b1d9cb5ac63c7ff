// The plain-data parts of the HAL: DLC mapping, frame well-formedness, and
// the checksum framing of the parameter store.
#include <gtest/gtest.h>

#include "hal/can_frame.hpp"
#include "hal/parameters.hpp"

namespace wbc::hal {
namespace {

TEST(CanFrame, DlcMapsFdLengthsBothWays) {
  const uint8_t lengths[] = {0, 1, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  const uint8_t dlcs[] = {0, 1, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  for (size_t i = 0; i < sizeof lengths; ++i) {
    EXPECT_EQ(DlcFromLength(lengths[i]), dlcs[i]);
    EXPECT_EQ(LengthFromDlc(dlcs[i], true), lengths[i]);
    EXPECT_TRUE(IsValidLength(lengths[i], true));
  }
  EXPECT_EQ(DlcFromLength(9), 9);   // 9 bytes need the 12-byte DLC
  EXPECT_FALSE(IsValidLength(9, true));
  EXPECT_FALSE(IsValidLength(9, false));
  EXPECT_EQ(LengthFromDlc(15, false), 8);  // classic DLC 9..15 still means 8 bytes
}

TEST(CanFrame, WellFormedRejectsBadCombinations) {
  CanFrame frame;
  frame.id = 0x7FF;
  frame.length = 8;
  EXPECT_TRUE(IsWellFormed(frame));
  frame.id = 0x800;  // 12 bits in an 11-bit identifier
  EXPECT_FALSE(IsWellFormed(frame));
  frame.extended_id = true;
  EXPECT_TRUE(IsWellFormed(frame));
  frame.bit_rate_switch = true;  // BRS on a classic frame
  EXPECT_FALSE(IsWellFormed(frame));
  frame.fd = true;
  frame.length = 12;
  EXPECT_TRUE(IsWellFormed(frame));
  frame.remote = true;
  EXPECT_FALSE(IsWellFormed(frame));
}

TEST(Parameters, RoundTripAndRefusesCorruptOrWrongSize) {
  struct Blob {
    float gain;
    uint32_t id;
  };
  RamParameterStore store;
  Blob out{};
  EXPECT_EQ(store.Load(&out, sizeof out), ParameterResult::kMissing);
  const Blob in{2.5f, 0x123};
  ASSERT_EQ(store.Save(&in, sizeof in), ParameterResult::kOk);
  ASSERT_EQ(store.Load(&out, sizeof out), ParameterResult::kOk);
  EXPECT_EQ(out.gain, 2.5f);
  EXPECT_EQ(out.id, 0x123u);
  EXPECT_EQ(store.Load(&out, sizeof out - 1), ParameterResult::kWrongSize);
  store.CorruptByte(1);
  EXPECT_EQ(store.Load(&out, sizeof out), ParameterResult::kCorrupt);
}

}  // namespace
}  // namespace wbc::hal
