// Native joint frames: round trips at the boundary values of every field, and
// every way a frame can be refused (corrupt, stale, replayed, foreign, wrong
// length or format, out of range), each counted under its own reason.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "firmware/protocol/crc8.hpp"
#include "firmware/protocol/joint_codec.hpp"

namespace wbc::protocol {
namespace {

constexpr uint32_t kId = 0x101;

TEST(Crc8, SaeJ1850CheckValue) {
  // The catalogue check value of CRC-8/SAE-J1850 over "123456789".
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(Crc8(text, sizeof text), 0x4B);
}

TEST(BitField, BigEndianPackingAcrossBytes) {
  uint8_t data[4] = {};
  WriteBits(data, 4, 12, 0xABC);
  EXPECT_EQ(data[0], 0x0A);
  EXPECT_EQ(data[1], 0xBC);
  EXPECT_EQ(ReadBits(data, 4, 12), 0xABCu);
  WriteBits(data, 0, 4, 0xF);
  EXPECT_EQ(ReadBits(data, 4, 12), 0xABCu);  // neighbours untouched
  EXPECT_EQ(SignExtend(0xFFFF, 16), -1);
  EXPECT_EQ(SignExtend(0x8000, 16), -32768);
}

hal::JointCommand CommandAt(float fraction) {
  // fraction -1 → every field at its minimum, +1 → maximum, 0 → zero.
  auto pick = [fraction](CommandField f) {
    const FieldSpec& s = kCommandFields[f];
    return fraction < 0 ? s.min : (fraction > 0 ? s.max : 0.0f);
  };
  hal::JointCommand c;
  c.mode = hal::JointMode::kImpedance;
  c.position_rad = pick(kCmdPosition);
  c.velocity_rad_per_s = pick(kCmdVelocity);
  c.feedforward_torque_Nm = pick(kCmdFeedforwardTorque);
  c.stiffness_Nm_per_rad = pick(kCmdStiffness);
  c.damping_Nms_per_rad = pick(kCmdDamping);
  return c;
}

void ExpectCommandNear(const hal::JointCommand& a, const hal::JointCommand& b) {
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_NEAR(a.position_rad, b.position_rad, 0.5f * kCommandFields[kCmdPosition].scale);
  EXPECT_NEAR(a.velocity_rad_per_s, b.velocity_rad_per_s, 0.5f * kCommandFields[kCmdVelocity].scale);
  EXPECT_NEAR(a.feedforward_torque_Nm, b.feedforward_torque_Nm, 0.5f * kCommandFields[kCmdFeedforwardTorque].scale);
  EXPECT_NEAR(a.stiffness_Nm_per_rad, b.stiffness_Nm_per_rad, 0.5f * kCommandFields[kCmdStiffness].scale);
  EXPECT_NEAR(a.damping_Nms_per_rad, b.damping_Nms_per_rad, 0.5f * kCommandFields[kCmdDamping].scale);
}

TEST(JointCommandFrame, RoundTripAtBoundaries) {
  for (float fraction : {-1.0f, 0.0f, 1.0f}) {
    for (uint8_t counter : {uint8_t{0}, uint8_t{15}}) {
      const hal::JointCommand in = CommandAt(fraction);
      hal::CanFrame frame;
      ASSERT_EQ(EncodeJointCommand(in, counter, kId, frame), EncodeStatus::kOk);
      EXPECT_TRUE(frame.fd);
      EXPECT_TRUE(frame.bit_rate_switch);
      EXPECT_EQ(frame.length, kNativeFrameBytes);
      hal::JointCommand out;
      uint8_t counter_out = 99;
      ASSERT_EQ(DecodeJointCommand(frame, kId, out, counter_out), DecodeResult::kOk);
      EXPECT_EQ(counter_out, counter);
      ExpectCommandNear(out, in);
    }
  }
}

TEST(JointCommandFrame, EveryModeRoundTrips) {
  for (uint8_t m = 0; m < hal::kJointModeCount; ++m) {
    hal::JointCommand in;
    in.mode = static_cast<hal::JointMode>(m);
    hal::CanFrame frame;
    ASSERT_EQ(EncodeJointCommand(in, 3, kId, frame), EncodeStatus::kOk);
    hal::JointCommand out;
    uint8_t counter = 0;
    ASSERT_EQ(DecodeJointCommand(frame, kId, out, counter), DecodeResult::kOk);
    EXPECT_EQ(out.mode, in.mode);
  }
}

TEST(JointCommandFrame, OneLsbResolution) {
  hal::JointCommand in;
  in.position_rad = kCommandFields[kCmdPosition].scale;  // one LSB
  in.feedforward_torque_Nm = -kCommandFields[kCmdFeedforwardTorque].scale;
  hal::CanFrame frame;
  ASSERT_EQ(EncodeJointCommand(in, 0, kId, frame), EncodeStatus::kOk);
  EXPECT_EQ(ReadBits(frame.data, kCommandFields[kCmdPosition].bit_offset, 16), 1u);
  EXPECT_EQ(ReadBits(frame.data, kCommandFields[kCmdFeedforwardTorque].bit_offset, 16), 0xFFFFu);
}

TEST(JointCommandFrame, ClampsOutOfRangeAndRefusesNonFinite) {
  hal::JointCommand in;
  in.stiffness_Nm_per_rad = 1e6f;
  hal::CanFrame frame;
  EXPECT_EQ(EncodeJointCommand(in, 0, kId, frame), EncodeStatus::kClamped);
  hal::JointCommand out;
  uint8_t counter = 0;
  ASSERT_EQ(DecodeJointCommand(frame, kId, out, counter), DecodeResult::kOk);
  EXPECT_NEAR(out.stiffness_Nm_per_rad, kCommandFields[kCmdStiffness].max, 0.05f);
  in.stiffness_Nm_per_rad = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(EncodeJointCommand(in, 0, kId, frame), EncodeStatus::kNonFinite);
  in.stiffness_Nm_per_rad = 0.0f;
  in.velocity_rad_per_s = -std::numeric_limits<float>::infinity();
  EXPECT_EQ(EncodeJointCommand(in, 0, kId, frame), EncodeStatus::kNonFinite);
}

TEST(JointStateFrame, RoundTripAtBoundaries) {
  for (float fraction : {-1.0f, 0.0f, 1.0f}) {
    auto pick = [fraction](StateField f) {
      const FieldSpec& s = kStateFields[f];
      return fraction < 0 ? s.min : (fraction > 0 ? s.max : 0.0f);
    };
    hal::JointState in;
    in.mode = hal::JointMode::kDamping;
    in.position_rad = pick(kStPosition);
    in.velocity_rad_per_s = pick(kStVelocity);
    in.torque_Nm = pick(kStTorque);
    in.spring_deflection_rad = pick(kStSpringDeflection);
    in.temperature_C = pick(kStTemperature);
    in.fault_bits = fraction > 0 ? 0xFF : 0x00;
    hal::CanFrame frame;
    ASSERT_EQ(EncodeJointState(in, 7, 0x181, frame), EncodeStatus::kOk);
    hal::JointState out;
    uint8_t counter = 0;
    ASSERT_EQ(DecodeJointState(frame, 0x181, out, counter), DecodeResult::kOk);
    EXPECT_EQ(counter, 7);
    EXPECT_EQ(out.mode, in.mode);
    EXPECT_NEAR(out.position_rad, in.position_rad, 5e-5f);
    EXPECT_NEAR(out.velocity_rad_per_s, in.velocity_rad_per_s, 5e-4f);
    EXPECT_NEAR(out.torque_Nm, in.torque_Nm, 5e-3f);
    EXPECT_NEAR(out.spring_deflection_rad, in.spring_deflection_rad, 5e-6f);
    EXPECT_NEAR(out.temperature_C, in.temperature_C, 0.5f);
    EXPECT_EQ(out.fault_bits, in.fault_bits);
  }
}

class Rejection : public ::testing::Test {
 protected:
  void SetUp() override {
    hal::JointCommand c;
    c.mode = hal::JointMode::kImpedance;
    c.position_rad = 0.5f;
    c.stiffness_Nm_per_rad = 100.0f;
    ASSERT_EQ(EncodeJointCommand(c, 4, kId, good_), EncodeStatus::kOk);
  }
  DecodeResult Decode(const hal::CanFrame& frame) {
    hal::JointCommand out;
    uint8_t counter = 0;
    const DecodeResult r = DecodeJointCommand(frame, kId, out, counter);
    counters_.Count(r);
    return r;
  }
  hal::CanFrame good_;
  RejectCounters counters_;
};

TEST_F(Rejection, EveryFlippedBitFailsTheChecksum) {
  for (unsigned bit = 0; bit < kNativeFrameBytes * 8u; ++bit) {
    hal::CanFrame bad = good_;
    bad.data[bit / 8] ^= static_cast<uint8_t>(0x80u >> (bit % 8));
    EXPECT_EQ(Decode(bad), DecodeResult::kBadChecksum) << "bit " << bit;
  }
  EXPECT_EQ(counters_[DecodeResult::kBadChecksum], kNativeFrameBytes * 8u);
}

TEST_F(Rejection, ForeignIdentifierFormatAndLength) {
  hal::CanFrame foreign = good_;
  foreign.id = kId + 1;
  EXPECT_EQ(Decode(foreign), DecodeResult::kWrongId);
  // Same payload re-addressed: the CRC covers the identifier, so even a
  // receiver that ignored the id would catch it.
  hal::CanFrame readdressed = good_;
  readdressed.id = kId + 1;
  hal::JointCommand out;
  uint8_t counter = 0;
  EXPECT_EQ(DecodeJointCommand(readdressed, kId + 1, out, counter), DecodeResult::kBadChecksum);
  hal::CanFrame classic = good_;
  classic.fd = false;
  EXPECT_EQ(Decode(classic), DecodeResult::kWrongFormat);
  hal::CanFrame shorter = good_;
  shorter.length = 8;
  EXPECT_EQ(Decode(shorter), DecodeResult::kWrongLength);
  hal::CanFrame longer = good_;
  longer.length = 16;
  EXPECT_EQ(Decode(longer), DecodeResult::kWrongLength);
  EXPECT_EQ(counters_.Rejected(), 4u);
}

TEST_F(Rejection, OutOfRangeFieldWithValidChecksum) {
  // Raw values the encoder never produces but a faulty sender could: position
  // +3.2767 rad (beyond 3.2), and mode 9 (unknown).
  hal::CanFrame bad = good_;
  WriteBits(bad.data, kCommandFields[kCmdPosition].bit_offset, 16, 0x7FFF);
  bad.data[kNativeFrameBytes - 1] = NativeFrameCrc(bad);
  EXPECT_EQ(Decode(bad), DecodeResult::kOutOfRange);
  bad = good_;
  WriteBits(bad.data, kCommandFields[kCmdMode].bit_offset, 4, 9);
  bad.data[kNativeFrameBytes - 1] = NativeFrameCrc(bad);
  EXPECT_EQ(Decode(bad), DecodeResult::kOutOfRange);
  EXPECT_EQ(counters_[DecodeResult::kOutOfRange], 2u);
}

TEST(SequenceChecker, AcceptsSmallGapsRejectsRepeatsAndReplays) {
  SequenceChecker checker(3);
  EXPECT_EQ(checker.Check(5), DecodeResult::kOk);
  EXPECT_EQ(checker.Check(6), DecodeResult::kOk);
  EXPECT_EQ(checker.Check(6), DecodeResult::kRepeatedCounter);  // duplicate
  EXPECT_EQ(checker.Check(9), DecodeResult::kOk);               // two lost frames
  EXPECT_EQ(checker.Check(2), DecodeResult::kCounterJump);      // replay of an old frame
  EXPECT_EQ(checker.Check(10), DecodeResult::kOk);              // the genuine stream goes on
  EXPECT_EQ(checker.Check(15), DecodeResult::kCounterJump);     // stale: too far ahead
  EXPECT_EQ(checker.Check(0), DecodeResult::kOk);               // 15 then 0: sender restarted, resync
  EXPECT_EQ(checker.Check(1), DecodeResult::kOk);
}

TEST(SequenceChecker, WrapsAroundSixteen) {
  SequenceChecker checker(1);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(checker.Check(static_cast<uint8_t>(i & 15)), DecodeResult::kOk);
}

}  // namespace
}  // namespace wbc::protocol
