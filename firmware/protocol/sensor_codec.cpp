#include "firmware/protocol/sensor_codec.hpp"

#include <cmath>
#include <cstring>

#include "firmware/protocol/crc8.hpp"
#include "firmware/protocol/joint_codec.hpp"

namespace wbc::protocol {

namespace {

constexpr uint8_t kCounterMask = 0x0Fu;
constexpr uint8_t kTimestampByte = 2;
constexpr uint8_t kFirstValueByte = 10;

// Byte order is written out (not memcpy'd) so the wire is little-endian on
// every target, whatever its own order.
void PutU32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t GetU32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p[i]) << (8 * i);
  return v;
}
void PutF32(uint8_t* p, float value) {
  uint32_t bits = 0;
  static_assert(sizeof bits == sizeof value);
  std::memcpy(&bits, &value, sizeof bits);
  PutU32(p, bits);
}
float GetF32(const uint8_t* p) {
  const uint32_t bits = GetU32(p);
  float value = 0.0f;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

}  // namespace

uint8_t SensorFrameCrc(const hal::CanFrame& frame) {
  const uint8_t length = frame.length == 0 ? uint8_t{1} : frame.length;
  return IdentifiedFrameCrc(frame, static_cast<uint8_t>(length - 1u));
}

namespace {

void PrepareFrame(uint32_t can_id, uint8_t length, uint8_t type, uint8_t counter, uint64_t timestamp_ns,
                  hal::CanFrame& frame) {
  SetFdFrameHeader(can_id, length, frame);
  std::memset(frame.data, 0, length);
  frame.data[0] = static_cast<uint8_t>((counter & kCounterMask) | (type << 4));
  PutU32(frame.data + kTimestampByte, static_cast<uint32_t>(timestamp_ns));
  PutU32(frame.data + kTimestampByte + 4, static_cast<uint32_t>(timestamp_ns >> 32));
}

// `padding`: the first byte after the values; padding and the reserved byte
// must be 0 (so a frame re-encodes to itself, and a layout from another
// version of the protocol is refused instead of half read).
SensorDecodeResult CheckFrame(const hal::CanFrame& frame, uint32_t expected_id, uint8_t length, uint8_t type,
                              uint8_t padding) {
  if (frame.id != expected_id) return SensorDecodeResult::kWrongId;
  if (!frame.fd || frame.extended_id || frame.remote) return SensorDecodeResult::kWrongFormat;
  if (frame.length != length) return SensorDecodeResult::kWrongLength;
  if (SensorFrameCrc(frame) != frame.data[length - 1]) return SensorDecodeResult::kBadChecksum;
  if ((frame.data[0] >> 4) != type || frame.data[1] != 0) return SensorDecodeResult::kWrongFormat;
  for (uint8_t i = padding; i + 1 < length; ++i) {
    if (frame.data[i] != 0) return SensorDecodeResult::kWrongFormat;
  }
  return SensorDecodeResult::kOk;
}

uint64_t GetTimestamp(const hal::CanFrame& frame) {
  return static_cast<uint64_t>(GetU32(frame.data + kTimestampByte)) |
         (static_cast<uint64_t>(GetU32(frame.data + kTimestampByte + 4)) << 32);
}

template <int N>
bool AllFinite(const float (&v)[N]) {
  bool finite = true;
  for (int i = 0; i < N; ++i) finite = finite && std::isfinite(v[i]);
  return finite;
}

bool WithinRange(const float (&v)[3], float range) {
  return std::fabs(v[0]) <= range && std::fabs(v[1]) <= range && std::fabs(v[2]) <= range;
}

}  // namespace

const char* SensorDecodeResultName(SensorDecodeResult result) {
  switch (result) {
    case SensorDecodeResult::kOk: return "ok";
    case SensorDecodeResult::kWrongId: return "wrong_id";
    case SensorDecodeResult::kWrongFormat: return "wrong_format";
    case SensorDecodeResult::kWrongLength: return "wrong_length";
    case SensorDecodeResult::kBadChecksum: return "bad_checksum";
    case SensorDecodeResult::kNonFinite: return "non_finite";
    case SensorDecodeResult::kOutOfRange: return "out_of_range";
    case SensorDecodeResult::kRepeatedCounter: return "repeated_counter";
    case SensorDecodeResult::kCounterJump: return "counter_jump";
    case SensorDecodeResult::kStale: return "stale";
  }
  return "?";
}

