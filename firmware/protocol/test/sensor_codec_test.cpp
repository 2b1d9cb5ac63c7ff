// Sensor-board frames and their receivers: lossless round trips of the
// float32 values (bit for bit, edge values included), and every way a frame
// is refused (foreign id, format, length, CRC, NaN/Inf, out of range,
// repeated or jumping counter, stale or future timestamp), each counted under
// its own reason and never replacing the held sample; no heap in receive.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "firmware/protocol/sensor_codec.hpp"
#include "firmware/protocol/sensor_receiver.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::protocol {
namespace {

constexpr uint32_t kImuId = 0x0A0;
constexpr uint32_t kFtId = 0x0B0;
constexpr uint64_t kMaxAgeNs = 3000000;

uint32_t Bits(float f) {
  uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

hal::ImuSample ImuAt(uint64_t t_ns) {
  hal::ImuSample s;
  s.angular_velocity_I_rad_per_s[0] = 0.1234567f;
  s.angular_velocity_I_rad_per_s[1] = -34.99f;
  s.angular_velocity_I_rad_per_s[2] = std::numeric_limits<float>::denorm_min();
  s.specific_force_I_m_per_s2[0] = -0.0f;
  s.specific_force_I_m_per_s2[1] = 1e-30f;
  s.specific_force_I_m_per_s2[2] = 9.80665f;
  // A unit quaternion whose components are not round numbers.
  const float a = 0.3f, n = std::sqrt(1.0f - a * a);
  s.orientation_WI_xyzw[0] = a;
  s.orientation_WI_xyzw[1] = 0.0f;
  s.orientation_WI_xyzw[2] = 0.0f;
  s.orientation_WI_xyzw[3] = n;
  s.timestamp_ns = t_ns;
  s.valid = true;
  return s;
}

hal::WrenchSample WrenchAt(uint64_t t_ns) {
  hal::WrenchSample s;
  s.torque_S_Nm[0] = 1.5f;
  s.torque_S_Nm[1] = -299.9f;
  s.torque_S_Nm[2] = 3.14159274f;
  s.force_S_N[0] = 0.001f;
  s.force_S_N[1] = -12.75f;
  s.force_S_N[2] = 3999.5f;
  s.timestamp_ns = t_ns;
  s.valid = true;
  return s;
}

TEST(SensorCodec, ImuRoundTripIsBitExact) {
  const hal::ImuSample in = ImuAt(0x0123456789ABCDEFull);
  hal::CanFrame frame;
  EncodeImuFrame(in, 7, kImuId, frame);
  EXPECT_TRUE(hal::IsWellFormed(frame));
  EXPECT_TRUE(frame.fd);
  EXPECT_TRUE(frame.bit_rate_switch);
  EXPECT_EQ(frame.length, kImuFrameBytes);
  hal::ImuSample out;
  uint8_t counter = 0;
  ASSERT_EQ(DecodeImuFrame(frame, kImuId, ImuLimits{}, out, counter), SensorDecodeResult::kOk);
  EXPECT_EQ(counter, 7);
  EXPECT_TRUE(out.valid);
  EXPECT_EQ(out.timestamp_ns, in.timestamp_ns);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Bits(out.angular_velocity_I_rad_per_s[i]), Bits(in.angular_velocity_I_rad_per_s[i]));
    EXPECT_EQ(Bits(out.specific_force_I_m_per_s2[i]), Bits(in.specific_force_I_m_per_s2[i]));
  }
  for (int i = 0; i < 4; ++i) EXPECT_EQ(Bits(out.orientation_WI_xyzw[i]), Bits(in.orientation_WI_xyzw[i]));
  // Little-endian on the wire whatever the target: the timestamp's low byte first.
  EXPECT_EQ(frame.data[2], 0xEF);
  EXPECT_EQ(frame.data[9], 0x01);
  EXPECT_EQ(frame.data[0], 0x17);  // counter 7, type 1
}

TEST(SensorCodec, WrenchRoundTripIsBitExact) {
  const hal::WrenchSample in = WrenchAt(42);
  hal::CanFrame frame;
  EncodeWrenchFrame(in, 15, kFtId, frame);
  EXPECT_TRUE(hal::IsWellFormed(frame));
  EXPECT_EQ(frame.length, kWrenchFrameBytes);
  hal::WrenchSample out;
  uint8_t counter = 0;
  ASSERT_EQ(DecodeWrenchFrame(frame, kFtId, WrenchLimits{}, out, counter), SensorDecodeResult::kOk);
  EXPECT_EQ(counter, 15);
  EXPECT_EQ(out.timestamp_ns, 42u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Bits(out.torque_S_Nm[i]), Bits(in.torque_S_Nm[i]));
    EXPECT_EQ(Bits(out.force_S_N[i]), Bits(in.force_S_N[i]));
  }
}

