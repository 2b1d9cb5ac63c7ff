// "MIT mode" frames against golden vectors computed by hand from the
// published conversion (x - min) * (2^n - 1) / span, truncated, big-endian.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "firmware/protocol/mit_codec.hpp"

namespace wbc::protocol {
namespace {

void ExpectBytes(const hal::CanFrame& frame, std::initializer_list<uint8_t> bytes) {
  ASSERT_EQ(frame.length, bytes.size());
  size_t i = 0;
  for (uint8_t expected : bytes) {
    EXPECT_EQ(frame.data[i], expected) << "byte " << i;
    ++i;
  }
}

TEST(MitCommand, GoldenZeroCommand) {
  // p 0 of ±12.5 → 32767 (0x7FFF); v 0 of ±65 → 2047; kp, kd 0 → 0; t 0 of ±18 → 2047.
  hal::CanFrame frame;
  ASSERT_EQ(EncodeMitCommand(MitCommand{}, MitRanges{}, 0x01, frame), EncodeStatus::kOk);
  EXPECT_FALSE(frame.fd);
  ExpectBytes(frame, {0x7F, 0xFF, 0x7F, 0xF0, 0x00, 0x00, 0x07, 0xFF});
}

TEST(MitCommand, GoldenMixedCommand) {
  // p 1.0 → 13.5*65535/25 = 35388.9 → 0x8A3C; v 1.0 → 66*4095/130 = 2079 → 0x81F;
  // kp 50 → 409.5 → 0x199; kd 1.0 → 819 → 0x333; t -1.0 → 1933.75 → 0x78D.
  const MitCommand command{1.0f, 1.0f, 50.0f, 1.0f, -1.0f};
  hal::CanFrame frame;
  ASSERT_EQ(EncodeMitCommand(command, MitRanges{}, 0x01, frame), EncodeStatus::kOk);
  ExpectBytes(frame, {0x8A, 0x3C, 0x81, 0xF1, 0x99, 0x33, 0x37, 0x8D});
}

TEST(MitCommand, ClampsBeforeEncoding) {
  const MitCommand extreme{100.0f, -1000.0f, 1e4f, -3.0f, 50.0f};
  hal::CanFrame frame;
  ASSERT_EQ(EncodeMitCommand(extreme, MitRanges{}, 0x01, frame), EncodeStatus::kClamped);
  // p max, v min, kp max, kd min, t max.
  ExpectBytes(frame, {0xFF, 0xFF, 0x00, 0x0F, 0xFF, 0x00, 0x0F, 0xFF});
  MitCommand nan_command;
  nan_command.torque_Nm = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(EncodeMitCommand(nan_command, MitRanges{}, 0x01, frame), EncodeStatus::kNonFinite);
}

TEST(MitCommand, PerJointRangesChangeTheScale) {
  MitRanges small;
  small.slot[kSlotPosition] = {-4.0f, 4.0f};
  small.slot[kSlotTorque] = {-4.0f, 4.0f};
  const MitCommand command{4.0f, 0.0f, 0.0f, 0.0f, 2.0f};
  hal::CanFrame frame;
  ASSERT_EQ(EncodeMitCommand(command, small, 0x02, frame), EncodeStatus::kOk);
  // p at its max → 0xFFFF; t 2 of ±4 → 6*4095/8 = 3071.25 → 0xBFF.
  EXPECT_EQ(frame.data[0], 0xFF);
  EXPECT_EQ(frame.data[1], 0xFF);
  EXPECT_EQ(frame.data[6] & 0x0F, 0x0B);
  EXPECT_EQ(frame.data[7], 0xFF);
}

TEST(MitCommand, RoundTripWithinOneStep) {
  const MitRanges ranges;
  for (float f : {-1.0f, -0.3f, 0.0f, 0.7f, 1.0f}) {
    const MitCommand in{12.5f * f, 65.0f * f, 250.0f * (1 + f), 2.5f * (1 + f), 18.0f * f};
    hal::CanFrame frame;
    ASSERT_NE(EncodeMitCommand(in, ranges, 0x03, frame), EncodeStatus::kNonFinite);
    MitCommand out;
    ASSERT_TRUE(DecodeMitCommand(frame, ranges, out));
    // Truncation loses up to one step of each field.
    EXPECT_NEAR(out.position_rad, in.position_rad, 25.0f / 65535.0f * 1.01f);
    EXPECT_NEAR(out.velocity_rad_per_s, in.velocity_rad_per_s, 130.0f / 4095.0f * 1.01f);
    EXPECT_NEAR(out.kp_Nm_per_rad, in.kp_Nm_per_rad, 500.0f / 4095.0f * 1.01f);
    EXPECT_NEAR(out.kd_Nms_per_rad, in.kd_Nms_per_rad, 5.0f / 4095.0f * 1.01f);
    EXPECT_NEAR(out.torque_Nm, in.torque_Nm, 36.0f / 4095.0f * 1.01f);
  }
}

TEST(MitReply, GoldenAndRoundTrip) {
  hal::CanFrame frame;
  ASSERT_EQ(EncodeMitReply(MitReply{1, 0.0f, 0.0f, 0.0f}, MitRanges{}, 0x00, frame), EncodeStatus::kOk);
  ExpectBytes(frame, {0x01, 0x7F, 0xFF, 0x7F, 0xF7, 0xFF});
  MitReply out;
  ASSERT_TRUE(DecodeMitReply(frame, MitRanges{}, out));
  EXPECT_EQ(out.motor_id, 1);
  EXPECT_NEAR(out.position_rad, 0.0f, 25.0f / 65535.0f);
  hal::CanFrame wrong = frame;
  wrong.length = 8;
  EXPECT_FALSE(DecodeMitReply(wrong, MitRanges{}, out));
  wrong = frame;
  wrong.fd = true;
  EXPECT_FALSE(DecodeMitReply(wrong, MitRanges{}, out));
}

TEST(MitCommand, SpecialFramesAreDistinct) {
  EXPECT_EQ(kMitEnterMotorMode[7], 0xFC);
  EXPECT_EQ(kMitExitMotorMode[7], 0xFD);
  EXPECT_EQ(kMitSetZero[7], 0xFE);
}

}  // namespace
}  // namespace wbc::protocol