void EncodeImuFrame(const hal::ImuSample& sample, uint8_t counter, uint32_t can_id, hal::CanFrame& frame) {
  PrepareFrame(can_id, kImuFrameBytes, kImuFrameType, counter, sample.timestamp_ns, frame);
  uint8_t* p = frame.data + kFirstValueByte;
  for (int i = 0; i < 3; ++i, p += 4) PutF32(p, sample.angular_velocity_I_rad_per_s[i]);
  for (int i = 0; i < 3; ++i, p += 4) PutF32(p, sample.specific_force_I_m_per_s2[i]);
  for (int i = 0; i < 4; ++i, p += 4) PutF32(p, sample.orientation_WI_xyzw[i]);
  frame.data[kImuFrameBytes - 1] = SensorFrameCrc(frame);
}

void EncodeWrenchFrame(const hal::WrenchSample& sample, uint8_t counter, uint32_t can_id, hal::CanFrame& frame) {
  PrepareFrame(can_id, kWrenchFrameBytes, kWrenchFrameType, counter, sample.timestamp_ns, frame);
  uint8_t* p = frame.data + kFirstValueByte;
  for (int i = 0; i < 3; ++i, p += 4) PutF32(p, sample.torque_S_Nm[i]);
  for (int i = 0; i < 3; ++i, p += 4) PutF32(p, sample.force_S_N[i]);
  frame.data[kWrenchFrameBytes - 1] = SensorFrameCrc(frame);
}

SensorDecodeResult DecodeImuFrame(const hal::CanFrame& frame, uint32_t expected_id, const ImuLimits& limits,
                                  hal::ImuSample& sample, uint8_t& counter) {
  const SensorDecodeResult check = CheckFrame(frame, expected_id, kImuFrameBytes, kImuFrameType, kFirstValueByte + 40);
  if (check != SensorDecodeResult::kOk) return check;
  hal::ImuSample s;
  const uint8_t* p = frame.data + kFirstValueByte;
  for (int i = 0; i < 3; ++i, p += 4) s.angular_velocity_I_rad_per_s[i] = GetF32(p);
  for (int i = 0; i < 3; ++i, p += 4) s.specific_force_I_m_per_s2[i] = GetF32(p);
  for (int i = 0; i < 4; ++i, p += 4) s.orientation_WI_xyzw[i] = GetF32(p);
  if (!AllFinite(s.angular_velocity_I_rad_per_s) || !AllFinite(s.specific_force_I_m_per_s2) ||
      !AllFinite(s.orientation_WI_xyzw)) {
    return SensorDecodeResult::kNonFinite;
  }
  const float* q = s.orientation_WI_xyzw;
  const float norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // Negated comparisons: a NaN limit refuses everything instead of passing it.
  if (!WithinRange(s.angular_velocity_I_rad_per_s, limits.gyro_range_rad_per_s) ||
      !WithinRange(s.specific_force_I_m_per_s2, limits.accel_range_m_per_s2) ||
      !(std::fabs(norm - 1.0f) <= limits.quaternion_norm_tolerance)) {
    return SensorDecodeResult::kOutOfRange;
  }
  s.timestamp_ns = GetTimestamp(frame);
  s.valid = true;
  sample = s;
  counter = static_cast<uint8_t>(frame.data[0] & kCounterMask);
  return SensorDecodeResult::kOk;
}

SensorDecodeResult DecodeWrenchFrame(const hal::CanFrame& frame, uint32_t expected_id, const WrenchLimits& limits,
                                     hal::WrenchSample& sample, uint8_t& counter) {
  const SensorDecodeResult check = CheckFrame(frame, expected_id, kWrenchFrameBytes, kWrenchFrameType, kFirstValueByte + 24);
  if (check != SensorDecodeResult::kOk) return check;
  hal::WrenchSample s;
  const uint8_t* p = frame.data + kFirstValueByte;
  for (int i = 0; i < 3; ++i, p += 4) s.torque_S_Nm[i] = GetF32(p);
  for (int i = 0; i < 3; ++i, p += 4) s.force_S_N[i] = GetF32(p);
  if (!AllFinite(s.torque_S_Nm) || !AllFinite(s.force_S_N)) return SensorDecodeResult::kNonFinite;
  if (!WithinRange(s.force_S_N, limits.force_range_N) || !WithinRange(s.torque_S_Nm, limits.torque_range_Nm)) {
    return SensorDecodeResult::kOutOfRange;
  }
  s.timestamp_ns = GetTimestamp(frame);
  s.valid = true;
  sample = s;
  counter = static_cast<uint8_t>(frame.data[0] & kCounterMask);
  return SensorDecodeResult::kOk;
}

}  // namespace wbc::protocol