TEST(SensorCodec, StructuralFaultsAreRefusedWithoutTouchingTheOutput) {
  hal::CanFrame good;
  EncodeImuFrame(ImuAt(1000), 1, kImuId, good);
  const hal::ImuSample untouched = ImuAt(5);
  auto decode = [&](const hal::CanFrame& f) {
    hal::ImuSample out = untouched;
    uint8_t counter = 99;
    const SensorDecodeResult r = DecodeImuFrame(f, kImuId, ImuLimits{}, out, counter);
    if (r != SensorDecodeResult::kOk) {
      EXPECT_EQ(counter, 99);
      EXPECT_EQ(out.timestamp_ns, untouched.timestamp_ns);
    }
    return r;
  };
  hal::CanFrame f = good;
  f.id = kImuId + 1;
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongId);
  f = good;
  f.fd = false;
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongFormat);
  f = good;
  f.extended_id = true;
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongFormat);
  f = good;
  f.length = 48;
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongLength);
  // Reserved byte or padding not 0 (with a valid CRC): another layout, refused.
  f = good;
  f.data[1] = 1;
  f.data[kImuFrameBytes - 1] = SensorFrameCrc(f);
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongFormat);
  f = good;
  f.data[55] = 0x80;
  f.data[kImuFrameBytes - 1] = SensorFrameCrc(f);
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongFormat);
  f = good;
  f.data[0] = static_cast<uint8_t>((f.data[0] & 0x0Fu) | 0x20u);  // type 2 (F/T) in a 64-byte frame
  f.data[kImuFrameBytes - 1] = SensorFrameCrc(f);
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongFormat);
  // A wrench frame on the IMU's identifier: wrong length before anything else.
  EncodeWrenchFrame(WrenchAt(1000), 1, kImuId, f);
  EXPECT_EQ(decode(f), SensorDecodeResult::kWrongLength);
  // Every single-bit flip of the payload is caught by the CRC (or, for the
  // CRC byte itself, equally).
  for (int byte = 0; byte < kImuFrameBytes; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      f = good;
      f.data[byte] = static_cast<uint8_t>(f.data[byte] ^ (1u << bit));
      EXPECT_EQ(decode(f), SensorDecodeResult::kBadChecksum) << byte << ":" << bit;
    }
  }
}

TEST(SensorCodec, NonFiniteAndOutOfRangeValuesAreRefused) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  auto imu_result = [](const hal::ImuSample& s) {
    hal::CanFrame f;
    EncodeImuFrame(s, 0, kImuId, f);
    hal::ImuSample out;
    uint8_t c = 0;
    return DecodeImuFrame(f, kImuId, ImuLimits{}, out, c);
  };
  for (int i = 0; i < 3; ++i) {
    hal::ImuSample s = ImuAt(0);
    s.angular_velocity_I_rad_per_s[i] = nan;
    EXPECT_EQ(imu_result(s), SensorDecodeResult::kNonFinite);
    s = ImuAt(0);
    s.specific_force_I_m_per_s2[i] = -inf;
    EXPECT_EQ(imu_result(s), SensorDecodeResult::kNonFinite);
    s = ImuAt(0);
    s.angular_velocity_I_rad_per_s[i] = 35.01f;
    EXPECT_EQ(imu_result(s), SensorDecodeResult::kOutOfRange);
    s = ImuAt(0);
    s.specific_force_I_m_per_s2[i] = -160.5f;
    EXPECT_EQ(imu_result(s), SensorDecodeResult::kOutOfRange);
  }
  hal::ImuSample s = ImuAt(0);
  s.orientation_WI_xyzw[3] = nan;
  EXPECT_EQ(imu_result(s), SensorDecodeResult::kNonFinite);
  s = ImuAt(0);
  for (float& q : s.orientation_WI_xyzw) q *= 1.02f;  // |q| = 1.02
  EXPECT_EQ(imu_result(s), SensorDecodeResult::kOutOfRange);
  s = ImuAt(0);
  for (float& q : s.orientation_WI_xyzw) q = 0.0f;
  EXPECT_EQ(imu_result(s), SensorDecodeResult::kOutOfRange);
  s = ImuAt(0);
  for (float& q : s.orientation_WI_xyzw) q *= 1.005f;  // within the 0.01 tolerance
  EXPECT_EQ(imu_result(s), SensorDecodeResult::kOk);

  auto ft_result = [](const hal::WrenchSample& w, const WrenchLimits& limits) {
    hal::CanFrame f;
    EncodeWrenchFrame(w, 0, kFtId, f);
    hal::WrenchSample out;
    uint8_t c = 0;
    return DecodeWrenchFrame(f, kFtId, limits, out, c);
  };
  for (int i = 0; i < 3; ++i) {
    hal::WrenchSample w = WrenchAt(0);
    w.force_S_N[i] = nan;
    EXPECT_EQ(ft_result(w, WrenchLimits{}), SensorDecodeResult::kNonFinite);
    w = WrenchAt(0);
    w.torque_S_Nm[i] = inf;
    EXPECT_EQ(ft_result(w, WrenchLimits{}), SensorDecodeResult::kNonFinite);
    w = WrenchAt(0);
    w.force_S_N[i] = -4000.5f;
    EXPECT_EQ(ft_result(w, WrenchLimits{}), SensorDecodeResult::kOutOfRange);
    w = WrenchAt(0);
    w.torque_S_Nm[i] = 300.5f;
    EXPECT_EQ(ft_result(w, WrenchLimits{}), SensorDecodeResult::kOutOfRange);
  }
  // The limits are the configuration's: a 1 kN sensor refuses 3999.5 N.
  WrenchLimits small;
  small.force_range_N = 1000.0f;
  EXPECT_EQ(ft_result(WrenchAt(0), small), SensorDecodeResult::kOutOfRange);
}

TEST(SensorReceiver, EveryRejectionIsCountedAndNeverApplied) {
  BusImu imu;
  imu.Configure(kImuId, ImuLimits{}, kMaxAgeNs);
  EXPECT_FALSE(imu.Latest().valid);  // nothing yet
  hal::CanFrame f;
  uint64_t now = 10000000;
  EncodeImuFrame(ImuAt(now), 0, kImuId, f);
  ASSERT_EQ(imu.Offer(f, now), SensorDecodeResult::kOk);
  imu.SetTime(now);
  ASSERT_TRUE(imu.Latest().valid);
  const uint32_t good_bits = Bits(imu.Latest().angular_velocity_I_rad_per_s[0]);

  auto expect_rejected = [&](const hal::CanFrame& frame, SensorDecodeResult reason) {
    const uint32_t before = imu.Rejected()[reason];
    const uint64_t accepted = imu.Accepted();
    EXPECT_EQ(imu.Offer(frame, now), reason);
    EXPECT_EQ(imu.Rejected()[reason], before + 1) << SensorDecodeResultName(reason);
    EXPECT_EQ(imu.Accepted(), accepted);
    EXPECT_EQ(imu.Latest().timestamp_ns, 10000000u);  // the held sample is the last good one
    EXPECT_EQ(Bits(imu.Latest().angular_velocity_I_rad_per_s[0]), good_bits);
  };
  // The same counter again: a duplicate or a replay.
  EncodeImuFrame(ImuAt(now), 0, kImuId, f);
  expect_rejected(f, SensorDecodeResult::kRepeatedCounter);
  // A corrupted one.
  hal::ImuSample changed = ImuAt(now);
  changed.angular_velocity_I_rad_per_s[0] = 1.0f;
  EncodeImuFrame(changed, 1, kImuId, f);
  f.data[12] ^= 0x40;
  expect_rejected(f, SensorDecodeResult::kBadChecksum);
  // NaN and out of range.
  changed.angular_velocity_I_rad_per_s[0] = std::numeric_limits<float>::quiet_NaN();
  EncodeImuFrame(changed, 1, kImuId, f);
  expect_rejected(f, SensorDecodeResult::kNonFinite);
  changed.angular_velocity_I_rad_per_s[0] = 100.0f;
  EncodeImuFrame(changed, 1, kImuId, f);
  expect_rejected(f, SensorDecodeResult::kOutOfRange);
  // Length and format.
  EncodeImuFrame(ImuAt(now), 1, kImuId, f);
  f.length = 32;
  expect_rejected(f, SensorDecodeResult::kWrongLength);
  EncodeImuFrame(ImuAt(now), 1, kImuId, f);
  f.fd = false;
  f.bit_rate_switch = false;
  f.length = 8;
  expect_rejected(f, SensorDecodeResult::kWrongFormat);
  // Stale: a sample older than max_age (a frame held up on the way) and one
  // from the future (a clock fault).
  EncodeImuFrame(ImuAt(now - kMaxAgeNs - 1), 1, kImuId, f);
  expect_rejected(f, SensorDecodeResult::kStale);
  EncodeImuFrame(ImuAt(now + kMaxAgeNs + 1), 2, kImuId, f);
  expect_rejected(f, SensorDecodeResult::kStale);
  // A counter far ahead: stale or replayed stream.
  EncodeImuFrame(ImuAt(now), 10, kImuId, f);
  expect_rejected(f, SensorDecodeResult::kCounterJump);
  // A foreign identifier is not this receiver's to count.
  EncodeImuFrame(ImuAt(now), 3, kImuId + 1, f);
  EXPECT_EQ(imu.Offer(f, now), SensorDecodeResult::kWrongId);
  EXPECT_EQ(imu.Rejected()[SensorDecodeResult::kWrongId], 0u);
  EXPECT_EQ(imu.Rejected().Rejected(), 9u);

  // The stream goes on: the next counter in step is accepted.
  EncodeImuFrame(ImuAt(now + 1000000), 3, kImuId, f);
  EXPECT_EQ(imu.Offer(f, now + 1000000), SensorDecodeResult::kOk);
  EXPECT_EQ(imu.Accepted(), 2u);

  // The held sample ages out: valid until max_age past its timestamp.
  imu.SetTime(now + 1000000 + kMaxAgeNs);
  EXPECT_TRUE(imu.Latest().valid);
  imu.SetTime(now + 1000000 + kMaxAgeNs + 1);
  EXPECT_FALSE(imu.Latest().valid);
}

TEST(SensorReceiver, ForceTorqueTareAndRejection) {
  BusForceTorque ft;
  ft.Configure(kFtId, WrenchLimits{}, kMaxAgeNs);
  ft.Tare();  // nothing held yet: no offset
  hal::CanFrame f;
  EncodeWrenchFrame(WrenchAt(1000), 4, kFtId, f);
  ASSERT_EQ(ft.Offer(f, 1000), SensorDecodeResult::kOk);
  ft.SetTime(1000);
  EXPECT_FLOAT_EQ(ft.Latest().force_S_N[2], 3999.5f);
  ft.Tare();
  EXPECT_FLOAT_EQ(ft.Latest().force_S_N[2], 0.0f);
  hal::WrenchSample heavier = WrenchAt(2000);
  heavier.force_S_N[2] = 3000.0f;
  EncodeWrenchFrame(heavier, 5, kFtId, f);
  ASSERT_EQ(ft.Offer(f, 2000), SensorDecodeResult::kOk);
  EXPECT_FLOAT_EQ(ft.Latest().force_S_N[2], 3000.0f - 3999.5f);
  heavier.force_S_N[2] = std::numeric_limits<float>::infinity();
  EncodeWrenchFrame(heavier, 6, kFtId, f);
  EXPECT_EQ(ft.Offer(f, 2000), SensorDecodeResult::kNonFinite);
  EXPECT_EQ(ft.Rejected()[SensorDecodeResult::kNonFinite], 1u);
  EXPECT_FLOAT_EQ(ft.Latest().force_S_N[2], 3000.0f - 3999.5f);
  EncodeImuFrame(ImuAt(2000), 6, kFtId, f);  // an IMU frame on the F/T id
  EXPECT_EQ(ft.Offer(f, 2000), SensorDecodeResult::kWrongLength);
}

TEST(SensorReceiver, ReceiveDoesNotAllocate) {
  BusImu imu;
  imu.Configure(kImuId, ImuLimits{}, kMaxAgeNs);
  BusForceTorque ft;
  ft.Configure(kFtId, WrenchLimits{}, kMaxAgeNs);
  hal::CanFrame imu_frames[16], ft_frames[16];
  for (int i = 0; i < 16; ++i) {
    EncodeImuFrame(ImuAt(1000000u * static_cast<uint64_t>(i)), static_cast<uint8_t>(i), kImuId, imu_frames[i]);
    EncodeWrenchFrame(WrenchAt(1000000u * static_cast<uint64_t>(i)), static_cast<uint8_t>(i), kFtId, ft_frames[i]);
  }
  ft_frames[5].data[20] ^= 1;  // one rejected path too
  testing::AllocationCounter counter;
  uint64_t accepted = 0;
  for (int i = 0; i < 16; ++i) {
    const uint64_t now = 1000000u * static_cast<uint64_t>(i);
    accepted += imu.Offer(imu_frames[i], now) == SensorDecodeResult::kOk;
    accepted += ft.Offer(ft_frames[i], now) == SensorDecodeResult::kOk;
    imu.SetTime(now);
    ft.SetTime(now);
    accepted += imu.Latest().valid + ft.Latest().valid;
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(accepted, 16u + 15u + 16u + 16u);  // the F/T's held sample stays fresh
}

}  // namespace
}  // namespace wbc::protocol
